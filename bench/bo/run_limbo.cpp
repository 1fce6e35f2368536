// The Limbo runner of the BO benchmark suite (bench/bo/; the design file, command line and output
// CSV that every runner shares are in docs/bo-benchmarks.md): Limbo v1.0.0's Bayesian optimiser,
// limbo::bayes_opt::BOptimizer, with expected improvement, on one of mlei's test functions, from
// the design file's initial points and with its noise draws. Built only with -DMLEI_LIMBO_DIR
// (bench/CMakeLists.txt), with USE_NLOPT defined, as Limbo's waf build defines it when NLopt is
// found: without it BOptimizer's default inner optimiser is a grid search.
//
//   bo_suite_limbo --function NAME --design FILE [--initial 10] [--evaluations 50] [--noisy 0|1]
//                  [--seeds 1,2,3] [--method ei|ei-hpopt] --out FILE.csv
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

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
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

// One row of the design file.
struct DesignRow {
  int index = 0;
  double noise = 0;
  std::vector<double> x;  // empty: no initial point
};

// One evaluation of a run, as the output CSV has it.
struct Record {
  double value, observed, best_value, regret, seconds;
};

// The state of one seed's run, shared by the objective and the init functor.
struct Run {
  const mlei::tasks::TestFunction* function = nullptr;
  const std::vector<DesignRow>* design = nullptr;  // rows 0..N-1 of the seed
  int n_initial = 0;
  bool noisy = false;
  std::vector<Record> records;
  int best_at = -1;  // the evaluation with the lowest observed value so far
  Clock::time_point last_end;

  // Evaluates x (the function's units) as evaluation records.size(); returns the observed value.
  double observe(const mlei::Vector& x, double seconds) {
    const std::size_t i = records.size();
    if (i >= design->size()) throw std::runtime_error("Limbo asked for more evaluations than the design file has rows");
    const double value = (*function)(x);
    const double observed = noisy ? value + function->noise_std() * (*design)[i].noise : value;
    if (best_at < 0 || observed < records[static_cast<std::size_t>(best_at)].observed) best_at = static_cast<int>(i);
    const double best_value = best_at == static_cast<int>(i) ? value : records[static_cast<std::size_t>(best_at)].value;
    records.push_back({value, observed, best_value, best_value - function->minimum(), seconds});
    return observed;
  }
};

// The function Limbo maximises: -observed at the unit-cube point's image in the domain.
struct Objective {
  // Limbo reads StateFunction::dim_in where it needs the input size (the acquisition optimiser's
  // starting point); a run-time value here, set before each run (one run at a time).
  static int dim_in;
  static constexpr int dim_out = 1;
  Run* run;

  Eigen::VectorXd operator()(const Eigen::VectorXd& u) const {
    const double seconds = std::chrono::duration<double>(Clock::now() - run->last_end).count();
    const double observed = run->observe(run->function->domain().from_unit(u), seconds);
    run->last_end = Clock::now();
    return limbo::tools::make_vector(-observed);
  }
};
int Objective::dim_in = 0;

// Limbo's init functor (the initfun slot, instead of init::RandomSampling): the design file's
// points, through the optimiser's add_new_sample. The clock of the first proposal starts here.
struct DesignInit {
  template <typename StateFunction, typename AggregatorFunction, typename Opt>
  void operator()(const StateFunction& objective, const AggregatorFunction&, Opt& opt) const {
    Run& run = *objective.run;
    for (int i = 0; i < run.n_initial; ++i) {
      const std::vector<double>& xs = (*run.design)[static_cast<std::size_t>(i)].x;
      const mlei::Vector x = Eigen::Map<const Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
      const double observed = run.observe(x, 0.0);
      opt.add_new_sample(run.function->domain().to_unit(x), limbo::tools::make_vector(-observed));
    }
    run.last_end = Clock::now();
  }
};

using EiOptimizer =
    limbo::bayes_opt::BOptimizer<Params, limbo::acquifun<limbo::acqui::EI<Params, EiModel>>,
                                 limbo::initfun<DesignInit>, limbo::statsfun<NoStats>>;
using HpOptimizer =
    limbo::bayes_opt::BOptimizer<HpParams, limbo::modelfun<HpModel>, limbo::acquifun<limbo::acqui::EI<HpParams, HpModel>>,
                                 limbo::initfun<DesignInit>, limbo::statsfun<NoStats>>;

template <class Optimizer>
std::vector<Record> run_seed(const mlei::tasks::TestFunction& function, const std::vector<DesignRow>& design,
                             int seed, int n_initial, bool noisy) {
  Run run;
  run.function = &function;
  run.design = &design;
  run.n_initial = n_initial;
  run.noisy = noisy;
  Params::stop_maxiterations::set_iterations(static_cast<int>(design.size()) - n_initial);
  Objective::dim_in = function.dim();
  nlopt_srand(static_cast<unsigned long>(seed));
  Optimizer optimizer;
  optimizer.optimize(Objective{&run});
  if (run.records.size() != design.size())
    throw std::runtime_error("Limbo made " + std::to_string(run.records.size()) + " evaluations, not " +
                             std::to_string(design.size()));
  return run.records;
}

// --- the design file ---------------------------------------------------------------------------

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double number(const std::string& cell, const std::string& where) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || cell.find_first_not_of(" ", used) != std::string::npos || !std::isfinite(v))
    throw std::runtime_error(where + ": '" + cell + "' is not a number");
  return v;
}

// Every seed's rows 0..N-1 (in the order of the file's seeds), with the initial points checked.
std::vector<std::pair<int, std::vector<DesignRow>>> read_design(const std::string& path, int dim, int n_initial,
                                                                int evaluations) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open the design file " + path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split(line);
  std::vector<std::string> expected = {"seed", "index", "noise"};
  for (int j = 0; j < dim; ++j) expected.push_back("x" + std::to_string(j));
  if (header != expected)
    throw std::runtime_error(path + ": the header must be seed,index,noise,x0,...,x" + std::to_string(dim - 1) +
                             " for this " + std::to_string(dim) + "-D function");
  std::vector<int> order;
  std::map<int, std::map<int, DesignRow>> rows;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(line_no);
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      throw std::runtime_error(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(header.size()));
    const int seed = static_cast<int>(number(cells[0], where));
    DesignRow row;
    row.index = static_cast<int>(number(cells[1], where));
    row.noise = number(cells[2], where);
    const bool empty = std::all_of(cells.begin() + 3, cells.end(), [](const std::string& c) { return c.empty(); });
    if (!empty)
      for (int j = 0; j < dim; ++j) row.x.push_back(number(cells[static_cast<std::size_t>(3 + j)], where));
    if (rows.find(seed) == rows.end()) order.push_back(seed);
    if (!rows[seed].emplace(row.index, row).second)
      throw std::runtime_error(where + ": seed " + std::to_string(seed) + " has index " + std::to_string(row.index) +
                               " twice");
  }
  std::vector<std::pair<int, std::vector<DesignRow>>> out;
  for (int seed : order) {
    std::vector<DesignRow> design;
    for (int i = 0; i < evaluations; ++i) {
      const auto it = rows[seed].find(i);
      if (it == rows[seed].end())
        throw std::runtime_error(path + ": seed " + std::to_string(seed) + " has no row of index " + std::to_string(i) +
                                 " (--evaluations " + std::to_string(evaluations) + ")");
      if (i < n_initial && it->second.x.empty())
        throw std::runtime_error(path + ": seed " + std::to_string(seed) + ", index " + std::to_string(i) +
                                 " has no initial point (--initial " + std::to_string(n_initial) + ")");
      design.push_back(it->second);
    }
    out.emplace_back(seed, std::move(design));
  }
  return out;
}

// The shortest text that reads back as the same double (as mlei's CsvWriter writes numbers).
std::string shortest(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

// --- the command line --------------------------------------------------------------------------

struct Options {
  std::string function, design, method = "ei", out;
  int initial = 10, evaluations = 50;
  bool noisy = false;
  std::vector<int> seeds;  // empty: every seed of the design file
};

const char* const kUsage =
    "usage: bo_suite_limbo --function NAME --design FILE [--initial 10] [--evaluations 50] [--noisy 0|1]\n"
    "                      [--seeds 1,2,3] [--method ei|ei-hpopt] --out FILE.csv\n";

int integer(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw std::runtime_error(flag + ": '" + text + "' is not an integer");
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (i + 1 >= argc) throw std::runtime_error(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--function") {
      o.function = value;
    } else if (flag == "--design") {
      o.design = value;
    } else if (flag == "--initial") {
      o.initial = integer(flag, value);
    } else if (flag == "--evaluations") {
      o.evaluations = integer(flag, value);
    } else if (flag == "--noisy") {
      if (value != "0" && value != "1") throw std::runtime_error("--noisy must be 0 or 1, not '" + value + "'");
      o.noisy = value == "1";
    } else if (flag == "--seeds") {
      std::istringstream in(value);
      for (std::string s; std::getline(in, s, ',');) o.seeds.push_back(integer(flag, s));
      if (o.seeds.empty()) throw std::runtime_error("--seeds: no seed");
    } else if (flag == "--method") {
      o.method = value;
    } else if (flag == "--out") {
      o.out = value;
    } else {
      throw std::runtime_error("unknown option " + flag);
    }
  }
  if (o.function.empty() || o.design.empty() || o.out.empty())
    throw std::runtime_error("--function, --design and --out are required");
  if (o.method != "ei" && o.method != "ei-hpopt")
    throw std::runtime_error("--method must be ei or ei-hpopt, not '" + o.method + "'");
  if (o.initial < 1 || o.evaluations < o.initial)
    throw std::runtime_error("need 1 <= --initial <= --evaluations");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "bo_suite_limbo: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    const mlei::tasks::TestFunction& function = mlei::tasks::test_function(o.function);
    const auto designs = read_design(o.design, function.dim(), o.initial, o.evaluations);
    std::vector<int> seeds = o.seeds;
    if (seeds.empty())
      for (const auto& d : designs) seeds.push_back(d.first);
    std::ofstream out(o.out);
    if (!out) throw std::runtime_error("cannot write " + o.out);
    out << "library,method,function,noisy,seed,evaluation,value,observed,best_value,regret,seconds\n";
    for (int seed : seeds) {
      const auto it = std::find_if(designs.begin(), designs.end(), [&](const auto& d) { return d.first == seed; });
      if (it == designs.end()) throw std::runtime_error(o.design + " has no seed " + std::to_string(seed));
      const std::vector<Record> records =
          o.method == "ei" ? run_seed<EiOptimizer>(function, it->second, seed, o.initial, o.noisy)
                           : run_seed<HpOptimizer>(function, it->second, seed, o.initial, o.noisy);
      double proposing = 0;
      for (std::size_t i = 0; i < records.size(); ++i) {
        const Record& r = records[i];
        out << "limbo," << o.method << ',' << function.name() << ',' << (o.noisy ? 1 : 0) << ',' << seed << ','
            << i + 1 << ',' << shortest(r.value) << ',' << shortest(r.observed) << ',' << shortest(r.best_value) << ','
            << shortest(r.regret) << ',' << shortest(r.seconds) << '\n';
        proposing += r.seconds;
      }
      out.flush();
      const int proposals = o.evaluations - o.initial;
      std::printf("limbo %s %s noisy=%d seed %d: final regret %.6g, %.4g s per proposal\n", o.method.c_str(),
                  function.name().c_str(), o.noisy ? 1 : 0, seed, records.back().regret,
                  proposals > 0 ? proposing / proposals : 0.0);
    }
    if (!out) throw std::runtime_error("error writing " + o.out);
  } catch (const std::exception& e) {
    std::cerr << "bo_suite_limbo: " << e.what() << "\n";
    return 2;  // as the other runners (suite_run.cpp) for bad input
  }
  return 0;
}
