#include "map_elites_distributed.hpp"
#include "mlei/qd/local_evaluation.hpp"
#include "mlei/qd/mpi_farm.hpp"

namespace mlei::cli {

bool run_over_mpi(const qd::Evaluator& evaluate, int threads, std::size_t chunk,
                  const std::function<void(const qd::BatchEvaluator&, int ranks)>& root) {
  qd::mpi::Session session;
  if (session.rank() != 0) {
    qd::mpi::serve(evaluate, threads);
    return false;
  }
  // The farm releases the workers when it goes out of scope, also when root() throws.
  qd::mpi::Farm farm(session, evaluate, {.chunk = chunk, .local_threads = threads});
  root([&](const std::vector<Vector>& genomes) { return farm(genomes); }, session.size());
  return true;
}

}  // namespace mlei::cli
