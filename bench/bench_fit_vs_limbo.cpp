// The fit of 35 GPs (10 observations each, 6-D, squared exponential ARD, RPROP 300 iterations on
// the log length scales, sigma_f = 1 as the paper's code) by mlei and by Limbo v1.0.0 on the same
// data, in one run. Built only with -DMLEI_LIMBO_DIR (bench/CMakeLists.txt). Limbo fits the
// residuals y - prior with a zero mean, which is the same marginal likelihood as ours.
#include <benchmark/benchmark.h>

// clang-format off
#include <limbo/tools/macros.hpp>  // first: the other Limbo headers use its BO_PARAM
// clang-format on
#include <limbo/kernel/squared_exp_ard.hpp>
#include <limbo/mean/null_function.hpp>
#include <limbo/model/gp.hpp>
#include <limbo/model/gp/kernel_lf_opt.hpp>
#include <limbo/opt/parallel_repeater.hpp>
#include <limbo/opt/rprop.hpp>
#include <vector>

#include "mlei/core/cell_layout.hpp"
#include "mlei/core/random.hpp"
#include "mlei/gp/fit.hpp"

namespace {

using namespace mlei;

struct LimboParams {
  struct kernel_squared_exp_ard : public limbo::defaults::kernel_squared_exp_ard {};
  struct opt_rprop : public limbo::defaults::opt_rprop {};
  struct opt_parallelrepeater : public limbo::defaults::opt_parallelrepeater {};
};
template <class Optimizer>
using LimboGp =
    limbo::model::GP<LimboParams, limbo::kernel::SquaredExpARD<LimboParams>, limbo::mean::NullFunction<LimboParams>,
                     limbo::model::gp::KernelLFOpt<LimboParams, Optimizer>>;

// The data of bench_bo's 35-map problem: 10 observed cells of a 5^6 grid, a reward and each map's
// prior value there.
std::vector<gp::GaussianProcess> our_gps() {
  const Matrix U = CellLayout::uniform(6, 5).cell_centers();
  Rng rng(2018);
  std::vector<gp::GaussianProcess> gps;
  for (int p = 0; p < 35; ++p) {
    gps.emplace_back(gp::Kernel(gp::KernelType::kSquaredExponentialArd, 6));
    const Vector centre = rng.uniform(Vector::Zero(6), Vector::Ones(6));
    for (int t = 0; t < 10; ++t) {
      const auto i = static_cast<Eigen::Index>(rng.index(static_cast<std::size_t>(U.cols())));
      const double y = 0.8 * std::exp(-3.0 * (U.col(i) - Vector::Constant(6, 0.4)).squaredNorm()) + 0.05 * rng.normal();
      gps[p].add(U.col(i), y, 1.5 * std::exp(-2.0 * (U.col(i) - centre).squaredNorm()));
    }
  }
  return gps;
}

template <class Optimizer>
std::vector<LimboGp<Optimizer>> limbo_gps() {
  std::vector<LimboGp<Optimizer>> out;
  for (const gp::GaussianProcess& g : our_gps()) {
    std::vector<Eigen::VectorXd> X, R;
    for (int i = 0; i < g.size(); ++i) {
      X.push_back(g.points().col(i));
      R.push_back(Eigen::VectorXd::Constant(1, g.residuals()[i]));
    }
    LimboGp<Optimizer> lg(6, 1);
    lg.compute(X, R, Eigen::VectorXd::Constant(g.size(), g.noise_variance()));
    out.push_back(lg);
  }
  return out;
}

void BM_Fit35GpsMlei(benchmark::State& state) {
  const std::vector<gp::GaussianProcess> gps = our_gps();
  gp::FitOptions o;
  o.fit_signal_variance = false;
  double sum = 0;
  for (auto _ : state) {
    std::vector<gp::GaussianProcess> g = gps;
    sum = 0;
    for (auto& x : g) sum += gp::fit_hyperparameters(x, o).final_log_likelihood;
    benchmark::DoNotOptimize(sum);
  }
  state.counters["sum_log_likelihood"] = sum;
}
BENCHMARK(BM_Fit35GpsMlei)->Unit(benchmark::kMillisecond)->UseRealTime();

template <class Optimizer>
void BM_Fit35GpsLimbo(benchmark::State& state) {
  const std::vector<LimboGp<Optimizer>> gps = limbo_gps<Optimizer>();
  double sum = 0;
  for (auto _ : state) {
    std::vector<LimboGp<Optimizer>> g = gps;
    sum = 0;
    for (auto& x : g) {
      x.optimize_hyperparams();
      sum += x.get_lik();
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["sum_log_likelihood"] = sum;
}
// One RPROP run per fit, as ours; and KernelLFOpt's default, 10 runs of it (from random starts).
BENCHMARK(BM_Fit35GpsLimbo<limbo::opt::Rprop<LimboParams>>)
    ->Name("BM_Fit35GpsLimboRprop")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Fit35GpsLimbo<limbo::opt::ParallelRepeater<LimboParams, limbo::opt::Rprop<LimboParams>>>)
    ->Name("BM_Fit35GpsLimboRepeater10")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
