#pragma once
// The behavior-performance maps of the paper's hexapod experiments (section IV-B-3): for each
// situation (an environment and a damage), several maps built by MAP-Elites with the 54-parameter
// controller and the body-orientation descriptor. Maps are cached in a folder, one file per map,
// so the adaptation experiments reuse them and an interrupted build resumes at the next map.
//
//   <dir>/<env>-<damage>-<k>.bin    map k of the situation (mlei binary map, docs/map-format.md)
//   <dir>/<env>-<damage>-<k>.json   how it was built (evaluations, seed, batch sizes)
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mlei/core/option_table.hpp"
#include "mlei/core/progress.hpp"
#include "mlei/core/random.hpp"
#include "mlei/qd/grid_archive.hpp"
#include "mlei/qd/map_elites.hpp"
#include "mlei/tasks/hexapod/scenario.hpp"

namespace mlei::experiments {

/// Where the robot is and what is broken, e.g. "hard_stairs" or "flat/remove:1".
struct Situation {
  tasks::hexapod::Environment env = tasks::hexapod::Environment::kFlat;
  tasks::hexapod::Damage damage;

  /// "<env>" for the intact robot, else "<env>/<damage spec>".
  std::string name() const;
  /// The file stem of its maps: "<env>-<damage spec or none>".
  std::string file_stem() const;
  bool operator==(const Situation& other) const;
};

/// Parses "<env>" or "<env>/<damage spec>" (tasks::hexapod::parse_environment, parse_damage); throws
/// InputError naming the bad part.
Situation parse_situation(const std::string& text);

struct PriorMapOptions {
  /// Maps per situation (the paper: 15, of which each replicate uses 5).
  int maps_per_situation = 15;
  /// MAP-Elites evaluations per map. The paper does not give its budget; 20 000 evaluations
  /// (100 batches of 200) take about 80 s per map on 2 cores here.
  std::uint64_t evaluations = 20000;
  qd::MapElitesOptions map_elites;  ///< 200 initial genomes, batches of 200, grid mutation
  std::uint64_t seed = 1;           ///< map k of a situation uses a stream derived from (seed, situation, k)
  int threads = 0;                  ///< 0 = all cores; the maps do not depend on it
  /// Where each map's MAP-Elites run reports, labelled "prior map k/n of <situation>" (none by default).
  ProgressSink progress;

  /// Throws InputError naming the first bad field.
  void validate() const;
};

/// `options`' MAP-Elites run with the emitters of `spec` (qd::emitters_from_value: the text
/// "mutation", "cma-mae:5", or a JSON array), with their archive learning rate and the hexapod's
/// reward floor as the threshold of a CMA-MAE archive. InputError names `what`.
void set_prior_map_emitters(PriorMapOptions& options, const nlohmann::json& spec, const std::string& what);

/// PriorMapOptions as data (setup.json's "maps"): maps_per_situation, evaluations, seed, emitters.
const OptionTable<PriorMapOptions>& prior_map_option_table();

/// The grid of every prior map: 6-D body orientation, 5 Floor bins per dimension (the paper's).
CellLayout prior_map_grid();

/// The maps of `situation`, loaded from `dir` or, for the missing ones, built and saved there.
/// A cached map built with other settings (evaluations, seed, batch sizes) is refused with an
/// InputError naming the file, never silently mixed in.
std::vector<qd::GridArchive> prior_maps(const Situation& situation, const PriorMapOptions& options,
                                        const std::filesystem::path& dir);

/// Where prior_maps keeps map k of a situation: <dir>/<file_stem>-<k>.bin.
std::filesystem::path prior_map_path(const std::filesystem::path& dir, const Situation& situation, int k);

/// `k` distinct indices out of 0..n-1, in the order drawn (a partial Fisher-Yates shuffle): the maps
/// a replicate draws from a situation's n.
std::vector<int> draw_map_indices(int n, int k, Rng& rng);

/// Map k of `situation` with every gait simulated in the situation `in`: the same cells and genomes,
/// the rewards `in`'s simulator gives them (-1 for a robot that turned over, 0 where the simulation
/// failed), i.e. what that situation predicts for the map's gaits. Loaded from `dir` or computed (on
/// options.threads) and saved there beside the map, with a record of the map's and `in`; the map
/// itself must be there (prior_maps). With in == situation it is the map.
qd::GridArchive prior_map_evaluation(const Situation& situation, int k, const Situation& in,
                                     const PriorMapOptions& options, const std::filesystem::path& dir);

/// Where prior_map_evaluation keeps it: <dir>/<file_stem>-<k>@<in's file_stem>.bin.
std::filesystem::path prior_map_evaluation_path(const std::filesystem::path& dir, const Situation& situation, int k,
                                                const Situation& in);

/// Builds one map (no cache): MAP-Elites on the situation's simulator.
qd::GridArchive build_prior_map(const Situation& situation, const PriorMapOptions& options, int index);

}  // namespace mlei::experiments
