#pragma once
// The reality gap, simulated (the paper's experiment 3, section IV-B): the priors are built in the
// map simulator, the trials run in a "reality" that differs from it (tasks/hexapod/reality.hpp),
// as on the physical robot. Two parts:
//   - measure_reality_gap: how far a reality is from the map simulator, on the gaits of a map
//     (Spearman's rho of their distances in the two, and the distance lost);
//   - run_reality_gap: the adaptation of experiment 3 with the damage maps of experiment 2 (the
//     intact robot and each leg removed, on flat ground), for the rear leg removed (a damage among
//     the priors) and shortened (not among them), MLEI against EI with one map of the intact robot.
//     Every replicate is a session (docs/session.md) driven over its protocol, as a robot's program
//     drives it: in this process, or (the command line's default) a `mlei session` process over
//     pipes, so the experiment runs the real interface end to end (RealityGapOptions::open_session).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mlei/core/progress.hpp"
#include "mlei/experiments/comparison.hpp"
#include "mlei/experiments/hexapod_adaptation.hpp"
#include "mlei/experiments/hexapod_priors.hpp"
#include "mlei/qd/grid_archive.hpp"
#include "mlei/session/channel.hpp"
#include "mlei/tasks/hexapod/scenario.hpp"

namespace mlei::experiments {

struct GapOptions {
  std::size_t gaits = 200;  ///< elites drawn from the map (all of them when it has fewer)
  std::uint64_t seed = 1;   ///< which elites
  int threads = 0;          ///< 0 = all cores; the result does not depend on it
  ProgressSink progress;

  /// Throws InputError naming the first bad field.
  void validate() const;
};

struct GapMeasurement {
  std::vector<std::size_t> cells;          ///< the elites' cells, increasing
  std::vector<double> simulator, reality;  ///< each gait's distance (m) in the two
  double spearman = 0;                     ///< rank correlation of the two
  double median_simulator = 0, median_reality = 0;
  double median_loss = 0;  ///< median of simulator - reality (m)
  /// What the best gaits keep: over the simulator's best tenth (at least one gait), the median of
  /// reality / simulator distance. The gaits a BO tries first are these, so this is the gap it meets.
  double best_tenth_kept = 0;
  std::size_t fell = 0;  ///< gaits that stay up in the simulator and turn over or fail in reality
  double seconds = 0;
};

/// Runs `gaits` elites of `map` (their genomes, with the scenarios' controller) in both scenarios.
/// Throws InputError when the map has fewer than 2 elites or a genome does not fit the controller.
GapMeasurement measure_reality_gap(const qd::GridArchive& map, const tasks::hexapod::Scenario& simulator,
                                   const tasks::hexapod::Scenario& reality, const GapOptions& options);

/// One way of adapting the robot in the reality-gap experiment.
struct RealityVariant {
  std::string name;  ///< e.g. "mlei"
  std::string description;
  bool all_maps;          ///< MLEI over every drawn map, or EI over the first intact map drawn
  GaitEvidence evidence;  ///< MLEI's tells: with kSimulated, each map's simulated distance for the gait
  bool learned_gap;       ///< the gap prior RealityGapOptions::gap, or every map exact (bo::GapPrior::exact)
  /// The priors are every drawn map as each prior situation predicts it (the map's gaits simulated in
  /// that situation, hexapod_priors' prior_map_evaluation): a situation's priors stand or fall
  /// together, a map's share its gaits (bo::Options::policy_groups), and the first trial is the gait
  /// of the best mean prediction over the situations (selection::FirstTrial::kMean).
  bool situations_predict_every_map = false;
  /// With situations_predict_every_map: each map's priors (one per situation) on their own, MLEI
  /// taking the maximum over them, instead of one prior per map whose predictions are the mixture of
  /// its situations' by their likelihoods (the mlei rule's policy_mixture).
  bool each_situation_alone = false;
  /// With situations_predict_every_map: one more situation, "none of the simulators", that predicts
  /// every gait of every map at one constant (the mean of all the maps' values), its gap learned as
  /// the others'. When no simulator explains the trials its likelihood wins and the trials alone
  /// steer the search (the GP's residual over the behaviour space), as EI with an uninformative
  /// prior would; when one does, it loses. The BO suite's "MLEI + flat" (docs/bo-benchmarks.md).
  bool flat_situation = false;
};
/// ei-intact (IT&E: EI, one intact map), mlei-map (MLEI, no simulated evidence, exact maps),
/// mlei-exact (MLEI, simulated evidence told as exact), mlei-learned (MLEI, simulated evidence, the gap
/// learned from the trials), mlei (each map's gaits predicted by every prior situation, integrated out
/// by their likelihoods, the gap learned: the default model) and mlei-max (the same, each (map,
/// situation) its own prior) and mlei-flat (mlei with the situation "none of the simulators", flat_situation).
const std::vector<RealityVariant>& reality_variants();

/// A robot the reality-gap experiment adapts.
struct RealityCondition {
  std::string name;  ///< e.g. "rear-leg-removed"
  std::string description;
  Situation situation;  ///< on flat ground, in the reality
  bool among_priors;    ///< whether the priors include this damage
};
/// The paper's two: the rear left leg removed (among the priors), shortened (not among them).
const std::vector<RealityCondition>& reality_conditions();

struct RealityGapOptions {
  std::filesystem::path maps = "results/hexapod_maps";  ///< the prior maps' cache (hexapod_priors.hpp)
  PriorMapOptions prior_maps;                           ///< how missing maps are built
  /// The realities (tasks::hexapod::reality_model specs): each is a separate table, and with
  /// several the replicates of all of them are also pooled into one.
  std::vector<std::string> realities{"default"};
  int replicates = 30;         ///< the paper had 5, on the robot
  int iterations = 10;         ///< trials per replicate (the paper's 10)
  int maps_per_replicate = 5;  ///< drawn per prior situation (35 maps for MLEI)
  std::vector<int> test_iterations{5, 10};
  std::uint64_t seed = 1;
  /// MLEI's model, as `mlei hexapod adapt --protocol mlei` (its defaults): the policy spread's
  /// scale (AdaptationOptions::policy_spread_scale) and the models' reward unit.
  double policy_spread_scale = AdaptationOptions{}.policy_spread_scale;
  bo::RewardUnit reward_unit = adaptation_bo_options().reward_unit;
  /// The variants to run (reality_variants() names), in this order; "mlei" is the reference of the
  /// tests. With simulated evidence the robot's program also runs each gait in the map simulator of
  /// every prior situation and tells the session those distances as the maps' predictions
  /// ("predictions"); the reality itself is never simulated.
  std::vector<std::string> variants{"ei-intact", "mlei-map", "mlei-exact", "mlei"};
  /// The gap prior of the variants that learn the gap (bo::Options::gap, in the models' unit), as
  /// `mlei hexapod adapt`'s default.
  bo::GapPrior gap = bo::GapPrior::learned();
  /// The MLEI variants' likelihood weight and prior scaling (bo::Options, as `mlei hexapod adapt`'s
  /// --likelihood-weight, --prior-scale-std, --prior-offset-std).
  double likelihood_weight = 1.0;
  gp::PriorScaling prior_scaling;
  /// The MLEI variants' GP signal standard deviation sigma_f (fixed, not fitted), in the models'
  /// unit: how much of a miss the smooth residual may explain before the gap must (1: `mlei
  /// hexapod adapt`'s).
  double signal_std = adaptation_bo_options().fit.initial_signal_std;
  /// How the MLEI variants make a situation's log-likelihood from its maps' (bo::Options::group_pooling).
  acquisition::GroupPooling group_pooling = adaptation_bo_options().group_pooling;
  /// How each reality's gap is measured, on the gaits of the first intact map (its seed is `seed`).
  std::size_t gap_gaits = 200;
  int threads = 0;  ///< sessions run at once (0 = all cores); the results do not depend on it
  /// How each replicate's session is opened (not an option of the run: the trials are the same
  /// either way): in this process (the default), or `mlei session` processes over pipes, as the
  /// command line does (apps/mlei/session_process.hpp), so that the experiment exercises the very
  /// interface a robot's program uses.
  session::ChannelOpener open_session = session::open_in_process;
  /// The sessions' folders (one per replicate, kept for inspection); replaced if it exists.
  std::filesystem::path work_dir;
  ProgressSink progress;

  /// Throws InputError naming the first bad field.
  void validate() const;
};

/// One trial, as the session proposed it and the reality answered.
struct RealityTrial {
  std::string prior;  ///< the map's file name
  std::size_t cell = 0;
  double predicted = 0;  ///< the map's distance for the cell
  double reward = 0;     ///< the distance walked in the reality (-1 when it turned over, as in the maps)
  /// The posterior mean of the chosen map's gap after the previous trials (m; NaN for an exact model).
  double gap = 0;
};

struct RealityRun {
  std::string reality, condition, variant;
  int replicate = 0;
  std::vector<RealityTrial> trials;
  std::vector<double> best;  ///< best distance after each trial
};

struct RealityGapResults {
  std::vector<std::string> variants;  ///< RealityGapOptions::variants
  std::vector<RealityRun> runs;       ///< reality-major, then condition, variant, replicate
  /// Per reality (RealityGapOptions::realities order) and condition (reality_conditions() order):
  /// quartiles and mlei against each other variant; then, with several realities, per condition
  /// over the replicates of every reality pooled.
  std::vector<std::vector<Comparison>> comparisons;
  std::vector<Comparison> pooled;
  /// Each reality's gap on the gaits of the first intact map.
  std::vector<GapMeasurement> gaps;
  double seconds = 0;
};

/// Builds the missing prior maps, measures each reality's gap, then runs every (reality, condition,
/// variant, replicate).
RealityGapResults run_reality_gap(const RealityGapOptions& options);

/// The tables of summary.txt: per reality, its gap, then per condition and test iteration the
/// median (quartiles) of each variant's best distance and mlei's two-sided Mann-Whitney U p-value
/// against each other variant; with several realities, the same over all of them pooled.
std::string format_reality_gap(const RealityGapResults& results, const RealityGapOptions& options);
/// One row per measured gait: cell, simulator, reality (distances in m); written atomically.
void write_gap_csv(const std::filesystem::path& path, const GapMeasurement& gap);

/// Writes trials.csv (one row per trial), summary.txt, gap.csv (each measured gait in the map
/// simulator and each reality) and setup.json into `out` (created), each atomically.
void write_reality_gap(const RealityGapResults& results, const RealityGapOptions& options,
                       const std::filesystem::path& out);

}  // namespace mlei::experiments
