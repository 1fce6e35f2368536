#pragma once
// Distributed evaluation of MAP-Elites batches over MPI (library mlei_qd_mpi). Rank 0 owns the
// archive and runs ask/tell; every other rank evaluates the genomes rank 0 sends it. Work is
// handed out dynamically, a chunk at a time to whichever worker is idle, so fast and slow
// evaluations (a robot that falls early, one that walks for 10 s) balance themselves. Results
// are put back in batch order, so a run gives the same archive as on one process.
//
// Start it with mpirun (see docs/map-elites.md). MPI headers stay out of this file.
#include <cstddef>
#include <vector>

#include "mlei/qd/evaluation.hpp"

namespace mlei::qd::mpi {

/// MPI_Init on construction, MPI_Finalize on destruction. One per process.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

struct FarmOptions {
  /// Genomes per message; 0 = about a quarter of a batch's share per worker (ceil(n / (4 w))),
  /// few messages yet enough pieces to balance uneven evaluation times. 1 balances best.
  std::size_t chunk = 0;
  /// Threads rank 0 uses to evaluate when it is alone (mpirun -np 1).
  int local_threads = 0;
};

/// Rank 0's side: evaluates a batch on the workers. Destroying it releases the workers.
class Farm {
 public:
  Farm(const Session& session, Evaluator local_fallback, FarmOptions options = {});
  ~Farm();
  Farm(const Farm&) = delete;
  Farm& operator=(const Farm&) = delete;

  /// One result per genome, in the order of `genomes`.
  std::vector<EvaluationResult> operator()(const std::vector<Vector>& genomes);
  /// Tells every worker to return from serve(); called by the destructor if not before.
  void release();
  int workers() const { return workers_; }
  /// Genomes per message from now on (see FarmOptions::chunk).
  void set_chunk(std::size_t chunk) { options_.chunk = chunk; }

 private:
  Evaluator local_;
  FarmOptions options_;
  int workers_;
  bool released_ = false;
};

/// A worker's side (ranks > 0): evaluates the chunks rank 0 sends, on `threads` threads, until
/// rank 0 releases it. Exceptions of `evaluate` become failed results.
void serve(const Evaluator& evaluate, int threads = 1);

}  // namespace mlei::qd::mpi
