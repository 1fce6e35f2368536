#include "mlei/experiments/hexapod_priors.hpp"

#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "mlei/core/atomic_file.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/hash.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/qd/local_evaluation.hpp"
#include "mlei/qd/run.hpp"
#include "mlei/tasks/hexapod/episode.hpp"
#include "mlei/tasks/hexapod/repertoire.hpp"

namespace mlei::experiments {
namespace {

constexpr int kGenomeSize = 54;  // the paper's controller, with the knee-2 constraint

nlohmann::json build_record(const Situation& situation, const PriorMapOptions& o, int index) {
  const auto& me = o.map_elites;
  nlohmann::json record = {
      {"situation", situation.name()},
      {"index", index},
      {"evaluations", o.evaluations},
      {"seed", o.seed},
      {"initial", me.initial},
      {"batch", me.batch},
      {"mutation", to_string(me.variation.kind)},
      {"mutation_rate", me.variation.rate},
      {"grid_steps", me.variation.grid_steps},
      {"eta", me.variation.eta},
      {"controller", "54"},
      {"descriptor", "body-orientation"},
      // The robot of the paper's code (issue 8): a map built before these is refused.
      {"knee2_signal", "plus-zero"},
      {"orientation_binning", "round"},  // the descriptor's round(5 p) bins, not a CellLayout binning
      {"stairs", "five-steps-plateau"},
      {"max_distance", 3.0},
      {"turned_over_reward", tasks::hexapod::kTurnedOverReward}};
  // Only maps of other emitters say so: the paper's maps, cached before emitters existed, stay valid.
  if (!(me.emitters == qd::MapElitesOptions{}.emitters)) {
    record["emitters"] = qd::emitters_value(me.emitters);
    record["archive_learning_rate"] = me.archive_learning_rate;
    if (me.archive_learning_rate < 1) record["threshold_min"] = me.threshold_min;
  }
  return record;
}

// The cached map at `path`, or nothing if it is not there yet; a map built differently is an error.
std::optional<qd::GridArchive> load_cached(const std::filesystem::path& path, const nlohmann::json& expected) {
  std::filesystem::path record_path = path;
  record_path.replace_extension(".json");
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(record_path);
  if (!in)
    throw InputError(path.string() + " has no " + record_path.filename().string() +
                     " beside it, so how it was built is unknown; delete it or use another maps folder");
  nlohmann::json record;
  try {
    record = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(record_path.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (record != expected)
    throw InputError(path.string() + " was built with other settings (" + record.dump() + ", asked " + expected.dump() +
                     "); delete it or use another maps folder");
  qd::GridArchive map = io::load_map(path);
  if (map.genome_size() != kGenomeSize || !(map.shape() == prior_map_grid()))
    throw InputError(path.string() + " is not a 6-D body-orientation map of 54-parameter gaits");
  return map;
}

}  // namespace

std::string Situation::name() const {
  const std::string env_name = tasks::hexapod::to_string(env);
  return damage.intact() ? env_name : env_name + "/" + tasks::hexapod::to_string(damage);
}

std::string Situation::file_stem() const {
  return tasks::hexapod::to_string(env) + "-" + tasks::hexapod::to_string(damage);
}

bool Situation::operator==(const Situation& other) const { return env == other.env && damage == other.damage; }

Situation parse_situation(const std::string& text) {
  const std::size_t slash = text.find('/');
  Situation s;
  s.env = tasks::hexapod::parse_environment(text.substr(0, slash));
  if (slash != std::string::npos) s.damage = tasks::hexapod::parse_damage(text.substr(slash + 1));
  return s;
}

void PriorMapOptions::validate() const {
  prior_map_option_table().check_ranges(*this);  // each number's range (the table below)
  require(threads >= 0, "prior maps: threads must be >= 0");
  map_elites.validate();
}

void set_prior_map_emitters(PriorMapOptions& options, const nlohmann::json& spec, const std::string& what) {
  qd::MapElitesOptions& o = options.map_elites;
  o.emitters = qd::emitters_from_value(spec, what);
  o.archive_learning_rate = qd::default_archive_learning_rate(o.emitters);
  o.threshold_min = tasks::hexapod::kRewardLowerBound;
}

const OptionTable<PriorMapOptions>& prior_map_option_table() {
  using O = PriorMapOptions;
  static const OptionTable<O> table(
      "prior map options",
      with_ranges<O>(
          {plain_option<O, int>(
               "maps_per_situation", "maps built per prior situation (the paper: 15)",
               [](O & o) -> auto& { return o.maps_per_situation; }),
           plain_option<O, std::uint64_t>(
               "evaluations", "MAP-Elites evaluations per map", [](O & o) -> auto& { return o.evaluations; }),
           plain_option<O, std::uint64_t>(
               "seed", "seed of the maps (map k of a situation uses a stream derived from it)",
               [](O & o) -> auto& { return o.seed; }),
           {"emitters",
            "emitters of the maps' MAP-Elites, sharing its batches of 200 (as mlei map-elites --emitters; the paper: "
            "mutation)",
            OptionKind::kText,
            [](const O& o) { return qd::emitters_value(o.map_elites.emitters); },
            [](O& o, const nlohmann::json& v) { set_prior_map_emitters(o, v, "prior maps' emitters"); },
            {}}},
          {{"maps_per_situation", OptionRange::at_least(1)}, {"evaluations", OptionRange::at_least(1)}}));
  return table;
}

CellLayout prior_map_grid() {
  return tasks::hexapod::descriptor_grid(tasks::hexapod::DescriptorKind::kBodyOrientation);
}

qd::GridArchive build_prior_map(const Situation& situation, const PriorMapOptions& o, int index) {
  o.validate();
  auto scenario = std::make_shared<const tasks::hexapod::Scenario>(situation.env, situation.damage,
                                                                   tasks::hexapod::ControllerKind::k54);
  const qd::Evaluator evaluate =
      tasks::hexapod::make_evaluator(scenario, tasks::hexapod::DescriptorKind::kBodyOrientation);
  // Seeded by a hash of the situation's name, so a situation's maps are the same whatever
  // experiment asks for them and in whatever order. Its basis is FNV's with the last decimal digit
  // missing, as it was first written: kept, so that maps built before are built again the same.
  const std::uint64_t name_hash = Fnv1a(1469598103934665603ULL).add(situation.file_stem()).value();
  const std::uint64_t seed = derive_seed(o.seed, {name_hash, static_cast<std::uint64_t>(index)});
  qd::MapElites me(qd::GridArchive(prior_map_grid(), kGenomeSize), o.map_elites, seed);
  qd::RunOptions run;
  run.evaluations = o.evaluations;
  run.qd_offset = tasks::hexapod::kRewardLowerBound;
  run.task = "hexapod " + scenario->name();
  run.progress = o.progress;
  qd::run_map_elites(
      me, [&](const std::vector<Vector>& g) { return qd::evaluate_batch(g, evaluate, o.threads); }, run);
  return me.archive();
}

std::filesystem::path prior_map_path(const std::filesystem::path& dir, const Situation& situation, int k) {
  return dir / (situation.file_stem() + "-" + std::to_string(k) + ".bin");
}

std::vector<int> draw_map_indices(int n, int k, Rng& rng) {
  require(k >= 0 && k <= n, "draw_map_indices: cannot draw " + std::to_string(k) + " of " + std::to_string(n));
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = i;
  for (int i = 0; i < k; ++i) {
    const std::size_t j = static_cast<std::size_t>(i) + rng.index(static_cast<std::size_t>(n - i));
    std::swap(all[static_cast<std::size_t>(i)], all[j]);
  }
  all.resize(static_cast<std::size_t>(k));
  return all;
}

std::vector<qd::GridArchive> prior_maps(const Situation& situation, const PriorMapOptions& o,
                                        const std::filesystem::path& dir) {
  o.validate();
  std::filesystem::create_directories(dir);
  std::vector<qd::GridArchive> maps;
  for (int k = 0; k < o.maps_per_situation; ++k) {
    const std::filesystem::path path = prior_map_path(dir, situation, k);
    const nlohmann::json record = build_record(situation, o, k);
    if (auto cached = load_cached(path, record)) {
      maps.push_back(std::move(*cached));
      continue;
    }
    PriorMapOptions labelled = o;
    labelled.progress = relabel(o.progress, "prior map " + std::to_string(k + 1) + "/" +
                                                std::to_string(o.maps_per_situation) + " of " + situation.name());
    qd::GridArchive map = build_prior_map(situation, labelled, k);
    require(!map.empty(), "prior map " + path.string() + ": MAP-Elites found no gait that stays alive");
    // The map first, then its record: a map without a record is never trusted (see load_cached).
    io::save_map(path, map);
    std::filesystem::path record_path = path;
    record_path.replace_extension(".json");
    write_file_atomically(record_path, record.dump(2) + "\n");
    maps.push_back(std::move(map));
  }
  return maps;
}

std::filesystem::path prior_map_evaluation_path(const std::filesystem::path& dir, const Situation& situation, int k,
                                                const Situation& in) {
  return dir / (situation.file_stem() + "-" + std::to_string(k) + "@" + in.file_stem() + ".bin");
}

qd::GridArchive prior_map_evaluation(const Situation& situation, int k, const Situation& in, const PriorMapOptions& o,
                                     const std::filesystem::path& dir) {
  o.validate();
  const std::filesystem::path map_path = prior_map_path(dir, situation, k);
  std::optional<qd::GridArchive> map = load_cached(map_path, build_record(situation, o, k));
  require(map.has_value(), map_path.string() + " is missing: build the maps first (prior_maps)");
  if (in == situation) return std::move(*map);
  const std::filesystem::path path = prior_map_evaluation_path(dir, situation, k, in);
  nlohmann::json record = build_record(situation, o, k);
  record["evaluated_in"] = in.name();
  if (auto cached = load_cached(path, record)) return std::move(*cached);
  const tasks::hexapod::Scenario simulator(in.env, in.damage, tasks::hexapod::ControllerKind::k54);
  const std::vector<const qd::Elite*> elites = map->elites();
  std::vector<double> rewards(elites.size());
  parallel_for(elites.size(), o.threads,
               [&](std::size_t i) { rewards[i] = tasks::hexapod::evaluate(simulator, elites[i]->genome).reward; });
  qd::GridArchive evaluated(map->shape(), map->genome_size());
  for (std::size_t i = 0; i < elites.size(); ++i)
    evaluated.insert(elites[i]->descriptor, rewards[i], elites[i]->genome);
  require(evaluated.size() == map->size(), "prior map evaluation: " + map_path.string() + " has two gaits in a cell");
  io::save_map(path, evaluated);
  std::filesystem::path record_path = path;
  record_path.replace_extension(".json");
  write_file_atomically(record_path, record.dump(2) + "\n");
  return evaluated;
}

}  // namespace mlei::experiments
