#include "mlei/experiments/arm_experiment.hpp"

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"
#include "mlei/experiments/arm_options.hpp"
#include "mlei/experiments/replicates.hpp"

namespace mlei::experiments {

// The random stream of the five drawn prior targets. A number, not a stream_tag name: it is the
// value the published tables were drawn with, and another would move the targets.
constexpr std::uint64_t kPriorTargetsStream = 0xA4;

ArmSetup ArmSetup::paper(std::uint64_t targets_seed) {
  ArmSetup s;
  s.targets_seed = targets_seed;
  s.prior_targets = {{3.6, 3.3}, {2.0, 2.0}, {0.0, 0.0}, {-3.0, -3.0}};
  Rng rng(targets_seed, {kPriorTargetsStream});
  for (int i = 0; i < 5; ++i) s.prior_targets.emplace_back(rng.uniform(-3, 3), rng.uniform(-3, 3));
  return s;
}

std::vector<prior::PriorPtr> ArmSetup::priors() const {
  std::vector<prior::PriorPtr> out{std::make_shared<prior::ZeroPrior>()};
  for (const Eigen::Vector2d& y : prior_targets) {
    char name[64];
    std::snprintf(name, sizeof name, "target(%.2f,%.2f)", y.x(), y.y());
    tasks::PlanarArm a = arm;
    out.push_back(std::make_shared<prior::FunctionPrior>(name, [a, y](const Vector& q) { return a.reward(q, y); }));
  }
  return out;
}

bo::Options arm_bo_options() {
  bo::Options o;
  o.fit.fit_signal_variance = false;  // sigma_f^2 = 1, as Limbo's SquaredExpARD in the paper's code
  o.fit.warm_start = true;
  o.reward_unit = bo::RewardUnit::kAbsolute;  // metres (a continuous search has no other unit)
  // Measured in docs/arm-experiment.md: the exact EI maximiser keeps proposing new postures on
  // the level set of a prior's optimum; the best of random points (uniform, and around the best
  // posture so far) does not, and the restarted fit keeps length scales from getting stuck.
  o.fit.restart_from_initial = true;
  o.box_search.strategy = search::BoxStrategy::kRandomCandidates;
  o.box_search.random_candidates = 2000;
  o.box_search.local_candidates = 2000;
  o.box_search.local_scale = 0.02;
  return o;
}

const std::vector<ArmVariant>& arm_variants() {
  static const std::vector<ArmVariant> variants = {
      {"ei-zero", "EI, null prior", ArmVariant::Priors::kZero, "fixed"},
      {"ei-constant", "EI, constant prior", ArmVariant::Priors::kConstant, "fixed"},
      {"ei-random", "EI, random prior", ArmVariant::Priors::kPapersTen, "random"},
      {"mlei", "MLEI", ArmVariant::Priors::kPapersTen, "mlei"},
  };
  return variants;
}

const ArmVariant& find_arm_variant(const std::string& name) { return find_variant(arm_variants(), name, "arm"); }

void ArmExperimentOptions::validate() const {
  arm_option_table().check_ranges(*this);  // each number's range (arm_options.cpp)
  require(!variants.empty(), "arm: no variant to run");
  for (const std::string& v : variants) find_arm_variant(v);
  for (int e : test_episodes)
    require(e >= 1 && e <= episodes(),
            "arm: test episode " + std::to_string(e) + " is outside 1.." + std::to_string(episodes()));
}

std::vector<int> ArmExperimentOptions::effective_test_episodes() const {
  if (!test_episodes.empty()) return test_episodes;
  std::vector<int> out;
  for (int e : {5, 10, 20})
    if (e < episodes()) out.push_back(e);
  out.push_back(episodes());
  return out;
}

namespace {

struct VariantConfig {
  std::vector<prior::PriorPtr> priors;
  std::string selection;  ///< the prior-selection rule (selection/registry.hpp)
};

VariantConfig configure(const std::string& name, const ArmSetup& setup, const ArmExperimentOptions& o) {
  const ArmVariant& variant = find_arm_variant(name);
  switch (variant.priors) {
    case ArmVariant::Priors::kZero:
      return {{std::make_shared<prior::ZeroPrior>()}, variant.selection};
    case ArmVariant::Priors::kConstant:
      return {{std::make_shared<prior::ConstantPrior>(o.constant_prior)}, variant.selection};
    case ArmVariant::Priors::kPapersTen:
      break;
  }
  return {setup.priors(), variant.selection};
}

}  // namespace

ArmResults run_arm_experiment(const ArmExperimentOptions& o) {
  o.validate();
  ArmResults results;
  results.setup = ArmSetup::paper(o.targets_seed);
  results.options = o;
  const ArmSetup& setup = results.setup;
  // Each optimiser runs on one thread: the replicates are embarrassingly parallel.
  auto run_one = [&](std::size_t variant, int replicate, Progress& progress) {
    const std::string& name = o.variants[variant];
    VariantConfig config = configure(name, setup, o);
    bo::Options bo =
        run_bo_options(o.bo, config.selection, derive_seed(o.seed, {static_cast<std::uint64_t>(replicate)}));
    bo.initial_samples = o.initial_samples;
    bo::Optimizer opt(setup.arm.joint_box(), config.priors, bo);
    ArmRun run;
    run.variant = name;
    run.replicate = replicate;
    for (const auto& p : config.priors) run.prior_names.push_back(p->name());
    for (int e = 0; e < o.episodes(); ++e) {
      bo::Suggestion s = opt.ask();
      opt.tell(s.x, setup.reward(s.x));
      progress.advance();
    }
    run.trace = opt.trace();
    return run;
  };
  ReplicateRuns<ArmRun> runs =
      run_replicates<ArmRun>("arm", o.variants.size(), o.replicates, o.episodes(), o.threads, o.progress, run_one);
  results.runs = std::move(runs.runs);
  results.seconds = runs.seconds;
  return results;
}

BestCurves ArmResults::best_distances() const {
  return best_curves(runs, options.variants.size(), options.replicates, [](const ArmRun& run) {
    std::vector<double> curve;
    for (const bo::TraceEntry& e : run.trace) curve.push_back(-e.best_reward);
    return curve;
  });
}

}  // namespace mlei::experiments
