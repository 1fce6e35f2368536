#pragma once
// The planar-arm experiment of the paper (section IV-A, Fig. 3): a 5-DOF arm must reach [3, 3];
// BO starts with 3 random trials and runs 17 iterations, 30 replicates, for four variants: EI
// with the null prior, EI with the constant prior -7, EI with a prior drawn at random among the
// 10 priors at each iteration, and MLEI over the 10 priors.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mlei/bo/optimizer.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/experiments/comparison.hpp"
#include "mlei/experiments/protocol.hpp"
#include "mlei/prior/prior.hpp"
#include "mlei/tasks/arm.hpp"

namespace mlei::experiments {

/// The arm, its target and the 10 priors of the paper.
struct ArmSetup {
  tasks::PlanarArm arm;
  Eigen::Vector2d target{3.0, 3.0};
  /// Targets of priors 2..10: [3.6, 3.3], [2, 2], [0, 0], [-3, -3], then 5 drawn uniformly in
  /// [-3, 3]^2 from `targets_seed` (once, for all replicates and variants).
  std::vector<Eigen::Vector2d> prior_targets;
  std::uint64_t targets_seed = 0;

  static ArmSetup paper(std::uint64_t targets_seed);
  /// Prior 1 is the null prior; prior k > 1 is -||FWD(q) - y_k||.
  std::vector<prior::PriorPtr> priors() const;
  /// Minus the distance of the end effector to the target.
  double reward(const Vector& q) const { return arm.reward(q, target); }
};

struct ArmVariant {
  /// The priors a variant's optimiser gets.
  enum class Priors { kZero, kConstant, kPapersTen };
  std::string name;         ///< e.g. "mlei"
  std::string description;  ///< for tables and legends
  Priors priors;
  std::string selection;  ///< the prior-selection rule (selection/registry.hpp)
};

/// The paper's four variants, in the order of Fig. 3: ei-zero, ei-constant, ei-random, mlei.
const std::vector<ArmVariant>& arm_variants();
/// Throws InputError for an unknown name, listing the known ones.
const ArmVariant& find_arm_variant(const std::string& name);

/// The BO settings of the mlei protocol on the arm (ArmExperimentOptions::bo's default; the
/// paper's are arm_options(Protocol::kPaper).bo, arm_options.hpp): sigma_f fixed at 1 and warm-started
/// fits as the paper's code, plus a fit restarted from the initial values and the best of random
/// points as the inner search (docs/arm-experiment.md).
bo::Options arm_bo_options();

struct ArmExperimentOptions {
  int replicates = 30;
  int initial_samples = 3;
  int iterations = 17;  ///< BO iterations after the initial samples
  std::vector<std::string> variants = {"ei-zero", "ei-constant", "ei-random", "mlei"};
  std::uint64_t seed = 1;
  std::uint64_t targets_seed = 5;
  double constant_prior = -7.0;
  double reach_threshold = 0.15;  ///< "reaches the target": distance under 15 cm
  /// Episodes at which MLEI is tested against each baseline; empty = 5, 10 and 20 (the paper's
  /// points of comparison) where the run is that long, and the last episode.
  std::vector<int> test_episodes;
  int threads = 0;
  /// Where the run reports its episodes (none by default; the CLI draws a bar).
  ProgressSink progress;
  /// Which preset `bo` came from (recorded in setup.json; the settings themselves are in `bo`).
  Protocol protocol = Protocol::kMlei;
  /// BO settings shared by every variant (selection and priors are set per variant).
  bo::Options bo = arm_bo_options();

  void validate() const;
  int episodes() const { return initial_samples + iterations; }
  std::vector<int> effective_test_episodes() const;
};

/// One replicate of one variant.
struct ArmRun {
  std::string variant;
  int replicate = 0;
  std::vector<std::string> prior_names;
  bo::Trace trace;
};

struct ArmResults {
  ArmSetup setup;
  ArmExperimentOptions options;
  std::vector<ArmRun> runs;  ///< variant-major, then replicate
  double seconds = 0;

  /// best_distance[v][r][e]: best distance after episode e + 1 of replicate r of variant v.
  BestCurves best_distances() const;
};

/// Runs every (variant, replicate) pair, on all threads; deterministic for the seeds. Replicate r
/// uses the same seed in every variant, so the variants share their 3 initial random trials.
ArmResults run_arm_experiment(const ArmExperimentOptions& options);

}  // namespace mlei::experiments
