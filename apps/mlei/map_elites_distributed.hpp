#pragma once
// `mlei map-elites --mpi`: the run over MPI ranks (map_elites_mpi.cpp), or a stub that explains
// how to get it when mlei is built without MPI (map_elites_no_mpi.cpp).
#include <cstddef>
#include <functional>

#include "mlei/qd/run.hpp"

namespace mlei::cli {

/// Starts MPI. On rank 0, calls `root` with a batch evaluator that farms genomes out to the other
/// ranks (chunk genomes per message, 0 = automatic) and returns true; on the other ranks,
/// evaluates what rank 0 sends (on `threads` threads each) until it is done and returns false.
bool run_over_mpi(const qd::Evaluator& evaluate, int threads, std::size_t chunk,
                  const std::function<void(const qd::BatchEvaluator&, int ranks)>& root);

}  // namespace mlei::cli
