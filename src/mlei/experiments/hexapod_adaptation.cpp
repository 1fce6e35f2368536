#include "mlei/experiments/hexapod_adaptation.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"
#include "mlei/experiments/adaptation_options.hpp"
#include "mlei/experiments/map_shrinkage.hpp"
#include "mlei/experiments/replicates.hpp"
#include "mlei/experiments/simulated_predictions.hpp"
#include "mlei/prior/map_prior.hpp"
#include "mlei/qd/map_priors.hpp"
#include "mlei/tasks/hexapod/episode.hpp"

namespace mlei::experiments {
namespace {

Situation at(tasks::hexapod::Environment env, const char* damage = "none") {
  return Situation{env, tasks::hexapod::parse_damage(damage)};
}

// One map of the replicate, known by its situation and its index among that situation's maps.
struct MapRef {
  const qd::GridArchive* map;
  std::string situation;
  int index;
  const qd::GridArchive* original = nullptr;  // the map as built, when `map` is a shrunk copy
  std::string view;  // situations_predict_every_map: the situation whose predictions `map` holds
};

std::vector<std::size_t> filled_cells(const std::vector<MapRef>& maps, qd::CellsFilled which) {
  std::vector<const qd::GridArchive*> archives;
  for (const MapRef& m : maps) archives.push_back(m.map);
  return qd::filled_cells(archives, which);
}

std::vector<MapRef> all_maps(const std::vector<std::vector<MapRef>>& drawn) {
  std::vector<MapRef> maps;
  for (const auto& per_situation : drawn) maps.insert(maps.end(), per_situation.begin(), per_situation.end());
  return maps;
}

// A map's empty cells are imputed from its nearest filled ones (MapPrior), never a constant.
prior::PriorPtr map_prior(const MapRef& m, double variance_scale) {
  return qd::archive_prior(*m.map, m.situation + "#" + std::to_string(m.index),
                           prior::EmptyCells::nearest(variance_scale));
}

// The drawn maps of the situations named (all of them when none is).
std::vector<std::vector<MapRef>> situations_kept(const std::vector<std::vector<MapRef>>& drawn,
                                                 const std::vector<std::string>& names) {
  if (names.empty()) return drawn;
  std::vector<std::vector<MapRef>> kept;
  for (const std::vector<MapRef>& siblings : drawn)
    if (std::find(names.begin(), names.end(), siblings.front().situation) != names.end()) kept.push_back(siblings);
  return kept;
}

// The drawn maps, each situation's shrunk toward its cell means; `store` keeps the copies.
std::vector<std::vector<MapRef>> shrunk_maps(const std::vector<std::vector<MapRef>>& drawn, double beta,
                                             std::vector<std::vector<qd::GridArchive>>& store) {
  std::vector<std::vector<MapRef>> out;
  for (const std::vector<MapRef>& siblings : drawn) {
    std::vector<const qd::GridArchive*> archives;
    for (const MapRef& m : siblings) archives.push_back(m.map);
    store.push_back(shrink_to_cell_mean(archives, beta));
    out.emplace_back();
    for (std::size_t k = 0; k < siblings.size(); ++k) {
      MapRef shrunk = siblings[k];
      shrunk.map = &store.back()[k];
      shrunk.original = siblings[k].map;
      out.back().push_back(std::move(shrunk));
    }
  }
  return out;
}

// The mean of the situation's maps as built at the cell, over those that fill it (NaN if none).
double cell_mean(const std::vector<MapRef>& siblings, std::size_t cell) {
  double sum = 0;
  int n = 0;
  for (const MapRef& m : siblings)
    if (const qd::Elite* e = (m.original ? m.original : m.map)->at(cell)) sum += e->reward, ++n;
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

// The simulators of the weighed situations, in their order.
std::vector<const tasks::hexapod::Scenario*> weighed_simulators(
    const std::vector<std::vector<MapRef>>& weighed,
    const std::map<std::string, tasks::hexapod::Scenario>& simulators) {
  std::vector<const tasks::hexapod::Scenario*> out;
  for (const std::vector<MapRef>& siblings : weighed) out.push_back(&simulators.at(siblings.front().situation));
  return out;
}

// GaitEvidence::kSimulated: what each map, situation by situation as in `groups`, predicts for
// `genome` run in `cell`: the gait simulated in the map's situation, shrunk toward that
// situation's cell mean as the map's own values are (m + beta (r - m)). NaN where the
// simulator could not run it.
std::vector<double> simulated_predictions(const std::vector<std::vector<MapRef>>& groups,
                                          const std::map<std::string, tasks::hexapod::Scenario>& simulators,
                                          const Vector& genome, std::size_t cell, double beta) {
  std::vector<double> per_situation = simulate_in_each(weighed_simulators(groups, simulators), genome);
  std::vector<std::size_t> counts;
  for (std::size_t s = 0; s < groups.size(); ++s) {
    counts.push_back(groups[s].size());
    if (!groups[s].front().original) continue;  // shrunk maps (a situation's are shrunk together)
    const double mean = cell_mean(groups[s], cell);
    if (!std::isnan(mean)) per_situation[s] = mean + beta * (per_situation[s] - mean);
  }
  return situation_major_predictions(per_situation, counts);
}

// situations_predict_every_map: the priors of the variants over all the maps, every weighed map as each
// weighed situation predicts it (map-major), and the BO's groups: a situation's priors stand or fall
// together, a map's share its gaits.
std::vector<MapRef> every_map_as_predicted(const std::vector<std::vector<MapRef>>& weighed, const AdaptationCase& c,
                                           const MapEvaluations& evaluations, bo::Options& bo) {
  std::vector<MapRef> priors;
  const std::vector<MapRef> maps = all_maps(weighed);
  bo.likelihood_groups.clear();
  for (std::size_t m = 0; m < maps.size(); ++m)
    for (std::size_t j = 0; j < weighed.size(); ++j) {
      const std::string& view = weighed[j].front().situation;
      const auto in =
          std::find_if(c.priors.begin(), c.priors.end(), [&](const Situation& s) { return s.name() == view; });
      const auto& of_map = evaluations.at(maps[m].situation).at(static_cast<std::size_t>(maps[m].index));
      priors.push_back(MapRef{&of_map.at(static_cast<std::size_t>(in - c.priors.begin())), maps[m].situation,
                              maps[m].index, nullptr, view});
      bo.likelihood_groups.push_back(static_cast<int>(j));
      bo.policy_groups.push_back(static_cast<int>(m));
    }
  bo.group_pooling = acquisition::GroupPooling::kMean;
  bo.first_trial = selection::FirstTrial::kMean;
  bo.policy_spread.clear();  // every trial's value is told to every prior (the simulated evidence)
  return priors;
}

AdaptationRun run_one(const AdaptationOptions& o, const std::string& variant, int replicate,
                      const std::vector<std::vector<MapRef>>& drawn_maps, const tasks::hexapod::Scenario& target,
                      const std::map<std::string, tasks::hexapod::Scenario>& simulators,
                      const MapEvaluations& evaluations, Progress& progress) {
  const AdaptationCase& c = o.adaptation_case;
  std::vector<MapRef> maps;
  std::vector<std::vector<MapRef>> weighed;  // maps, situation by situation (the variants over all the maps)
  const AdaptationVariant& v = find_adaptation_variant(variant);
  // Only the variants that weigh the maps against each other (below) model them as siblings.
  const bool weighs = v.maps == AdaptationVariant::Maps::kAll && v.selection != "random";
  std::vector<std::vector<qd::GridArchive>> shrunk;
  shrunk.reserve(drawn_maps.size());  // the MapRefs point into it
  const std::vector<std::vector<MapRef>> drawn =
      weighs && o.cell_mean_shrinkage < 1 ? shrunk_maps(drawn_maps, o.cell_mean_shrinkage, shrunk) : drawn_maps;
  bo::Options bo = run_bo_options(o.bo, v.selection, derive_seed(o.seed, {static_cast<std::uint64_t>(replicate)}));
  bo.initial_samples = 0;
  if (v.maps == AdaptationVariant::Maps::kAll) {
    weighed = situations_kept(drawn, o.weighed_situations);
    maps = all_maps(weighed);
    if ((v.selection == "mlei" || v.selection == "average" || v.selection == "sample") &&
        o.pool_situations)  // only MLEI (its model average, its posterior sampling) weighs its maps
      for (std::size_t s = 0; s < weighed.size(); ++s)
        bo.likelihood_groups.insert(bo.likelihood_groups.end(), weighed[s].size(), static_cast<int>(s));
    std::vector<std::vector<const qd::GridArchive*>> situations;
    for (const std::vector<MapRef>& siblings : weighed) {
      situations.emplace_back();
      for (const MapRef& m : siblings) situations.back().push_back(m.map);
    }
    bo.policy_spread = situation_policy_spreads(situations, o.policy_spread_scale);  // kSimulated: its fallback
    if (o.situations_predict_every_map) maps = every_map_as_predicted(weighed, c, evaluations, bo);
  } else {  // one map: every trial runs its own gaits, so the policy spread does not arise
    const int situation = v.maps == AdaptationVariant::Maps::kFlat ? 0 : c.right_prior;
    maps.push_back(drawn[static_cast<std::size_t>(situation)].front());
  }
  // Own cells: the union of the variant's maps (each map proposes only those it fills). The
  // intersection: the cells of all the replicate's maps, whatever the variant (the paper's code).
  const std::vector<std::size_t> cells = o.cells == CellSet::kOwn
                                             ? filled_cells(maps, qd::CellsFilled::kInAny)
                                             : filled_cells(all_maps(drawn), qd::CellsFilled::kInAll);
  require(!cells.empty(), "hexapod adaptation: the maps of replicate " + std::to_string(replicate) +
                              " share no filled cell; build the maps with more evaluations or use the own cells");
  const CellLayout& grid = maps.front().map->shape();
  const Matrix candidates = qd::cell_centers(grid, cells);
  std::vector<prior::PriorPtr> priors;
  for (const MapRef& m : maps) priors.push_back(map_prior(m, o.imputation_variance_scale));

  bo::Optimizer opt(Box::unit(grid.dims()), candidates, priors, bo);
  AdaptationRun run;
  run.variant = variant;
  run.replicate = replicate;
  run.candidates = cells.size();
  for (std::size_t c : cells)
    for (const MapRef& m : maps) run.pairs += m.map->at(c) != nullptr;
  double best = -std::numeric_limits<double>::infinity();
  for (int t = 0; t < o.iterations; ++t) {
    const bo::Suggestion s = opt.ask();
    const MapRef& m = maps[static_cast<std::size_t>(s.prior)];
    const std::size_t cell = cells[static_cast<std::size_t>(s.candidate)];
    const qd::Elite* elite = m.map->at(cell);
    AdaptationTrial trial;
    trial.situation = m.situation;
    trial.predicted_by = m.view.empty() ? m.situation : m.view;
    trial.map = m.index;
    trial.cell = cell;
    trial.predicted = (m.original ? m.original : m.map)->at(cell)->reward;  // what the map promised
    trial.reward = tasks::hexapod::evaluate(target, elite->genome).reward;
    trial.log_likelihood = s.log_likelihoods.at(static_cast<std::size_t>(s.prior));
    if (!s.gap_stds.empty()) trial.gap = s.gap_stds[static_cast<std::size_t>(s.prior)] * opt.reward_unit();
    trial.seconds = s.seconds;
    trial.repeat = s.repeat;
    best = std::max(best, trial.reward);
    trial.best = best;
    if (o.situations_predict_every_map && !weighed.empty())
      opt.tell(s.x, trial.reward,
               map_major_predictions(simulate_in_each(weighed_simulators(weighed, simulators), elite->genome),
                                     maps.size() / weighed.size()));
    else if (o.gait_evidence == GaitEvidence::kSimulated && !weighed.empty())
      opt.tell(s.x, trial.reward,
               simulated_predictions(weighed, simulators, elite->genome, cell, o.cell_mean_shrinkage));
    else
      opt.tell(s.x, trial.reward);
    run.trials.push_back(trial);
    progress.advance();
  }
  return run;
}

}  // namespace

const std::vector<AdaptationVariant>& adaptation_variants() {
  using Maps = AdaptationVariant::Maps;
  static const std::vector<AdaptationVariant> variants = {
      {"ei-flat", "EI, one map of the intact robot on flat ground (IT&E)", Maps::kFlat, "fixed"},
      {"ei-random", "EI, a map drawn at random among the replicate's at every trial", Maps::kAll, "random"},
      {"ei-right", "EI, one map of the actual stairs or damage", Maps::kRight, "fixed"},
      {"mlei", "MLEI over all the replicate's maps", Maps::kAll, "mlei"},
      {"mlei-sampled",
       "MLEI over the maps of one situation drawn at every trial with the probability its likelihood gives it",
       Maps::kAll, "sample"},
      {"mlei-average", "EI averaged over all the replicate's maps, weighted by their likelihoods (model averaging)",
       Maps::kAll, "average"},
      {"ei-combined",
       "EI under one GP whose mean is a weighted sum of all the replicate's maps (weights integrated out)", Maps::kAll,
       "combine"},
  };
  return variants;
}

const AdaptationVariant& find_adaptation_variant(const std::string& name) {
  return find_variant(adaptation_variants(), name, "hexapod adaptation");
}

constexpr NameTable<CellSet, 2> kCellSets{{{CellSet::kOwn, "own"}, {CellSet::kIntersection, "intersection"}}};
constexpr NameTable<GaitEvidence, 2> kGaitEvidences{
    {{GaitEvidence::kMapValue, "map"}, {GaitEvidence::kSimulated, "simulated"}}};

CellSet parse_cell_set(const std::string& name) { return parse_name(kCellSets, name, "cell set"); }
std::string to_string(CellSet cells) { return name_of(kCellSets, cells); }
GaitEvidence parse_gait_evidence(const std::string& name) { return parse_name(kGaitEvidences, name, "gait evidence"); }
std::string to_string(GaitEvidence evidence) { return name_of(kGaitEvidences, evidence); }

bo::Options adaptation_bo_options() {
  bo::Options o;
  o.fit.fit_signal_variance = false;  // sigma_f^2 = 1 (Limbo's SquaredExpARD in the paper's code)
  o.fit.warm_start = true;
  // The paper's GP inputs are bin indices 0..4, ours the cell centres (k + 0.5) / 5: a length
  // scale of one bin is 0.2 here.
  o.fit.initial_length_scale = 0.2;
  o.fit.restart_from_initial = true;
  // The paper's code models rewards in metres, so its sigma_f = 1 m exceeds the spread of any map
  // (0.27-0.54 m): the likelihood then hardly tells the situations apart. Ours models them in the
  // unit of the maps' spread, the library's default.
  o.reward_unit = bo::RewardUnit::kPriorSpread;
  // No situation's simulator is the robot: each prior's gap to it is integrated out (docs/trust.md).
  // Measured with every situation predicting every map, over five runs of A-F
  // (docs/hexapod-experiments.md); the paper's code trusts every map exactly.
  o.gap = bo::GapPrior::learned();
  return o;
}

std::vector<double> situation_policy_spreads(const std::vector<std::vector<const qd::GridArchive*>>& situations,
                                             double scale) {
  std::vector<double> spreads;
  if (scale == 0) return spreads;
  for (const auto& siblings : situations)
    spreads.insert(spreads.end(), siblings.size(), scale * qd::within_cell_spread(siblings));
  return spreads;
}

bool parse_adaptation_priors(const std::string& name) {
  if (name == "maps") return false;
  if (name == "situations") return true;
  throw InputError("unknown priors '" + name + "' (expected maps or situations)");
}

const std::vector<AdaptationCase>& paper_cases() {
  using tasks::hexapod::Environment;
  static const std::vector<AdaptationCase> cases = [] {
    const std::vector<Situation> terrains{at(Environment::kFlat), at(Environment::kEasyStairs),
                                          at(Environment::kMediumStairs), at(Environment::kHardStairs)};
    const std::vector<Situation> terrains_but_medium{at(Environment::kFlat), at(Environment::kEasyStairs),
                                                     at(Environment::kHardStairs)};
    std::vector<Situation> damages{at(Environment::kFlat)};
    for (int leg = 0; leg < 6; ++leg)
      damages.push_back(at(Environment::kFlat, ("remove:" + std::to_string(leg)).c_str()));
    return std::vector<AdaptationCase>{
        {"A", "intact robot on hard stairs; stairs priors including the hard stairs (20 maps)",
         at(Environment::kHardStairs), terrains, 3},
        {"B", "intact robot on medium stairs; stairs priors without the medium stairs (15 maps)",
         at(Environment::kMediumStairs), terrains_but_medium, -1},
        {"C",
         "left middle leg removed, on hard stairs; stairs priors including the hard stairs, no damage prior (20 maps)",
         at(Environment::kHardStairs, "remove:1"), terrains, 3},
        {"D", "left middle leg removed, on medium stairs; stairs priors without the medium stairs (15 maps)",
         at(Environment::kMediumStairs, "remove:1"), terrains_but_medium, -1},
        {"E", "left middle leg removed, on flat ground; priors of the intact robot and each removed leg (35 maps)",
         at(Environment::kFlat, "remove:1"), damages, 2},
        {"F", "front right and middle left legs shortened, on flat ground; the same 35 damage priors",
         at(Environment::kFlat, "shorten:1,shorten:3"), damages, -1},
    };
  }();
  return cases;
}

const AdaptationCase& paper_case(const std::string& id) {
  std::string up = id;
  std::transform(up.begin(), up.end(), up.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
  for (const AdaptationCase& c : paper_cases())
    if (c.id == up) return c;
  throw InputError("unknown hexapod case '" + id + "' (choose A, B, C, D, E or F: the panels of the paper's Fig. 4)");
}

std::vector<std::string> default_variants(const AdaptationCase& adaptation_case) {
  if (adaptation_case.right_prior < 0) return {"ei-flat", "ei-random", "mlei"};
  return {"ei-flat", "ei-random", "ei-right", "mlei"};
}

void AdaptationOptions::validate() const {
  adaptation_option_table().check_ranges(*this);  // each number's range (adaptation_options.cpp)
  const AdaptationCase& c = adaptation_case;
  require(!c.priors.empty(), "hexapod adaptation: the case has no prior situation");
  require(c.priors.front() == Situation{},
          "hexapod adaptation: the first prior situation must be the intact robot on flat ground");
  require(c.right_prior >= -1 && c.right_prior < static_cast<int>(c.priors.size()),
          "hexapod adaptation: the ei-right prior situation is not one of the case's");
  require(!variants.empty(), "hexapod adaptation: no variant to run");
  for (const std::string& v : variants) {
    require(std::count(variants.begin(), variants.end(), v) == 1,
            "hexapod adaptation: the variant '" + v + "' is named twice");
    require(find_adaptation_variant(v).maps != AdaptationVariant::Maps::kRight || c.right_prior >= 0,
            "hexapod adaptation: ei-right needs maps of the actual stairs or damage of " + c.target.name() +
                ", and case " + c.id + " has none among its priors");
  }
  std::string known;
  for (const Situation& p : c.priors) known += (known.empty() ? "" : ", ") + p.name();
  for (const std::string& name : weighed_situations) {
    require(std::any_of(c.priors.begin(), c.priors.end(), [&](const Situation& p) { return p.name() == name; }),
            "hexapod adaptation: '" + name + "' is not a prior situation of case " + c.id + " (" + known + ")");
    require(std::count(weighed_situations.begin(), weighed_situations.end(), name) == 1,
            "hexapod adaptation: the situation '" + name + "' is named twice");
  }
  for (int t : test_iterations)
    require(t >= 1 && t <= iterations,
            "hexapod adaptation: test iteration " + std::to_string(t) + " is outside 1.." + std::to_string(iterations));
  require(policy_spread_scale == 0 || maps_per_replicate >= 2,
          "hexapod adaptation: the policy spread is measured between a situation's maps: it needs at least 2 maps "
          "per replicate (or policy spread 0, --policy-spread 0)");
  require(!situations_predict_every_map || (gait_evidence == GaitEvidence::kSimulated && cell_mean_shrinkage == 1),
          "hexapod adaptation: every map predicted by every situation needs the simulated gait evidence and no "
          "shrinkage (--gait-evidence simulated --shrinkage 1); with --priors maps each map predicts its own gaits");
}

AdaptationResults run_adaptation(const AdaptationOptions& o,
                                 const std::map<std::string, std::vector<qd::GridArchive>>& maps,
                                 const MapEvaluations& evaluations) {
  o.validate();
  const AdaptationCase& c = o.adaptation_case;
  for (const Situation& s : c.priors) {
    const auto it = maps.find(s.name());
    require(it != maps.end(), "hexapod adaptation: no maps for the prior situation " + s.name());
    require(static_cast<int>(it->second.size()) >= o.maps_per_replicate,
            "hexapod adaptation: " + s.name() + " has " + std::to_string(it->second.size()) + " maps, fewer than the " +
                std::to_string(o.maps_per_replicate) + " each replicate draws");
  }
  if (o.situations_predict_every_map)
    for (const Situation& s : c.priors) {
      const auto it = evaluations.find(s.name());
      require(it != evaluations.end() && it->second.size() >= maps.at(s.name()).size(),
              "hexapod adaptation: the maps of " + s.name() + " are not evaluated in every prior situation (" +
                  "load_map_evaluations)");
      for (const auto& of_map : it->second)
        require(of_map.size() == c.priors.size(), "hexapod adaptation: a map of " + s.name() +
                                                      " is not evaluated in each of the case's prior situations");
    }
  const bool same_draws = std::all_of(c.priors.begin(), c.priors.end(), [&](const Situation& s) {
    return static_cast<int>(maps.at(s.name()).size()) == o.maps_per_replicate;
  });
  require(o.replicates == 1 || !same_draws,
          "hexapod adaptation: every replicate would draw all " + std::to_string(o.maps_per_replicate) +
              " maps of each situation, so MLEI's replicates would be one run repeated and the tests meaningless: "
              "draw fewer maps per replicate (--maps-per-replicate), build more (--maps-per-situation) or run one "
              "replicate");
  // Each replicate's maps, drawn once and shared by its variants (common random numbers).
  std::vector<std::vector<std::vector<MapRef>>> drawn(static_cast<std::size_t>(o.replicates));
  for (int r = 0; r < o.replicates; ++r) {
    Rng rng(o.seed, {stream_tag("maps"), static_cast<std::uint64_t>(r)});
    for (const Situation& s : c.priors) {
      const auto& all = maps.at(s.name());
      std::vector<MapRef> chosen;
      for (int k : draw_map_indices(static_cast<int>(all.size()), o.maps_per_replicate, rng))
        chosen.push_back(MapRef{&all[static_cast<std::size_t>(k)], s.name(), k, nullptr, {}});
      drawn[static_cast<std::size_t>(r)].push_back(std::move(chosen));
    }
  }
  const tasks::hexapod::Scenario target(c.target.env, c.target.damage, tasks::hexapod::ControllerKind::k54);
  std::map<std::string, tasks::hexapod::Scenario> simulators;  // the prior situations (GaitEvidence::kSimulated)
  if (o.gait_evidence == GaitEvidence::kSimulated)
    for (const Situation& s : c.priors)
      simulators.emplace(s.name(), tasks::hexapod::Scenario(s.env, s.damage, tasks::hexapod::ControllerKind::k54));
  AdaptationResults results;
  for (const Situation& s : c.priors) {
    double cells = 0;
    for (const qd::GridArchive& m : maps.at(s.name())) cells += static_cast<double>(m.size());
    results.map_cells[s.name()] = cells / static_cast<double>(maps.at(s.name()).size());
  }
  results.options = o;
  auto run = [&](std::size_t variant, int replicate, Progress& progress) {
    return run_one(o, o.variants[variant], replicate, drawn[static_cast<std::size_t>(replicate)], target, simulators,
                   evaluations, progress);
  };
  ReplicateRuns<AdaptationRun> runs = run_replicates<AdaptationRun>("hexapod " + c.id, o.variants.size(), o.replicates,
                                                                    o.iterations, o.threads, o.progress, run);
  results.runs = std::move(runs.runs);
  results.seconds = runs.seconds;
  return results;
}

MapEvaluations load_map_evaluations(const AdaptationCase& c, const PriorMapOptions& o,
                                    const std::filesystem::path& dir) {
  MapEvaluations evaluations;
  Progress progress("prior maps evaluated in every prior situation",
                    c.priors.size() * static_cast<std::size_t>(o.maps_per_situation), o.progress);
  for (const Situation& s : c.priors) {
    auto& of_situation = evaluations[s.name()];
    for (int k = 0; k < o.maps_per_situation; ++k) {
      of_situation.emplace_back();
      for (const Situation& in : c.priors) of_situation.back().push_back(prior_map_evaluation(s, k, in, o, dir));
      progress.advance();
    }
  }
  progress.finish();
  return evaluations;
}

}  // namespace mlei::experiments
