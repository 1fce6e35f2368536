#pragma once
// MAP-Elites as ask/tell (pyribs' scheduler): ask() gives a batch of genomes, the caller
// evaluates them however it likes (threads, MPI ranks, a real robot), tell() inserts the results.
// After a first batch of random genomes, each batch is the emitters' shares, one after the other
// (emitter.hpp), and each emitter is told what became of its own.
//
// Determinism: emitter e's genomes of batch b are drawn from the stream derived from (seed, b, e)
// and the results are inserted in batch order, so a run depends only on its seed and options -
// not on how many threads or ranks evaluated it, nor on whether it was stopped and resumed in
// between (a checkpoint holds the emitters' state).
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <memory>

#include "mlei/qd/emitter.hpp"
#include "mlei/qd/evaluation.hpp"
#include "mlei/qd/grid_archive.hpp"
#include "mlei/qd/variation.hpp"

namespace mlei::qd {

struct MapElitesOptions {
  /// Random genomes of the first batch (G in the paper: 200); 0: the emitters start at once
  /// (CMA emitters from their x0, the others from random genomes while the archive is empty).
  std::size_t initial = 200;
  /// Offspring per later batch, shared among the emitters that set no batch of their own (the
  /// paper: 200).
  std::size_t batch = 200;
  /// The random genomes (grid values or uniform) and the mutation emitter's operator.
  VariationOptions variation;
  /// Where the offspring come from; the paper: one mutation emitter.
  std::vector<EmitterOptions> emitters{EmitterOptions{}};
  /// CMA-MAE's archive learning rate alpha: each cell keeps a threshold, threshold_min at first,
  /// that an offspring beating it moves to (1 - alpha) threshold + alpha reward. The emitters
  /// are told the improvement over it. 1: no thresholds, the improvement over the elite
  /// (standard MAP-Elites). The elites themselves are always the best found.
  double archive_learning_rate = 1;
  /// The threshold of a cell before anything entered it (a lower bound of the reward, such as
  /// the task's QD-score offset); used when archive_learning_rate < 1.
  double threshold_min = 0;

  /// Throws InputError naming the option.
  void validate() const;
  bool operator==(const MapElitesOptions&) const = default;
};

/// Totals over a run.
struct Counters {
  std::uint64_t evaluations = 0;  ///< results told (alive + dead + failed)
  std::uint64_t alive = 0;
  std::uint64_t dead = 0;
  std::uint64_t failed = 0;
  std::uint64_t added = 0;     ///< results that filled an empty cell
  std::uint64_t improved = 0;  ///< results that replaced a worse elite
  /// Failure messages and how often each occurred (at most kMaxMessages distinct ones; the
  /// rest are counted under kOtherMessages).
  std::map<std::string, std::uint64_t> failures;

  static constexpr std::size_t kMaxMessages = 32;
  static inline const std::string kOtherMessages = "(other messages)";
  void count_failure(const std::string& message);
  bool operator==(const Counters&) const = default;
};

/// The published archive learning rate of CMA-MAE (Fontaine & Nikolaidis 2023): 0.01 when an
/// emitter is cma-mae, else 1 (no thresholds).
double default_archive_learning_rate(const std::vector<EmitterOptions>& emitters);

/// What one tell() did.
struct BatchSummary {
  std::uint64_t batch = 0;  ///< index of the batch (0 = the first)
  std::size_t size = 0;
  std::size_t alive = 0, dead = 0, failed = 0;
  std::size_t added = 0, improved = 0;
};

class MapElites {
 public:
  /// Everything that determines the rest of a run; a checkpoint stores it.
  struct State {
    GridArchive archive;
    MapElitesOptions options;
    std::uint64_t seed = 0;
    std::uint64_t batches = 0;  ///< batches told so far
    Counters counters;
    /// Per cell, when archive_learning_rate < 1 (else empty).
    std::vector<double> thresholds;
    /// Emitter::state() of each emitter copy (emitter_slots order), after the last tell().
    std::vector<std::vector<double>> emitters;
  };

  /// Starts a run on `archive` (usually empty). Throws InputError on bad options.
  MapElites(GridArchive archive, MapElitesOptions options, std::uint64_t seed);
  /// Continues a run from a saved state (InputError if its emitter states do not fit).
  explicit MapElites(State state);
  /// A copy continues exactly as the original would (the emitters are rebuilt from the state).
  MapElites(const MapElites& other);
  MapElites& operator=(const MapElites& other);
  MapElites(MapElites&&) noexcept;
  MapElites& operator=(MapElites&&) noexcept;
  ~MapElites();

  /// The genomes of the next batch: `initial` random ones for batch 0, then the emitters'
  /// shares in order. `max_size` cuts the batch short (the last batch of an evaluation budget);
  /// the genomes kept are the same as the first ones of the full batch. Throws Error if the
  /// previous batch was not told.
  const std::vector<Vector>& ask(std::size_t max_size = std::numeric_limits<std::size_t>::max());
  /// Inserts the results of the asked batch, in batch order. Dead and failed results are
  /// counted, never inserted; an alive result with a non-finite reward or descriptor, or a
  /// descriptor of the wrong size, counts as failed. Throws Error without a pending ask() and
  /// InputError if the number of results differs from the number of genomes asked. Then tells
  /// each emitter what became of its genomes.
  BatchSummary tell(const std::vector<EvaluationResult>& results);

  /// Size of the next full batch.
  std::size_t next_batch_size() const;
  bool pending() const { return pending_; }
  /// The run's state; the emitters' part is brought up to date here, not after every batch (a
  /// CMA emitter's state is O(n^2) numbers).
  const State& state() const;
  const GridArchive& archive() const { return state_.archive; }
  const Counters& counters() const { return state_.counters; }
  std::uint64_t batches() const { return state_.batches; }

 private:
  bool random_batch() const;
  struct Before;
  Before look_up(const EvaluationResult& result, BatchSummary& summary);
  Outcome outcome(const EvaluationResult& result, const Before& before) const;
  void update_thresholds(const std::vector<EvaluationResult>& results, const std::vector<Before>& before);
  mutable State state_;  ///< mutable: state() refreshes the emitters' part
  std::vector<EmitterSlot> slots_;
  std::vector<std::unique_ptr<Emitter>> emitters_;
  std::vector<std::vector<Vector>> shares_;  ///< each emitter's last genomes (storage reused)
  std::vector<Vector> asked_;                ///< the pending batch (storage reused)
  bool pending_ = false;
};

}  // namespace mlei::qd
