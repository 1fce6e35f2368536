#pragma once
// The paper's hexapod adaptation experiments (section IV-B, Fig. 4 A-F): a robot in a situation
// it has no map for (unknown stairs, a damage) searches, by Bayesian optimisation over the cells
// of behavior-performance maps, for a gait that walks far in 10 s. Each replicate draws 5 of the
// maps of every prior situation; the variants are
//   ei-flat    EI with one map of the intact robot on flat ground (Intelligent Trial & Error);
//   ei-random  EI with a map drawn at random among the replicate's maps at every iteration;
//   ei-right   EI with one map of the actual stairs or damage (only when a prior situation is that);
//   mlei       MLEI over all the replicate's maps.
// A trial runs, in the target situation, the gait that the chosen map stores in the chosen cell.
// Which cells a map may propose is CellSet: its own (our default) or, as the paper's code does,
// only those filled in all the replicate's maps. There are no random trials: the first trial is
// the cell the maps predict best (IT&E). An evaluated (map, cell) pair is never proposed again.
// With pool_situations (our default), MLEI weighs a map by the likelihood of its whole situation.
// With GaitEvidence::kSimulated (our default), each gait run is also simulated in every prior
// situation, so every map's GP learns what its own situation predicts for that very gait.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "mlei/bo/optimizer.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/experiments/hexapod_priors.hpp"
#include "mlei/experiments/protocol.hpp"
#include "mlei/qd/grid_archive.hpp"

namespace mlei::experiments {

/// One of the paper's test situations with the prior situations it may draw on.
struct AdaptationCase {
  std::string id;  ///< "A".."F" (the panels of Fig. 4)
  std::string description;
  Situation target;
  std::vector<Situation> priors;  ///< the first one is the intact robot on flat ground (ei-flat)
  /// The prior situation of ei-right, "the prior corresponding to the real stairs or damage"
  /// (the paper's Fig. 4): the target itself, or for a damaged robot on stairs the intact robot on
  /// those stairs; -1 when no prior situation corresponds (then ei-right is unavailable).
  int right_prior = -1;
};

/// The six cases of Fig. 4 (see docs/hexapod-experiments.md for the choices the paper leaves open).
const std::vector<AdaptationCase>& paper_cases();
/// By id ("A".."F", case-insensitive); throws InputError listing the ids.
const AdaptationCase& paper_case(const std::string& id);
/// What a variant of the adaptation experiment searches and how it picks a map.
struct AdaptationVariant {
  enum class Maps {
    kFlat,   ///< one map of the intact robot on flat ground (Intelligent Trial & Error)
    kRight,  ///< one map of the case's right prior situation
    kAll,    ///< all the replicate's maps
  };
  std::string name;         ///< e.g. "mlei"
  std::string description;  ///< for tables and the help
  Maps maps;
  std::string selection;  ///< the prior-selection rule (selection/registry.hpp)
};

/// ei-flat, ei-random, ei-right, mlei (the header comment says what each does).
const std::vector<AdaptationVariant>& adaptation_variants();
/// Throws InputError for an unknown name, listing the known ones.
const AdaptationVariant& find_adaptation_variant(const std::string& name);

/// The variants a case runs when none are asked for: ei-flat, ei-random, mlei, and ei-right where
/// the case has a right prior.
std::vector<std::string> default_variants(const AdaptationCase& adaptation_case);

/// The cells a map may propose.
enum class CellSet {
  kOwn,           ///< every cell the map fills (each (map, cell) pair it has)
  kIntersection,  ///< the cells filled in all the replicate's maps, for every variant (the paper's code)
};
/// "own" / "intersection"; throws InputError on anything else.
CellSet parse_cell_set(const std::string& name);
std::string to_string(CellSet cells);

/// What the GP of a map takes as its value of a trial that ran another map's gait.
enum class GaitEvidence {
  kMapValue,   ///< the map's own value at the cell, with the policy spread's variance added
  kSimulated,  ///< the gait that ran, simulated in the map's situation: that very gait's prediction,
               ///< exact (no policy spread); one episode per prior situation and trial
};
/// "map" / "simulated"; throws InputError on anything else.
GaitEvidence parse_gait_evidence(const std::string& name);
std::string to_string(GaitEvidence evidence);

/// Every map of the case's prior situations as each prior situation predicts it (prior_map_evaluation):
/// evaluations.at(situation name)[k][s] is map k of that situation with its gaits simulated in the
/// case's prior situation s (the map itself where s is its own).
using MapEvaluations = std::map<std::string, std::vector<std::vector<qd::GridArchive>>>;
/// Loads (or computes and caches beside the maps) the first `maps_per_situation` maps of every prior
/// situation of the case, each evaluated in every prior situation.
MapEvaluations load_map_evaluations(const AdaptationCase& adaptation_case, const PriorMapOptions& options,
                                    const std::filesystem::path& dir);

/// The BO settings of the mlei protocol (AdaptationOptions::bo's default; the paper's are
/// adaptation_options(Protocol::kPaper).bo, adaptation_options.hpp). Both protocols: SE-ARD, noise
/// 1e-5, RPROP 300 iterations before every trial, sigma_f fixed at 1, warm-started fits, initial
/// length scale 0.2 in the unit cube of cell centres, i.e. one cell (the paper's inputs are bin
/// indices). mlei: rewards in the unit of the maps' spread (bo::RewardUnit::kPriorSpread, the
/// library's default), so sigma_f = 1 is that spread rather than 1 m, a fit also restarted from
/// the initial values, and each prior's gap to the robot learned (bo::GapPrior::learned()); the
/// paper's code models metres and trusts every map exactly.
bo::Options adaptation_bo_options();
/// bo::Options::policy_spread for maps listed situation by situation: each map gets `scale` x the
/// within-cell spread of its situation's maps (qd::within_cell_spread). Empty when scale is 0.
std::vector<double> situation_policy_spreads(const std::vector<std::vector<const qd::GridArchive*>>& situations,
                                             double scale);
/// "maps" (false) / "situations" (true); throws InputError on anything else.
bool parse_adaptation_priors(const std::string& name);

struct AdaptationOptions {
  AdaptationCase adaptation_case;
  std::vector<std::string> variants{"ei-flat", "ei-random", "ei-right", "mlei"};
  int replicates = 30;                      ///< the paper's 30
  int iterations = 10;                      ///< trials per replicate (the paper's code: 10; Fig. 4 shows 5)
  int maps_per_replicate = 5;               ///< maps drawn per prior situation (the paper's 5)
  std::vector<int> test_iterations{5, 10};  ///< where MLEI is compared with each baseline
  std::uint64_t seed = 1;
  int threads = 0;  ///< replicates run in parallel; results do not depend on it
  /// Where the run reports its trials (none by default; the CLI draws a bar).
  ProgressSink progress;
  /// Which preset the settings below came from (recorded in setup.json).
  Protocol protocol = Protocol::kMlei;
  /// The settings below that a protocol fixes default to the mlei protocol's
  /// (adaptation_protocol_settings, adaptation_options.hpp).
  CellSet cells = CellSet::kOwn;
  /// A map's value at a cell it does not fill, for the likelihood (prior::MapPrior): its nearest
  /// filled cells, with this multiple of the documented variance.
  double imputation_variance_scale = 1.0;
  /// Another map's gait in a cell is not this map's gait (bo::Options::policy_spread): with a
  /// scale s > 0, each map's GP adds the variance (s x d)^2 to every trial that ran another map's
  /// gait, d the within-cell spread of the replicate's maps of its situation
  /// (qd::within_cell_spread). 0: every gait of a cell counts as the map's own (the paper).
  /// Single-map variants run only their map's gaits: it does not change them.
  double policy_spread_scale = 1.0;
  /// The variants over all the maps (ei-random included): what a map's GP learns from a trial of
  /// another map's gait. With kSimulated the policy spread no longer enters (every trial's value
  /// is known to every map); an episode the simulator cannot run (thrown, unstable) falls back to
  /// kMapValue for that trial.
  GaitEvidence gait_evidence = GaitEvidence::kSimulated;
  /// The variants that weigh the replicate's maps (mlei, mlei-average, ei-combined) see each
  /// map's rewards shrunk toward the mean of its situation's drawn maps at the cell,
  /// m + beta (r - m) (experiments::shrink_to_cell_mean): MLEI's maximum over many maps favours the gaits
  /// whose own share r - m, the part of the promise their siblings do not confirm, is largest.
  /// The gaits run are unchanged; the policy spread is measured on the shrunk maps, and a simulated
  /// prediction (GaitEvidence::kSimulated) is shrunk toward its situation's cell mean alike.
  /// 1: the maps as they are, the default of both protocols (0.75 helped with GaitEvidence::kMapValue,
  /// not with kSimulated: docs/hexapod-experiments.md); ei-random and the single-map variants always.
  double cell_mean_shrinkage = 1.0;
  /// The prior situations (Situation::name(), e.g. "medium_stairs") whose maps the variants over
  /// all the maps (ei-random, mlei, mlei-sampled, mlei-average, ei-combined) use; empty: all the case's. An
  /// oracle's question: what would a variant get if it knew which situations to consider? The
  /// replicates draw the same maps either way, and the single-map variants are unchanged.
  std::vector<std::string> weighed_situations;
  /// The variants over all the maps (mlei, ei-random, ...): their priors are every drawn map as
  /// each prior situation predicts it (run_adaptation's evaluations), a situation's priors pooled by
  /// the mean of their log-likelihoods (they are told the same predictions), a map's sharing its
  /// gaits (bo::Options::policy_groups), the first trial the gait of the best mean prediction over
  /// the situations (selection::FirstTrial::kMean). Needs the simulated gait evidence and no shrinkage.
  bool situations_predict_every_map = true;
  /// MLEI weighs each map by the likelihood of its prior situation (the sum of the log-likelihoods
  /// of that situation's maps, bo::Options::likelihood_groups) instead of its own.
  bool pool_situations = true;
  /// GP, fit and search settings; initial_samples is forced to 0, selection and threads are set
  /// per variant.
  bo::Options bo = adaptation_bo_options();
  /// How the prior maps are built where missing (the maps themselves are run_adaptation's
  /// argument; recorded in setup.json so that a run can be repeated from it).
  PriorMapOptions maps;

  /// Throws InputError naming the first bad field (unknown variant, ei-right without a target
  /// prior, test iterations outside 1..iterations, ...).
  void validate() const;
};

/// One trial of one replicate.
struct AdaptationTrial {
  std::string situation;      ///< the situation of the map whose gait was run
  /// The situation whose prediction of that gait chose it (situations_predict_every_map), else the map's.
  std::string predicted_by;
  int map = -1;               ///< its index among that situation's maps
  std::size_t cell = 0;       ///< its cell
  double reward = 0;          ///< distance walked (-1 if the robot turned over)
  double predicted = 0;       ///< the map's reward for that cell (the prior)
  double best = 0;            ///< best reward so far
  double log_likelihood = 0;  ///< of the chosen map's GP before the trial
  /// The posterior mean of the chosen map's gap (m) before the trial; NaN with an exact gap prior.
  double gap = std::numeric_limits<double>::quiet_NaN();
  double seconds = 0;         ///< wall time of ask()
  bool repeat = false;        ///< an evaluated (map, cell) pair run again (every new one was exhausted)
};

struct AdaptationRun {
  std::string variant;
  int replicate = 0;
  std::size_t candidates = 0;  ///< cells searched
  std::size_t pairs = 0;       ///< (map, cell) pairs offered: the gaits the variant could run
  std::vector<AdaptationTrial> trials;
};

struct AdaptationResults {
  AdaptationOptions options;
  std::vector<AdaptationRun> runs;  ///< variant-major, replicate-minor
  /// Per prior situation, the mean number of cells its maps fill (map coverage).
  std::map<std::string, double> map_cells;
  double seconds = 0;
};

/// `maps[situation name]` holds every map of each prior situation of the case (at least
/// options.maps_per_replicate each); with situations_predict_every_map, `evaluations` holds each of
/// them evaluated in every prior situation (load_map_evaluations).
AdaptationResults run_adaptation(const AdaptationOptions& options,
                                 const std::map<std::string, std::vector<qd::GridArchive>>& maps,
                                 const MapEvaluations& evaluations = {});

}  // namespace mlei::experiments
