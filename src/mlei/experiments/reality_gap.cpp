#include "mlei/experiments/reality_gap.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "mlei/bo/options_json.hpp"
#include "mlei/core/atomic_file.hpp"
#include "mlei/core/csv.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"
#include "mlei/experiments/hexapod_adaptation.hpp"
#include "mlei/experiments/reality_gap_options.hpp"
#include "mlei/experiments/replicates.hpp"
#include "mlei/experiments/simulated_predictions.hpp"
#include "mlei/io/map_file.hpp"
#include "mlei/stats/statistics.hpp"
#include "mlei/tasks/hexapod/episode.hpp"
#include "mlei/tasks/hexapod/reality.hpp"

namespace mlei::experiments {

namespace {

using nlohmann::json;
namespace hexapod = tasks::hexapod;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A gait's distance for the gap measurement: what it walked, 0 when it fell, in both worlds alike.
double walked(const hexapod::EpisodeResult& r) { return r.alive ? r.reward : 0.0; }

// The damage maps of experiment 2: the intact robot and each leg removed, on flat ground (case E's
// priors); the intact robot first.
const std::vector<Situation>& prior_situations() { return paper_case("E").priors; }

// The BO of `mlei hexapod adapt --protocol mlei`, for the session: its settings, one thread per
// session, MLEI's likelihood pooled over each situation's maps and, per map, its policy spread.
json session_bo(const RealityGapOptions& o, const RealityVariant& v, int replicate,
                const std::vector<double>& spreads) {
  bo::Options bo = run_bo_options(adaptation_bo_options(), v.all_maps ? "mlei" : "fixed",
                                  derive_seed(o.seed, {stream_tag("reality"), static_cast<std::uint64_t>(replicate)}));
  bo.initial_samples = 0;
  bo.reward_unit = o.reward_unit;
  const std::size_t M = prior_situations().size() * static_cast<std::size_t>(o.maps_per_replicate);
  const std::size_t S = prior_situations().size() + (v.flat_situation ? 1 : 0);  // the flat one last
  if (v.situations_predict_every_map) {
    // Map-major: the drawn map m as situation s predicts it is prior m S + s.
    for (std::size_t m = 0; m < M; ++m)
      for (std::size_t s = 0; s < S; ++s) {
        bo.likelihood_groups.push_back(static_cast<int>(s));
        bo.policy_groups.push_back(static_cast<int>(m));
      }
    bo.group_pooling = acquisition::GroupPooling::kMean;  // a situation's priors hold the same data
    bo.first_trial = selection::FirstTrial::kMean;
    bo.selection_options["policy_mixture"] = !v.each_situation_alone;
  } else if (v.all_maps) {
    for (std::size_t s = 0; s < prior_situations().size(); ++s)
      bo.likelihood_groups.insert(bo.likelihood_groups.end(), static_cast<std::size_t>(o.maps_per_replicate),
                                  static_cast<int>(s));
  }
  if (v.all_maps && !v.situations_predict_every_map) {
    bo.policy_spread = spreads;
    bo.group_pooling = o.group_pooling;
  }
  if (v.all_maps) {
    bo.likelihood_weight = o.likelihood_weight;
    bo.prior_scaling = o.prior_scaling;
    bo.fit.initial_signal_std = o.signal_std;
  }
  bo.gap = v.learned_gap ? o.gap : bo::GapPrior::exact();
  return bo::options_to_json(bo);
}

// One replicate: a session started over the maps, then `iterations` ask / run in the reality / tell.
// GaitEvidence::kSimulated: per map (situation-major, `per_situation` each), the gait simulated in
// the map simulator of the map's situation, as the maps store it (-1 turned over); null where the
// simulation failed.
// With situations_predict_every_map the priors are map-major (map m as situation s is m S + s), so
// the situations' predictions repeat once per map instead.
// `flat`: with RealityVariant::flat_situation, the flat situation's constant, told last per map.
json simulated_predictions(const std::vector<hexapod::Scenario>& simulators, int maps, bool map_major,
                           const Vector& genome, std::optional<double> flat = std::nullopt) {
  std::vector<const hexapod::Scenario*> each;
  for (const hexapod::Scenario& s : simulators) each.push_back(&s);
  std::vector<double> per_situation = simulate_in_each(each, genome);
  if (flat) per_situation.push_back(*flat);
  const std::vector<double> values =
      map_major ? map_major_predictions(per_situation, static_cast<std::size_t>(maps))
                : situation_major_predictions(
                      per_situation, std::vector<std::size_t>(per_situation.size(), static_cast<std::size_t>(maps)));
  json predictions = json::array();
  for (double v : values) predictions.push_back(std::isnan(v) ? json(nullptr) : json(v));
  return predictions;
}

// A reality's folder name: a file's stem, else the spec itself with anything but letters, digits and
// "-_.:" made "_".
std::string reality_label(const std::string& spec) {
  if (spec.find('/') != std::string::npos || spec.ends_with(".json"))
    return std::filesystem::path(spec).stem().string();
  std::string out = spec;
  for (char& ch : out)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.' && ch != ':') ch = '_';
  return out;
}

RealityRun run_one(const RealityGapOptions& o, const std::string& reality_spec, const RealityCondition& c,
                   const RealityVariant& v, int replicate, const std::vector<std::filesystem::path>& maps,
                   const std::vector<double>& spreads, const hexapod::Scenario& reality,
                   const std::vector<hexapod::Scenario>& simulators, double flat, Progress& progress) {
  const std::filesystem::path dir =
      o.work_dir / reality_label(reality_spec) / c.name / v.name / ("replicate-" + std::to_string(replicate));
  session::SessionConfig config;
  config.maps = maps;
  config.bo = session_bo(o, v, replicate, spreads);
  const std::unique_ptr<session::Channel> client = o.open_session(dir, config);
  RealityRun run{reality_spec, c.name, v.name, replicate, {}, {}};
  double best = -std::numeric_limits<double>::infinity();
  for (int t = 0; t < o.iterations; ++t) {
    const json trial = client->call({{"op", "ask"}});
    require(trial.value("ok", false), "reality gap: the session refused an ask: " + trial.dump());
    const std::vector<double> values = trial.at("genome").get<std::vector<double>>();
    const Vector genome = Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
    // The robot's reward in the maps' convention (the paper's code): the distance, -1 when it turned
    // over. The simulated predictions and the maps score a fall so; a reward of 0 for it would make
    // every situation that predicted the fall look 1 m wrong.
    const double reward = hexapod::evaluate(reality, genome).reward;
    json tell = {{"op", "tell"}, {"id", trial.at("id")}, {"reward", reward}};
    if (v.all_maps && v.evidence == GaitEvidence::kSimulated)
      tell["predictions"] =
          v.situations_predict_every_map
              ? simulated_predictions(simulators,
                                      static_cast<int>(maps.size() / (simulators.size() + (v.flat_situation ? 1 : 0))),
                                      true, genome, v.flat_situation ? std::optional<double>(flat) : std::nullopt)
              : simulated_predictions(simulators, o.maps_per_replicate, false, genome);
    const json told = client->call(tell);
    require(told.value("ok", false), "reality gap: the session refused a tell: " + told.dump());
    best = std::max(best, reward);
    run.trials.push_back({trial.at("prior").get<std::string>(), trial.at("cell").get<std::size_t>(),
                          trial.at("predicted").get<double>(), reward,
                          trial.value("gap", std::numeric_limits<double>::quiet_NaN())});
    run.best.push_back(best);
    progress.advance();
  }
  client->close();
  return run;
}

}  // namespace

void GapOptions::validate() const {
  require(gaits >= 2, "reality gap: gaits must be >= 2");
  require(threads >= 0, "reality gap: threads must be >= 0");
}

GapMeasurement measure_reality_gap(const qd::GridArchive& map, const hexapod::Scenario& simulator,
                                   const hexapod::Scenario& reality, const GapOptions& o) {
  o.validate();
  const auto start = std::chrono::steady_clock::now();
  const std::vector<const qd::Elite*> elites = map.elites();
  require(elites.size() >= 2, "reality gap: the map has fewer than 2 elites");
  Rng rng(o.seed, {stream_tag("gap")});
  const std::size_t n = std::min(o.gaits, elites.size());
  std::vector<int> drawn = draw_map_indices(static_cast<int>(elites.size()), static_cast<int>(n), rng);
  std::sort(drawn.begin(), drawn.end());
  GapMeasurement g;
  g.simulator.resize(n);
  g.reality.resize(n);
  std::vector<char> fell(n, 0);
  Progress progress("gaits in the simulator and the reality", n, o.progress);
  parallel_for(n, o.threads, [&](std::size_t i) {
    const Vector& genome = elites[static_cast<std::size_t>(drawn[i])]->genome;
    const hexapod::EpisodeResult sim = hexapod::evaluate(simulator, genome), real = hexapod::evaluate(reality, genome);
    g.simulator[i] = walked(sim);
    g.reality[i] = walked(real);
    fell[i] = sim.alive && !real.alive;
    progress.advance();
  });
  progress.finish();
  for (int k : drawn) g.cells.push_back(elites[static_cast<std::size_t>(k)]->cell);
  g.fell = static_cast<std::size_t>(std::count(fell.begin(), fell.end(), 1));
  std::vector<double> loss(n);
  for (std::size_t i = 0; i < n; ++i) loss[i] = g.simulator[i] - g.reality[i];
  g.spearman = stats::spearman_rho(g.simulator, g.reality);
  g.median_simulator = stats::quantile(g.simulator, 0.5);
  g.median_reality = stats::quantile(g.reality, 0.5);
  g.median_loss = stats::quantile(loss, 0.5);
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return g.simulator[a] > g.simulator[b]; });
  std::vector<double> kept;
  for (std::size_t i = 0; i < std::max<std::size_t>(1, n / 10); ++i)
    if (g.simulator[order[i]] > 0) kept.push_back(g.reality[order[i]] / g.simulator[order[i]]);
  g.best_tenth_kept = kept.empty() ? 0.0 : stats::quantile(kept, 0.5);
  g.seconds = seconds_since(start);
  return g;
}

const std::vector<RealityVariant>& reality_variants() {
  static const std::vector<RealityVariant> variants = {
      {"ei-intact", "EI, the first intact map drawn (IT&E)", false, GaitEvidence::kMapValue, false},
      {"mlei-map", "MLEI over all the maps, no simulated evidence, maps exact", true, GaitEvidence::kMapValue, false},
      {"mlei-exact", "MLEI, every map told its situation's simulated distance for each gait, as exact", true,
       GaitEvidence::kSimulated, false},
      {"mlei-learned", "MLEI, the simulated distances told, each situation's gap learned from the trials", true,
       GaitEvidence::kSimulated, true},
      {"mlei",
       "MLEI over the maps, each predicted by every situation's simulator, the situations and their gaps integrated "
       "out by their likelihoods",
       true, GaitEvidence::kSimulated, true, true},
      {"mlei-max", "as mlei, each (map, situation) its own prior (the maximum over the situations)", true,
       GaitEvidence::kSimulated, true, true, true},
      {"mlei-flat",
       "as mlei, with one more situation, none of the simulators, predicting every gait at the maps' mean value", true,
       GaitEvidence::kSimulated, true, true, false, true},
  };
  return variants;
}

const std::vector<RealityCondition>& reality_conditions() {
  static const std::vector<RealityCondition> conditions = {
      {"rear-leg-removed", "rear left leg removed (a damage among the priors)", parse_situation("flat/remove:0"), true},
      {"rear-leg-shortened", "rear left leg shortened (not among the priors)", parse_situation("flat/shorten:0"),
       false},
  };
  return conditions;
}

void RealityGapOptions::validate() const {
  reality_gap_option_table().check_ranges(*this);  // each number's range (reality_gap_options.cpp)
  prior_maps.validate();
  require(!realities.empty(), "reality gap: no reality to run in");
  for (const std::string& r : realities) {
    hexapod::reality_model(r);
    require(std::count(realities.begin(), realities.end(), r) == 1,
            "reality gap: the reality '" + r + "' is named twice");
  }
  require(maps_per_replicate <= prior_maps.maps_per_situation,
          "reality gap: maps_per_replicate must be in 1..prior_maps.maps_per_situation (" +
              std::to_string(prior_maps.maps_per_situation) + ")");
  require(replicates == 1 || maps_per_replicate < prior_maps.maps_per_situation,
          "reality gap: with " + std::to_string(maps_per_replicate) + " of " +
              std::to_string(prior_maps.maps_per_situation) +
              " maps per situation every replicate draws the same maps, so MLEI's replicates would be one run "
              "repeated and the tests meaningless: draw fewer maps per replicate (--maps-per-replicate), build more "
              "(--maps-per-situation) or run one replicate");
  for (int t : test_iterations)
    require(t >= 1 && t <= iterations,
            "reality gap: test iteration " + std::to_string(t) + " is outside 1.." + std::to_string(iterations));
  require(policy_spread_scale == 0 || maps_per_replicate >= 2,
          "reality gap: the policy spread is measured between a situation's maps: it needs at least 2 maps per "
          "replicate (or policy spread 0, --policy-spread 0)");
  require(!variants.empty(), "reality gap: no variant to run");
  for (const std::string& v : variants) {
    find_variant(reality_variants(), v, "reality gap");
    require(std::count(variants.begin(), variants.end(), v) == 1,
            "reality gap: the variant '" + v + "' is named twice");
  }
  gap.validate();
  require(static_cast<bool>(open_session), "reality gap: open_session is not set");
  require(!work_dir.empty(), "reality gap: work_dir is not set");
}

RealityGapResults run_reality_gap(const RealityGapOptions& o) {
  o.validate();
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<qd::GridArchive>> archives;
  for (const Situation& s : prior_situations()) archives.push_back(prior_maps(s, o.prior_maps, o.maps));
  std::filesystem::remove_all(o.work_dir);

  std::vector<const RealityVariant*> variants;
  for (const std::string& name : o.variants) variants.push_back(&find_variant(reality_variants(), name, "reality gap"));
  // Each replicate's maps, drawn once and shared by both variants and both conditions; EI runs
  // the first intact map drawn. A map's policy spread (mlei hexapod adapt's) is measured between
  // the maps drawn with it in its situation.
  const std::size_t R = static_cast<std::size_t>(o.replicates);
  std::vector<std::vector<std::filesystem::path>> drawn(R);
  std::vector<std::vector<std::pair<std::size_t, int>>> drawn_maps(R);  // (situation, map index)
  std::vector<std::vector<double>> spreads(R);
  for (std::size_t r = 0; r < R; ++r) {
    Rng rng(o.seed, {stream_tag("reality_maps"), r});
    std::vector<std::vector<const qd::GridArchive*>> situations(prior_situations().size());
    for (std::size_t s = 0; s < situations.size(); ++s)
      for (int k : draw_map_indices(o.prior_maps.maps_per_situation, o.maps_per_replicate, rng)) {
        drawn[r].push_back(std::filesystem::absolute(prior_map_path(o.maps, prior_situations()[s], k)));
        drawn_maps[r].emplace_back(s, k);
        situations[s].push_back(&archives[s][static_cast<std::size_t>(k)]);
      }
    spreads[r] = situation_policy_spreads(situations, o.policy_spread_scale);
  }
  // situations_predict_every_map: per replicate, every drawn map as each situation predicts it
  // (map-major), each evaluation built once and cached beside its map.
  std::vector<std::vector<std::filesystem::path>> predicted(R), predicted_flat(R);
  // flat_situation: every map's gaits at one constant, the mean of all the maps' values, written
  // once per map into the work folder (the constant depends on the whole set of maps).
  const bool flat_needed =
      std::any_of(variants.begin(), variants.end(), [](const RealityVariant* v) { return v->flat_situation; });
  double flat = 0;
  if (flat_needed) {
    double sum = 0;
    std::size_t n = 0;
    for (const auto& maps : archives)
      for (const qd::GridArchive& m : maps)
        for (const qd::Elite* e : m.elites()) sum += e->reward, ++n;
    flat = n > 0 ? sum / static_cast<double>(n) : 0.0;
  }
  std::map<std::pair<std::size_t, int>, std::filesystem::path> flat_files;
  const auto flat_map_file = [&](std::size_t s, int k) {
    auto [it, fresh] = flat_files.try_emplace({s, k});
    if (fresh) {
      const qd::GridArchive& m = archives[s][static_cast<std::size_t>(k)];
      qd::GridArchive constant(m.shape(), m.genome_size());
      for (const qd::Elite* e : m.elites()) constant.insert(e->descriptor, flat, e->genome);
      std::filesystem::create_directories(o.work_dir / "flat");
      it->second = std::filesystem::absolute(o.work_dir / "flat" /
                                             (prior_map_path({}, prior_situations()[s], k).stem().string() + ".bin"));
      io::save_map(it->second, constant);
    }
    return it->second;
  };
  if (std::any_of(variants.begin(), variants.end(),
                  [](const RealityVariant* v) { return v->situations_predict_every_map; })) {
    std::set<std::pair<std::size_t, int>> needed;
    for (const auto& maps : drawn_maps) needed.insert(maps.begin(), maps.end());
    Progress evaluating("the drawn maps evaluated in every prior situation", needed.size(), o.progress);
    for (const auto& [s, k] : needed) {
      for (const Situation& in : prior_situations())
        prior_map_evaluation(prior_situations()[s], k, in, o.prior_maps, o.maps);
      evaluating.advance();
    }
    evaluating.finish();
    for (std::size_t r = 0; r < R; ++r)
      for (const auto& [s, k] : drawn_maps[r]) {
        for (const Situation& in : prior_situations())
          predicted[r].push_back(std::filesystem::absolute(
              in == prior_situations()[s] ? prior_map_path(o.maps, in, k)
                                          : prior_map_evaluation_path(o.maps, prior_situations()[s], k, in)));
        if (!flat_needed) continue;
        predicted_flat[r].insert(predicted_flat[r].end(),
                                 predicted[r].end() - static_cast<std::ptrdiff_t>(prior_situations().size()),
                                 predicted[r].end());
        predicted_flat[r].push_back(flat_map_file(s, k));
      }
  }
  // Per reality, its robot in each condition.
  std::vector<std::vector<hexapod::Scenario>> robots;
  for (const std::string& spec : o.realities) {
    robots.emplace_back();
    for (const RealityCondition& c : reality_conditions())
      robots.back().emplace_back(c.situation.env, c.situation.damage, hexapod::ControllerKind::k54,
                                 hexapod::reality_model(spec));
  }
  std::vector<hexapod::Scenario> simulators;  // the prior situations' map simulator
  for (const Situation& s : prior_situations()) simulators.emplace_back(s.env, s.damage, hexapod::ControllerKind::k54);

  RealityGapResults results;
  // How far each reality is, on the gaits of the first intact map (the intact robot on flat ground).
  GapOptions g;
  g.gaits = o.gap_gaits;
  g.seed = o.seed;
  g.threads = o.threads;
  for (const std::string& spec : o.realities)
    results.gaps.push_back(measure_reality_gap(
        archives.front().front(), simulators.front(),
        hexapod::Scenario(hexapod::Environment::kFlat, {}, hexapod::ControllerKind::k54, hexapod::reality_model(spec)),
        g));

  results.variants = o.variants;
  const std::size_t C = reality_conditions().size(), V = variants.size(), Q = o.realities.size();
  // Jobs are reality-major, then condition, then variant.
  const ReplicateRuns<RealityRun> runs = run_replicates<RealityRun>(
      "reality-gap sessions", Q * C * V, o.replicates, o.iterations, o.threads, o.progress,
      [&](std::size_t job, int r, Progress& progress) {
        const std::size_t q = job / (C * V), c = job / V % C;
        const RealityVariant& v = *variants[job % V];
        const std::size_t rr = static_cast<std::size_t>(r);
        const std::vector<std::filesystem::path> maps = v.flat_situation                 ? predicted_flat[rr]
                                                        : v.situations_predict_every_map ? predicted[rr]
                                                        : v.all_maps
                                                            ? drawn[rr]
                                                            : std::vector<std::filesystem::path>{drawn[rr].front()};
        return run_one(o, o.realities[q], reality_conditions()[c], v, r, maps, spreads[static_cast<std::size_t>(r)],
                       robots[q][c], simulators, flat, progress);
      });
  results.runs = runs.runs;
  const BestCurves best =
      best_curves(results.runs, Q * C * V, o.replicates, [](const RealityRun& r) { return r.best; });
  for (std::size_t q = 0; q < Q; ++q) {
    results.comparisons.emplace_back();
    for (std::size_t c = 0; c < C; ++c) {
      const auto first = best.begin() + static_cast<std::ptrdiff_t>((q * C + c) * V);
      results.comparisons.back().push_back(compare_variants(
          results.variants, BestCurves(first, first + static_cast<std::ptrdiff_t>(V)), o.test_iterations));
    }
  }
  if (Q > 1)  // every reality's replicates of a (condition, variant) together
    for (std::size_t c = 0; c < C; ++c) {
      BestCurves pooled(V);
      for (std::size_t q = 0; q < Q; ++q)
        for (std::size_t v = 0; v < V; ++v) {
          const auto& curves = best[(q * C + c) * V + v];
          pooled[v].insert(pooled[v].end(), curves.begin(), curves.end());
        }
      results.pooled.push_back(compare_variants(results.variants, pooled, o.test_iterations));
    }
  results.seconds = seconds_since(start);
  return results;
}

namespace {

// One condition's lines of summary.txt: the medians (quartiles) and mlei's tests after each test trial.
void format_comparison(std::ostream& out, const Comparison& cmp, const RealityCondition& c,
                       const RealityGapOptions& o) {
  char line[512];
  out << c.description << ":\n";
  for (int t : o.test_iterations) {
    std::snprintf(line, sizeof line, "  after %2d trials:", t);
    out << line;
    for (std::size_t v = 0; v < cmp.variants.size(); ++v)
      out << "  " << cmp.variants[v] << quartile_cell(cmp, v, t, " %.3f (%.3f-%.3f)");
    out << "\n";
    std::string tests;
    for (const VariantTest& test : cmp.tests)
      if (test.step == t) {
        std::snprintf(line, sizeof line, "%s vs %s p = %.2g (%s)", tests.empty() ? "" : ";", test.baseline.c_str(),
                      test.p_value, test.reference_larger ? "higher" : "lower");
        tests += line;
      }
    if (!tests.empty()) out << "    mlei" << tests << "\n";
  }
}

}  // namespace

std::string format_reality_gap(const RealityGapResults& results, const RealityGapOptions& o) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "Reality gap: %zu realit%s, %d replicates, %d maps per prior situation, %d trials\n",
                o.realities.size(), o.realities.size() == 1 ? "y" : "ies", o.replicates, o.maps_per_replicate,
                o.iterations);
  out << line;
  out << "best distance walked (m), median (quartiles); mlei against each other variant, two-sided Mann-Whitney U\n";
  for (std::size_t q = 0; q < o.realities.size(); ++q) {
    const GapMeasurement& g = results.gaps[q];
    out << "\nreality '" << o.realities[q]
        << "': " << tasks::hexapod::describe_reality(tasks::hexapod::reality_model(o.realities[q])) << "\n";
    std::snprintf(line, sizeof line,
                  "  its gap on %zu gaits of an intact flat-ground map: Spearman rho %.3f, median %.3f m in the "
                  "simulator, %.3f m in the reality (median loss %.3f m), %zu fell only in the reality, the "
                  "simulator's best tenth keeps %.0f %%\n",
                  g.simulator.size(), g.spearman, g.median_simulator, g.median_reality, g.median_loss, g.fell,
                  100 * g.best_tenth_kept);
    out << line;
    for (std::size_t c = 0; c < reality_conditions().size(); ++c)
      format_comparison(out, results.comparisons[q][c], reality_conditions()[c], o);
  }
  if (!results.pooled.empty()) {
    out << "\nall " << o.realities.size() << " realities pooled (" << o.realities.size() * o.replicates
        << " replicates per variant):\n";
    for (std::size_t c = 0; c < reality_conditions().size(); ++c)
      format_comparison(out, results.pooled[c], reality_conditions()[c], o);
  }
  return out.str();
}

void write_gap_csv(const std::filesystem::path& path, const GapMeasurement& g) {
  write_file_atomically(path, [&](std::ostream& f) {
    CsvWriter csv(f, {"cell", "simulator", "reality"});
    for (std::size_t i = 0; i < g.cells.size(); ++i)
      csv.row({std::to_string(g.cells[i]), CsvWriter::number(g.simulator[i]), CsvWriter::number(g.reality[i])});
  });
}

void write_reality_gap(const RealityGapResults& results, const RealityGapOptions& o, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  write_file_atomically(out / "trials.csv", [&](std::ostream& f) {
    CsvWriter csv(f, {"reality", "condition", "variant", "replicate", "trial", "prior", "cell", "predicted", "distance",
                      "best", "gap"});
    for (const RealityRun& r : results.runs)
      for (std::size_t t = 0; t < r.trials.size(); ++t)
        csv.row({r.reality, r.condition, r.variant, std::to_string(r.replicate), std::to_string(t + 1),
                 r.trials[t].prior, std::to_string(r.trials[t].cell), CsvWriter::number(r.trials[t].predicted),
                 CsvWriter::number(r.trials[t].reward), CsvWriter::number(r.best[t]),
                 std::isnan(r.trials[t].gap) ? "" : CsvWriter::number(r.trials[t].gap)});
  });
  write_file_atomically(out / "gap.csv", [&](std::ostream& f) {
    CsvWriter csv(f, {"reality", "cell", "simulator", "reality_distance"});
    for (std::size_t q = 0; q < o.realities.size(); ++q) {
      const GapMeasurement& g = results.gaps[q];
      for (std::size_t i = 0; i < g.cells.size(); ++i)
        csv.row({o.realities[q], std::to_string(g.cells[i]), CsvWriter::number(g.simulator[i]),
                 CsvWriter::number(g.reality[i])});
    }
  });
  write_file_atomically(out / "summary.txt", format_reality_gap(results, o));
  auto tests_of = [](const std::vector<Comparison>& comparisons) {
    json tests = json::object();
    for (std::size_t c = 0; c < reality_conditions().size(); ++c)
      tests[reality_conditions()[c].name] = tests_json(comparisons[c].tests, "trial");
    return tests;
  };
  json realities = json::array();
  for (std::size_t q = 0; q < o.realities.size(); ++q) {
    const GapMeasurement& g = results.gaps[q];
    realities.push_back({{"reality", o.realities[q]},
                         {"physics", tasks::hexapod::describe_reality(tasks::hexapod::reality_model(o.realities[q]))},
                         {"tests", tests_of(results.comparisons[q])},
                         {"gap",
                          {{"gaits", g.simulator.size()},
                           {"spearman", g.spearman},
                           {"median_loss", g.median_loss},
                           {"median_simulator", g.median_simulator},
                           {"median_reality", g.median_reality},
                           {"fell", g.fell},
                           {"best_tenth_kept", g.best_tenth_kept}}}});
  }
  json setup = {{"experiment", "reality gap (the paper's experiment 3)"},
                {"realities", realities},
                {"conditions", json::array()},
                {"options", reality_gap_option_table().to_json(o)},
                // mlei's, less the per-map spreads
                {"bo", session_bo(o, find_variant(reality_variants(), "mlei", "reality gap"), 0, {})},
                {"seconds", results.seconds}};
  // The tests of the only reality, or those of the realities pooled: what a figure annotates.
  setup["tests"] = tests_of(results.pooled.empty() ? results.comparisons.front() : results.pooled);
  for (const RealityCondition& c : reality_conditions())
    setup["conditions"].push_back(
        {{"name", c.name}, {"situation", c.situation.name()}, {"among_priors", c.among_priors}});
  write_file_atomically(out / "setup.json", setup.dump(2) + "\n");
}

}  // namespace mlei::experiments
