// Benchmarks of the BO engine at the sizes of the paper's experiments.
//  - MLEI selection step: 35 priors (map lookup tables) x 15625 candidates (the 5^6 cells of the
//    hexapod's behavior grid) in 6-D with 10 observations, one thread and all cores.
//  - Hyper-parameter fitting of those 35 GPs (RPROP, 300 iterations each).
//  - One BO iteration of the arm experiment (10 priors, continuous 5-D box, NLopt).
//  - One EI iteration on Hartmann-6 after 50 and after 300 observations (the BO suite's sizes,
//    docs/bo-benchmarks.md), one thread: what bench/bo/compare.py times against Limbo and BoTorch.
//  - The kernel's cross-covariance of those candidates with 10 points, at a length scale that
//    makes almost every value underflow and at one that makes none: the two must take about the
//    same time (subnormal numbers cost a microcode assist each on Intel CPUs; kernel.cpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "mlei/bo/optimizer.hpp"
#include "mlei/core/cell_layout.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"
#include "mlei/experiments/arm_experiment.hpp"
#include "mlei/gp/fit.hpp"
#include "mlei/prior/map_prior.hpp"
#include "mlei/search/candidate_search.hpp"
#include "mlei/tasks/test_functions.hpp"

using namespace mlei;

namespace {

struct HexapodSizedProblem {
  Matrix U;                              // 6 x 15625 cell centres
  Matrix values;                         // 15625 x 35
  std::vector<gp::GaussianProcess> gps;  // fitted, 10 observations each
  acquisition::PriorChoice choice;

  std::vector<const gp::GaussianProcess*> ptrs() const {
    std::vector<const gp::GaussianProcess*> out;
    for (const auto& g : gps) out.push_back(&g);
    return out;
  }
};

// 35 synthetic maps: smooth reward landscapes over the grid with 20 % empty cells, like
// MAP-Elites maps of different quality.
HexapodSizedProblem make_problem(bool fit) {
  HexapodSizedProblem pb;
  CellLayout grid = CellLayout::uniform(6, 5);
  pb.U = grid.cell_centers();
  const Eigen::Index N = pb.U.cols();
  Rng rng(2018);
  std::vector<prior::PriorPtr> priors;
  for (int p = 0; p < 35; ++p) {
    Vector centre = rng.uniform(Vector::Zero(6), Vector::Ones(6));
    Vector v(N);
    for (Eigen::Index i = 0; i < N; ++i)
      v[i] = rng.uniform() < 0.2 ? NAN : 1.5 * std::exp(-2.0 * (pb.U.col(i) - centre).squaredNorm());
    priors.push_back(
        std::make_shared<prior::MapPrior>("map" + std::to_string(p), grid, v, prior::EmptyCells::constant(0.0)));
  }
  pb.values.resize(N, 35);
  for (int p = 0; p < 35; ++p) pb.values.col(p) = priors[p]->evaluate(pb.U);
  for (int p = 0; p < 35; ++p) pb.gps.emplace_back(gp::Kernel(gp::KernelType::kSquaredExponentialArd, 6));
  for (int t = 0; t < 10; ++t) {
    Eigen::Index i = static_cast<Eigen::Index>(rng.index(static_cast<std::size_t>(N)));
    double y = 0.8 * std::exp(-3.0 * (pb.U.col(i) - Vector::Constant(6, 0.4)).squaredNorm()) + 0.05 * rng.normal();
    for (int p = 0; p < 35; ++p) pb.gps[p].add(pb.U.col(i), y, pb.values(i, p));
  }
  if (fit)
    for (auto& g : pb.gps) gp::fit_hyperparameters(g);
  for (int p = 0; p < 35; ++p) {
    pb.choice.priors.push_back(p);
    pb.choice.log_weights.push_back(pb.gps[p].log_likelihood());
  }
  return pb;
}

void BM_MleiSelectionStep(benchmark::State& state) {
  static HexapodSizedProblem pb = make_problem(true);
  search::CandidateSearch search(pb.U, pb.values);
  const int threads = static_cast<int>(state.range(0));
  // equal_weights = 1: every prior equally likely, so no prior can be skipped whole (the worst case).
  acquisition::PriorChoice choice = pb.choice;
  if (state.range(1) == 1) std::fill(choice.log_weights.begin(), choice.log_weights.end(), 0.0);
  for (auto _ : state) {
    search::SearchResult r = search.maximize(pb.ptrs(), choice, {}, search.known(), threads);
    benchmark::DoNotOptimize(r);
  }
  state.counters["candidates_x_priors"] = 15625.0 * 35;
}
BENCHMARK(BM_MleiSelectionStep)
    ->ArgsProduct({{1, 0}, {0, 1}})
    ->ArgNames({"threads", "equal_weights"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_FitHyperparameters35Gps(benchmark::State& state) {
  static HexapodSizedProblem pb = make_problem(false);
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::vector<gp::GaussianProcess> gps = pb.gps;
    parallel_for(gps.size(), threads, [&](std::size_t p) { gp::fit_hyperparameters(gps[p]); });
    benchmark::DoNotOptimize(gps);
  }
}
BENCHMARK(BM_FitHyperparameters35Gps)->Arg(1)->Arg(0)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ArmBoIteration(benchmark::State& state) {
  experiments::ArmSetup setup = experiments::ArmSetup::paper(2018);
  const int threads = static_cast<int>(state.range(0));
  bo::Options o;
  o.threads = threads;
  o.seed = 1;
  bo::Optimizer base(setup.arm.joint_box(), setup.priors(), o);
  base.run([&](const Vector& q) { return setup.reward(q); }, 10);
  for (auto _ : state) {
    bo::Optimizer opt = base;
    bo::Suggestion s = opt.ask();
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_ArmBoIteration)->Arg(1)->Arg(0)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TestFunctionEiIteration(benchmark::State& state) {
  const tasks::TestFunction& f = tasks::test_function("hartmann6");
  bo::Options o;
  o.threads = 1;
  o.seed = 1;
  o.initial_samples = 10;
  bo::Optimizer base(f.domain(), {std::make_shared<prior::ConstantPrior>(-0.3)}, o);
  base.run([&](const Vector& x) { return -f(x); }, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    bo::Optimizer opt = base;
    bo::Suggestion s = opt.ask();
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_TestFunctionEiIteration)->Arg(50)->Arg(300)->ArgName("observations")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KernelCrossRows(benchmark::State& state) {
  const Matrix Ut = CellLayout::uniform(6, 5).cell_centers().transpose();  // 15625 x 6
  Rng rng(7);
  Matrix X(6, 10);
  for (Eigen::Index i = 0; i < X.cols(); ++i) X.col(i) = rng.uniform(Vector::Zero(6), Vector::Ones(6));
  gp::Kernel kernel(gp::KernelType::kSquaredExponentialArd, 6);
  Vector theta = Vector::Zero(7);
  theta.head(6).setConstant(std::log(state.range(0) == 1 ? 0.02 : 1.0));
  kernel.set_log_params(theta);
  Matrix K;
  for (auto _ : state) {
    kernel.cross_rows(Ut, X, K);
    benchmark::DoNotOptimize(K.data());
  }
  kernel.cross_rows(Ut, X, K);
  state.counters["zero_fraction"] = static_cast<double>((K.array() == 0.0).count()) / static_cast<double>(K.size());
}
BENCHMARK(BM_KernelCrossRows)->Arg(0)->Arg(1)->ArgName("underflowing")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
