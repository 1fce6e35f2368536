// One 10-second hexapod episode (flat ground, a tripod gait): from scratch (model generation,
// compilation and settling included), with the settled world reused, and the throughput of a
// batch of episodes on all cores, as MAP-Elites runs them.
#include <benchmark/benchmark.h>

#include "mlei/core/parallel.hpp"
#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/episode.hpp"

using namespace mlei::tasks::hexapod;

namespace {

void BM_EpisodeFromScratch(benchmark::State& state) {
  const mlei::Vector p = tripod_gait_36();
  for (auto _ : state) {
    const Scenario s(Environment::kFlat, {}, ControllerKind::k36);
    benchmark::DoNotOptimize(evaluate(s, p).reward);
  }
}
BENCHMARK(BM_EpisodeFromScratch)->Unit(benchmark::kMillisecond);

// The same at dt = 0.01 (1000 steps instead of 667), the finer option whose fidelity
// docs/hexapod.md reports.
void BM_EpisodeFromScratchDt010(benchmark::State& state) {
  const mlei::Vector p = tripod_gait_36();
  ModelOptions options;
  options.time_step = 0.01;
  for (auto _ : state) {
    const Scenario s(Environment::kFlat, {}, ControllerKind::k36, options);
    benchmark::DoNotOptimize(evaluate(s, p).reward);
  }
}
BENCHMARK(BM_EpisodeFromScratchDt010)->Unit(benchmark::kMillisecond);

void BM_EpisodeSharedWorld(benchmark::State& state) {
  const mlei::Vector p = tripod_gait_36();
  const Scenario s(Environment::kFlat, {}, ControllerKind::k36);
  for (auto _ : state) benchmark::DoNotOptimize(evaluate(s, p).reward);
}
BENCHMARK(BM_EpisodeSharedWorld)->Unit(benchmark::kMillisecond);

void BM_ScenarioCreation(benchmark::State& state) {
  for (auto _ : state) {
    const Scenario s(Environment::kHardStairs, {}, ControllerKind::k54);
    benchmark::DoNotOptimize(&s.world());
  }
}
BENCHMARK(BM_ScenarioCreation)->Unit(benchmark::kMillisecond);

// Episodes per second on all cores: a batch of 32 episodes through mlei::parallel_for.
void BM_ThroughputAllCores(benchmark::State& state) {
  const mlei::Vector p = tripod_gait_36();
  const Scenario s(Environment::kFlat, {}, ControllerKind::k36);
  constexpr std::size_t kBatch = 32;
  for (auto _ : state) {
    mlei::parallel_for(kBatch, 0, [&](std::size_t) { benchmark::DoNotOptimize(evaluate(s, p).reward); });
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kBatch));
  state.counters["threads"] = mlei::resolve_threads(0);
}
BENCHMARK(BM_ThroughputAllCores)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
BENCHMARK_MAIN();
