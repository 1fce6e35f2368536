// The Limbo runner of the BO benchmark suite (bench/bo/; the design file, command line and output
// CSV that every runner shares are in docs/bo-benchmarks.md): Limbo v1.0.0's Bayesian optimiser,
// limbo::bayes_opt::BOptimizer, with expected improvement, on one of mlei's test functions, from
// the design file's initial points and with its noise draws. Built only with -DMLEI_LIMBO_DIR
// (bench/CMakeLists.txt), with USE_NLOPT defined, as Limbo's waf build defines it when NLopt is
// found: without it BOptimizer's default inner optimiser is a grid search.
//
//   bo_suite_limbo --function NAME --design FILE [--initial 10] [--evaluations 50] [--noisy 0|1]
//                  [--seeds 1,2,3] [--method ei|ei-hpopt] --out FILE.csv
// (the suite's command line and rows: suite_run.hpp, shared with mlei's runner)
//
// Methods (Limbo's defaults as v1.0.0's code defines them, bayes_opt/bo_base.hpp and
// bayes_opt/boptimizer.hpp; note that bo_base.hpp's comment names SquaredExpARD and KernelLFOpt
// as the default GP, but its code's default is the one below):
//  ei        BOptimizer's default model, model::GP<kernel::Exp, mean::Data, gp::NoLFOpt>: an
//            isotropic squared-exponential kernel with fixed sigma_sq = 1 and l = 1 on [0, 1]^d,
//            the mean of the observations as the prior mean, and no hyper-parameter fitting
//            (NoLFOpt, hp_period = -1); its default inner optimiser, NLopt's DIRECT-L-RAND with 500
//            evaluations of the acquisition (opt::NLOptNoGrad); acquisition acqui::EI instead of
//            the default UCB.
//  ei-hpopt  the same, with the kernel that Limbo fits, kernel::SquaredExpARD (one length scale
//            per dimension, sigma_sq fixed at 1), whose log length scales KernelLFOpt fits by
//            maximum likelihood with its default optimiser, opt::ParallelRepeater<opt::Rprop>
//            (10 Rprop runs of 300 iterations, as Limbo's tutorials use it), before every
//            proposal: on the initial design (FitOnCompute, below: BOptimizer itself would fit
//            only after the first new sample) and after every new sample (hp_period = 1).
//            v1.0.0's ParallelRepeater starts all its runs from the current hyper-parameters (it
//            draws random starts but does not use them), so the 10 runs are the same run; that
//            is Limbo's cost, kept.
// Neither scales the observations (mean::Data only centres them) nor fits sigma_sq: where the
// function's values span far more than 1 (branin, goldstein-price, rosenbrock), EI underflows to
// exactly 0 wherever the GP is not already near the best value, and where it is 0 all over the
// box DIRECT returns the box's centre; with ei that centre then comes back at every proposal (seen
// on branin). That is how Limbo's defaults behave, and is kept.
//
// Limbo maximises over [0, 1]^d: the objective maps the unit cube onto the function's domain and
// returns -observed. The initial design is the design file's points, added through BOptimizer's
// add_new_sample by the init functor (DesignInit), not Limbo's random sampling. `seconds` of a
// proposal is the wall time between the end of the previous evaluation (or of the initial
// design) and the call of the objective at the proposed point: that is Limbo's model update
// (Cholesky update or compute, hyper-parameter fit) and its acquisition optimisation, and
// nothing of the test function's cost.
//
// One thread: USE_TBB is not defined (Limbo's ParallelRepeater then runs its repeats in a plain
// loop, tools/parallel.hpp), and neither Eigen nor NLopt start threads of their own.
// Reproducible: NLopt's random generator (DIRECT-L-RAND's) is seeded with the run's seed; Limbo's
// own generator, auto-seeded, draws only the starting point, which DIRECT does not use, and
// ParallelRepeater's unused starts.
#ifndef USE_NLOPT
#error "build with -DUSE_NLOPT: Limbo's default inner optimiser (DIRECT-L-RAND) needs NLopt"
#endif

// clang-format off
#include <limbo/tools/macros.hpp>  // first: the other Limbo headers use its BO_PARAM
// clang-format on
#include <nlopt.h>

#include <chrono>
#include <string>
#include <type_traits>
#include <vector>

#include <boost/fusion/include/vector.hpp>
#include <limbo/acqui/ei.hpp>
#include <limbo/bayes_opt/boptimizer.hpp>
#include <limbo/kernel/exp.hpp>
#include <limbo/kernel/squared_exp_ard.hpp>
#include <limbo/mean/data.hpp>
#include <limbo/model/gp.hpp>
#include <limbo/model/gp/kernel_lf_opt.hpp>
#include <limbo/opt/parallel_repeater.hpp>
#include <limbo/opt/rprop.hpp>
#include <limbo/stop/max_iterations.hpp>

#include "mlei/tasks/test_functions.hpp"
#include "suite_run.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Limbo's parameters: each one is Limbo's default, the limbo::defaults struct it derives from,
// unless its comment says otherwise.
struct Params {
  // bounded = true (search [0, 1]^d). stats_enabled: the default, true, writes Limbo's own result
  // files into a new folder hostname_date_pid of the working directory; off, the runner writes the
  // suite's CSV.
  struct bayes_opt_bobase : public limbo::defaults::bayes_opt_bobase {
    BO_PARAM(bool, stats_enabled, false);
  };
  // noise = 1e-6, the variance added to the kernel's diagonal for every sample (Limbo's tutorials
  // and benchmarks set 1e-10 for their noiseless functions; kept at the default for the noiseless
  // and the noisy runs alike, since Limbo does not fit it); hp_period = -1 (never fit).
  struct bayes_opt_boptimizer : public limbo::defaults::bayes_opt_boptimizer {};
  // sigma_sq = 1, l = 1 (BOptimizer's default kernel).
  struct kernel_exp : public limbo::defaults::kernel_exp {};
  // jitter xi = 0 (also the value of Limbo's advanced tutorial, the one that uses EI).
  struct acqui_ei : public limbo::defaults::acqui_ei {};
  // iterations = 500: DIRECT-L-RAND's budget of acquisition evaluations per proposal.
  struct opt_nloptnograd : public limbo::defaults::opt_nloptnograd {};
  // stop::MaxIterations (BOptimizer's default stopping criterion) after N - n_initial proposals,
  // the suite's budget (Limbo's default: 190).
  struct stop_maxiterations {
    BO_DYN_PARAM(int, iterations);
  };
};
BO_DECLARE_DYN_PARAM(int, Params::stop_maxiterations, iterations)

// ei-hpopt: Params, and the parameters of the fitted GP.
struct HpParams : public Params {
  // hp_period = 1: fit after every new sample (Limbo's advanced tutorial: 10; its hp_opt
  // benchmark: 50). noise as in Params.
  struct bayes_opt_boptimizer : public limbo::defaults::bayes_opt_boptimizer {
    BO_PARAM(int, hp_period, 1);
  };
  // k = 0 (diagonal ARD, no low-rank part), sigma_sq = 1 (fixed: KernelLFOpt fits the length
  // scales only); the log length scales start at 0 (l = 1).
  struct kernel_squared_exp_ard : public limbo::defaults::kernel_squared_exp_ard {};
  // iterations = 300 per Rprop run.
  struct opt_rprop : public limbo::defaults::opt_rprop {};
  // repeats = 10 Rprop runs per fit.
  struct opt_parallelrepeater : public limbo::defaults::opt_parallelrepeater {};
};

// A GP whose compute() also fits the hyper-parameters, so that ei-hpopt's first proposal (from
// the initial design, which BOptimizer passes to compute()) uses fitted ones too; the later fits
// are BOptimizer's own (hp_period). Otherwise the same GP.
template <class Gp>
struct FitOnCompute : public Gp {
  using Gp::Gp;
  void compute(const std::vector<Eigen::VectorXd>& samples, const std::vector<Eigen::VectorXd>& observations,
               const Eigen::VectorXd& noises, bool compute_kernel = true) {
    Gp::compute(samples, observations, noises, compute_kernel);
    this->optimize_hyperparams();
  }
};

using EiModel = limbo::model::GP<Params, limbo::kernel::Exp<Params>, limbo::mean::Data<Params>>;
static_assert(std::is_same_v<EiModel, limbo::bayes_opt::BoBase<Params>::defaults::model_t>,
              "ei must use BOptimizer's default model");
using HpModel = FitOnCompute<limbo::model::GP<HpParams, limbo::kernel::SquaredExpARD<HpParams>,
                                              limbo::mean::Data<HpParams>, limbo::model::gp::KernelLFOpt<HpParams>>>;
using NoStats = boost::fusion::vector<>;

// The function Limbo maximises: -observed at the unit-cube point's image in the domain, recorded as
// the seed's next evaluation with the time since the previous one ended (Limbo's proposal).
struct Objective {
  // Limbo reads StateFunction::dim_in where it needs the input size (the acquisition optimiser's
  // starting point); a run-time value here, set before each run (one run at a time).
  static int dim_in;
  static constexpr int dim_out = 1;
  mlei::bench::SeedRecord* record;
  const mlei::tasks::TestFunction* function;
  Clock::time_point* last_end;

  Eigen::VectorXd operator()(const Eigen::VectorXd& u) const {
    const double seconds = std::chrono::duration<double>(Clock::now() - *last_end).count();
    const double observed = record->observe(function->domain().from_unit(u), seconds);
    *last_end = Clock::now();
    return limbo::tools::make_vector(-observed);
  }
};
int Objective::dim_in = 0;

// Limbo's init functor (the initfun slot, instead of init::RandomSampling): the design's initial
// points, through the optimiser's add_new_sample. The clock of the first proposal starts here.
struct DesignInit {
  static const mlei::bench::SeedDesign* design;
  static int count;
  template <typename StateFunction, typename AggregatorFunction, typename Opt>
  void operator()(const StateFunction& objective, const AggregatorFunction&, Opt& opt) const {
    for (int i = 0; i < count; ++i) {
      const mlei::Vector& x = design->initial[static_cast<std::size_t>(i)];
      const double observed = objective.record->observe(x, 0.0);
      opt.add_new_sample(objective.function->domain().to_unit(x), limbo::tools::make_vector(-observed));
    }
    *objective.last_end = Clock::now();
  }
};
const mlei::bench::SeedDesign* DesignInit::design = nullptr;
int DesignInit::count = 0;

using EiOptimizer =
    limbo::bayes_opt::BOptimizer<Params, limbo::acquifun<limbo::acqui::EI<Params, EiModel>>,
                                 limbo::initfun<DesignInit>, limbo::statsfun<NoStats>>;
using HpOptimizer =
    limbo::bayes_opt::BOptimizer<HpParams, limbo::modelfun<HpModel>, limbo::acquifun<limbo::acqui::EI<HpParams, HpModel>>,
                                 limbo::initfun<DesignInit>, limbo::statsfun<NoStats>>;

template <class Optimizer>
void run_seed(const mlei::tasks::TestFunction& function, const mlei::bench::SeedDesign& design,
              mlei::bench::SeedRecord& record, const mlei::bench::SuiteArgs& args) {
  Params::stop_maxiterations::set_iterations(args.evaluations - args.initial);
  Objective::dim_in = function.dim();
  DesignInit::design = &design;
  DesignInit::count = args.initial;
  nlopt_srand(static_cast<unsigned long>(design.seed));
  Clock::time_point last_end = Clock::now();
  Optimizer optimizer;
  optimizer.optimize(Objective{&record, &function, &last_end});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Limbo v1.0.0's runner of the BO benchmark suite (docs/bo-benchmarks.md)");
  mlei::bench::SuiteArgs args;
  mlei::bench::add_suite_flags(app, args, {"ei", "ei-hpopt"});
  CLI11_PARSE(app, argc, argv);
  return mlei::bench::run_suite(args, "limbo", [&](const mlei::tasks::TestFunction& f,
                                                   const mlei::bench::SeedDesign& d, mlei::bench::SeedRecord& r) {
    if (args.method == "ei")
      run_seed<EiOptimizer>(f, d, r, args);
    else
      run_seed<HpOptimizer>(f, d, r, args);
  });
}
