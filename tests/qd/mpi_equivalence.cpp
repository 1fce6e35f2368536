// Run under `mpirun -np 3`: MAP-Elites with rank 0 owning the archive and ranks 1-2 evaluating
// must give exactly the archive and counters of a single-process run with the same seed,
// whatever the chunk size (failed and dead evaluations included).
#include <cstdio>
#include <stdexcept>

#include "mlei/qd/local_evaluation.hpp"
#include "mlei/qd/mpi_farm.hpp"
#include "mlei/qd/run.hpp"
#include "mlei/tasks/arm_repertoire.hpp"

using namespace mlei;
using namespace mlei::qd;

int main() {
  mpi::Session session;
  tasks::ArmRepertoire arm({.dofs = 6, .bins = 20});
  Evaluator eval = [&](const Vector& g) -> EvaluationResult {
    if (g[0] >= 0.97) throw std::runtime_error("gene 0 too high");
    if (g[1] <= 0.03) return EvaluationResult::dead();
    return arm.evaluate(g);
  };
  if (session.rank() != 0) {
    mpi::serve(eval, 1);
    return 0;
  }
  if (session.size() < 2) {
    std::fprintf(stderr, "run this test with at least 2 MPI ranks\n");
    return 1;
  }
  MapElitesOptions options;
  options.initial = 100;
  options.batch = 64;
  RunOptions ro;
  ro.evaluations = 3000;
  auto fresh = [&] { return MapElites(GridArchive(arm.grid(), arm.genome_size()), options, 2024); };

  MapElites local = fresh();
  run_map_elites(local, [&](const std::vector<Vector>& g) { return evaluate_batch(g, eval, 2); }, ro);

  int failures = 0;
  mpi::Farm farm(session, eval);
  for (std::size_t chunk : {std::size_t{0}, std::size_t{1}, std::size_t{7}}) {
    farm.set_chunk(chunk);
    MapElites distributed = fresh();
    run_map_elites(distributed, [&](const std::vector<Vector>& g) { return farm(g); }, ro);
    bool same = distributed.archive() == local.archive() && distributed.counters() == local.counters();
    std::printf("chunk %zu: %zu cells, %llu failed, %llu dead: %s\n", chunk, distributed.archive().size(),
                static_cast<unsigned long long>(distributed.counters().failed),
                static_cast<unsigned long long>(distributed.counters().dead),
                same ? "same as single process" : "DIFFERENT from single process");
    failures += !same;
  }
  farm.release();
  return failures == 0 && local.counters().failed > 0 && local.counters().dead > 0 ? 0 : 1;
}
