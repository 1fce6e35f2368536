// MAP-Elites costs: archive insertion, the overhead of ask + tell per evaluation (everything but
// the evaluation itself) with the paper's mutation and with each emitter on the 100-D sphere of
// the QD benchmarks, batch evaluation throughput on 1 and 2 threads, and the k-means of the
// centroids of a CVT archive.
#include <benchmark/benchmark.h>

#include <cmath>

#include "mlei/core/random.hpp"
#include "mlei/qd/cvt.hpp"
#include "mlei/qd/local_evaluation.hpp"
#include "mlei/qd/map_elites.hpp"
#include "mlei/tasks/linear_projection.hpp"

using namespace mlei;
using namespace mlei::qd;

namespace {

// The paper's hexapod map: 6 dimensions x 5 bins, 54 parameters.
GridArchive hexapod_archive() { return GridArchive(CellLayout::uniform(6, 5), 54); }

EvaluationResult trivial(const Vector& g) {
  EvaluationResult r;
  r.descriptor = g.head(6);
  r.reward = g.sum();
  return r;
}

// About 1 ms of floating-point work on one core (a stand-in for a short simulation).
EvaluationResult synthetic_1ms(const Vector& g) {
  double x = g[0];
  for (int i = 0; i < 120000; ++i) x = x * 0.999999 + 1e-7 * std::sqrt(x + 1.0);
  EvaluationResult r = trivial(g);
  r.reward += x * 1e-12;
  return r;
}

void BM_ArchiveInsert(benchmark::State& state) {
  GridArchive archive = hexapod_archive();
  Rng rng(1);
  const int n = 4096;
  std::vector<Vector> descriptors, genomes;
  std::vector<double> rewards;
  for (int i = 0; i < n; ++i) {
    descriptors.push_back(rng.uniform(Vector::Zero(6), Vector::Ones(6)));
    genomes.push_back(rng.uniform(Vector::Zero(54), Vector::Ones(54)));
    rewards.push_back(rng.uniform());
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(archive.insert(descriptors[i], rewards[i], genomes[i]));
    i = (i + 1) % n;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ArchiveInsert);

// ask + tell of batches of 200 on the hexapod archive, with an evaluation that costs nothing.
// Time per item = MAP-Elites overhead per evaluation.
void BM_MapElitesOverheadPerEvaluation(benchmark::State& state) {
  MapElites me(hexapod_archive(), MapElitesOptions{}, 7);
  auto step = [&] {
    const std::vector<Vector>& genomes = me.ask();
    std::vector<EvaluationResult> results;
    results.reserve(genomes.size());
    for (const Vector& g : genomes) results.push_back(trivial(g));
    me.tell(results);
  };
  for (int i = 0; i < 50; ++i) step();  // a partly filled archive, as during a run
  for (auto _ : state) step();
  state.SetItemsProcessed(state.iterations() * 200);
  state.counters["cells"] = static_cast<double>(me.archive().size());
}
BENCHMARK(BM_MapElitesOverheadPerEvaluation)->Unit(benchmark::kMicrosecond);

// The emitters on the linear-projection sphere (100-D, 100 x 100 cells, pyribs' settings: 540
// per batch, sigma 0.5 in solution units), evaluation excluded from the timing. After 200 batches
// (108 000 evaluations) the archive and the CMA-ES are as they are early in a run; the CMA
// emitters' cost is dominated by the 100 x 100 eigendecompositions, which does not change later.
// Time per item = the algorithm's cost per evaluation.
const char* const kEmitterSpecs[] = {
    R"([{"kind": "iso-line", "sigma_iso": 0.0244140625, "sigma_line": 0}])",
    R"([{"kind": "iso-line", "sigma_iso": 0.0244140625, "sigma_line": 0.2}])",
    R"([{"kind": "cma-me", "count": 15, "sigma0": 0.0244140625}])",
    R"([{"kind": "cma-mae", "count": 15, "sigma0": 0.0244140625}])",
    R"([{"kind": "cma-mae", "count": 15, "sigma0": 0.0244140625, "es": "sep-cma-es"}])",
};

void BM_EmitterOverheadPerEvaluation(benchmark::State& state) {
  const tasks::LinearProjection sphere;
  MapElitesOptions o;
  o.initial = 0;
  o.batch = 540;
  o.emitters = parse_emitters(kEmitterSpecs[state.range(0)]);
  o.archive_learning_rate = default_archive_learning_rate(o.emitters);
  MapElites me(GridArchive(sphere.grid(), sphere.genome_size()), o, 1);
  std::vector<EvaluationResult> results(540);
  auto evaluate = [&](const std::vector<Vector>& genomes) {
    for (std::size_t i = 0; i < genomes.size(); ++i) results[i] = sphere.evaluate(genomes[i]);
  };
  for (int i = 0; i < 200; ++i) {
    evaluate(me.ask());
    me.tell(results);
  }
  for (auto _ : state) {
    const std::vector<Vector>& genomes = me.ask();
    state.PauseTiming();
    evaluate(genomes);
    state.ResumeTiming();
    me.tell(results);
  }
  state.SetItemsProcessed(state.iterations() * 540);
  state.SetLabel(std::string(to_string(o.emitters[0].kind)) + (o.emitters[0].separable ? " sep" : "") +
                 (o.emitters[0].kind == EmitterKind::kIsoLine && o.emitters[0].sigma_line == 0 ? " (gaussian)" : ""));
}
BENCHMARK(BM_EmitterOverheadPerEvaluation)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

// A batch of 200 evaluations of ~1 ms each on 1 and 2 threads: evaluations/s and speed-up.
void BM_EvaluateBatch1ms(benchmark::State& state) {
  Rng rng(3);
  std::vector<Vector> genomes;
  for (int i = 0; i < 200; ++i) genomes.push_back(rng.uniform(Vector::Zero(54), Vector::Ones(54)));
  Evaluator eval = synthetic_1ms;
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_batch(genomes, eval, static_cast<int>(state.range(0))));
  state.SetItemsProcessed(state.iterations() * 200);
}
BENCHMARK(BM_EvaluateBatch1ms)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// The centroids of a CVT of 1000 cells (k-means on the default 25 000 samples, all cores) in the
// unit box of 2 and 6 dimensions; counters: the Lloyd iterations done and whether they converged.
void BM_CvtCentroids1000(benchmark::State& state) {
  const int dims = static_cast<int>(state.range(0));
  CvtSummary summary;
  for (auto _ : state)
    benchmark::DoNotOptimize(cvt_centroids(1000, Vector::Zero(dims), Vector::Ones(dims), CvtOptions{}, 1, &summary));
  state.counters["iterations"] = summary.iterations;
  state.counters["converged"] = summary.converged ? 1 : 0;
}
BENCHMARK(BM_CvtCentroids1000)
    ->Arg(2)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
