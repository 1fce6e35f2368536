// The hexapod adaptation experiments: situations and the paper's cases, the cache of prior maps,
// and the BO runs' invariants (which maps each variant may use, running best, the prior-best
// first trial, determinism whatever the threads), on small synthetic maps of random gaits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"
#include "mlei/experiments/adaptation_options.hpp"
#include "mlei/experiments/hexapod_report.hpp"
#include "mlei/tasks/hexapod/episode.hpp"
#include "run_mlei.hpp"

using namespace mlei;
using namespace mlei::experiments;

namespace {

// `cells` random 54-parameter gaits in random cells, with made-up predicted rewards.
qd::GridArchive random_map(std::uint64_t seed, int cells) {
  qd::GridArchive map(prior_map_grid(), 54);
  Rng rng(seed);
  while (static_cast<int>(map.size()) < cells) {
    Vector d(6);
    for (int i = 0; i < 6; ++i) d[i] = 0.2 * static_cast<double>(rng.index(2));  // 64 cells
    map.insert(d, rng.uniform(), rng.uniform(Vector::Zero(54), Vector::Ones(54)));
  }
  return map;
}

std::map<std::string, std::vector<qd::GridArchive>> random_maps(const AdaptationCase& c, int per_situation) {
  std::map<std::string, std::vector<qd::GridArchive>> maps;
  std::uint64_t seed = 1;
  for (const Situation& s : c.priors)
    for (int k = 0; k < per_situation; ++k) maps[s.name()].push_back(random_map(seed++, 40));
  return maps;
}

// A CSV without its last column (a timing).
std::string without_last_column(const std::string& csv) {
  std::string out, line;
  std::istringstream in(csv);
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

AdaptationOptions small_options(const std::string& case_id) {
  AdaptationOptions o;
  o.adaptation_case = paper_case(case_id);
  o.replicates = 2;
  o.iterations = 3;
  o.maps_per_replicate = 2;
  o.test_iterations = {3};
  o.bo.fit.iterations = 50;
  // The mechanics of map priors, each map predicting its own gaits exactly; the tests that need
  // every situation's predictions or the learned gap set them.
  o.situations_predict_every_map = false;
  o.bo.gap = bo::GapPrior::exact();
  return o;
}

}  // namespace

TEST(HexapodSituation, NamesRoundTripAndBadInputIsNamed) {
  EXPECT_EQ(parse_situation("hard_stairs").name(), "hard_stairs");
  EXPECT_EQ(parse_situation("flat/remove:1").name(), "flat/remove:1");
  EXPECT_EQ(parse_situation("flat/remove:1").file_stem(), "flat-remove:1");
  EXPECT_EQ(parse_situation("easy_stairs").file_stem(), "easy_stairs-none");
  EXPECT_EQ(parse_situation("flat/none"), parse_situation("flat"));
  EXPECT_THROW(parse_situation("moon"), InputError);
  EXPECT_THROW(parse_situation("flat/remove:9"), InputError);
}

TEST(HexapodCases, ThePapersSixPanels) {
  ASSERT_EQ(paper_cases().size(), 6u);
  const AdaptationCase& a = paper_case("a");
  EXPECT_EQ(a.priors.size(), 4u);                                          // x 5 maps = the paper's 20 priors
  EXPECT_EQ(a.priors[static_cast<std::size_t>(a.right_prior)], a.target);  // the hard stairs
  EXPECT_EQ(paper_case("B").priors.size(), 3u);                            // 15 priors, without the medium stairs
  EXPECT_EQ(paper_case("B").right_prior, -1);
  EXPECT_EQ(paper_case("E").priors.size(), 7u);  // 35 priors: intact + 6 removed legs
  EXPECT_EQ(paper_case("E").target.name(), "flat/remove:1");
  EXPECT_EQ(paper_case("F").right_prior, -1);
  // On the hard stairs without its left middle leg, the "right" prior is the real stairs.
  const AdaptationCase& c = paper_case("C");
  EXPECT_EQ(c.priors[static_cast<std::size_t>(c.right_prior)].name(), "hard_stairs");
  const AdaptationCase& e = paper_case("E");
  EXPECT_EQ(e.priors[static_cast<std::size_t>(e.right_prior)], e.target);
  for (const AdaptationCase& c : paper_cases()) EXPECT_EQ(c.priors.front(), Situation{}) << c.id;
  EXPECT_THROW(paper_case("G"), InputError);
}

// The paper's code: every variant searches the cells that all the replicate's maps fill.
TEST(HexapodAdaptation, PaperProtocolSearchesTheIntersectionForEveryVariant) {
  AdaptationOptions o = small_options("A");
  const AdaptationOptions paper = adaptation_options(Protocol::kPaper);
  o.protocol = paper.protocol;
  o.cells = paper.cells;
  o.bo = paper.bo;
  const auto maps = random_maps(o.adaptation_case, 3);
  const AdaptationResults res = run_adaptation(o, maps);
  for (int replicate = 0; replicate < o.replicates; ++replicate) {
    std::size_t candidates = 0;
    for (const AdaptationRun& r : res.runs) {
      if (r.replicate != replicate) continue;
      if (candidates == 0) candidates = r.candidates;
      EXPECT_EQ(r.candidates, candidates) << r.variant;
      for (const AdaptationTrial& t : r.trials) {
        // Every map of the replicate fills the cell that ran.
        int filled = 0;
        for (const auto& [situation, list] : maps)
          for (const qd::GridArchive& m : list) filled += m.at(t.cell) != nullptr;
        EXPECT_GE(filled, 8) << r.variant;
      }
    }
    EXPECT_GT(candidates, 0u);
  }
  // The protocols' values are checked in test_adaptation_options.cpp.
}

// The shrinkage toward the cell mean changes what MLEI's models see, not the gaits nor random
// selection: ei-random runs the same trials whatever it is, MLEI's differ, and each trial records
// the value the map itself promised.
TEST(HexapodAdaptation, ShrinkageChangesOnlyTheVariantsThatWeighTheMaps) {
  AdaptationOptions o = small_options("A");
  o.variants = {"ei-random", "mlei"};
  o.iterations = 6;
  o.test_iterations = {6};
  const auto maps = random_maps(o.adaptation_case, 3);
  o.cell_mean_shrinkage = 1.0;
  const AdaptationResults plain = run_adaptation(o, maps);
  o.cell_mean_shrinkage = 0.0;
  const AdaptationResults shrunk = run_adaptation(o, maps);
  ASSERT_EQ(plain.runs.size(), shrunk.runs.size());
  bool mlei_differs = false;
  for (std::size_t i = 0; i < plain.runs.size(); ++i)
    for (std::size_t t = 0; t < plain.runs[i].trials.size(); ++t) {
      const AdaptationTrial &a = plain.runs[i].trials[t], &b = shrunk.runs[i].trials[t];
      const bool same = a.cell == b.cell && a.situation == b.situation && a.map == b.map;
      if (plain.runs[i].variant == "ei-random") {
        EXPECT_TRUE(same) << "replicate " << i << " trial " << t;
      }
      if (plain.runs[i].variant == "mlei" && !same) mlei_differs = true;
      EXPECT_EQ(b.predicted, maps.at(b.situation).at(static_cast<std::size_t>(b.map)).at(b.cell)->reward);
    }
  EXPECT_TRUE(mlei_differs);
  o.cell_mean_shrinkage = 1.5;
  EXPECT_THROW(o.validate(), InputError);
  o.cell_mean_shrinkage = NAN;
  EXPECT_THROW(o.validate(), InputError);
}

// --situations: the variants over all the maps use only the named situations' maps (the same
// maps as drawn for the full run), ei-flat is unchanged, and naming every situation is the default.
TEST(HexapodAdaptation, WeighedSituationsRestrictOnlyTheVariantsOverAllTheMaps) {
  AdaptationOptions o = small_options("A");
  o.variants = {"ei-flat", "ei-random", "mlei"};
  o.iterations = 5;
  o.test_iterations = {5};
  o.threads = 1;
  const auto maps = random_maps(o.adaptation_case, 3);
  const AdaptationResults full = run_adaptation(o, maps);
  auto same_trials = [](const AdaptationRun& a, const AdaptationRun& b) {
    for (std::size_t t = 0; t < a.trials.size(); ++t)
      if (a.trials[t].cell != b.trials[t].cell || a.trials[t].situation != b.trials[t].situation ||
          a.trials[t].map != b.trials[t].map)
        return false;
    return true;
  };
  o.weighed_situations = {"hard_stairs", "flat", "medium_stairs", "easy_stairs"};  // all, in another order
  const AdaptationResults all = run_adaptation(o, maps);
  for (std::size_t i = 0; i < full.runs.size(); ++i) EXPECT_TRUE(same_trials(full.runs[i], all.runs[i]));

  o.weighed_situations = {"medium_stairs", "hard_stairs"};
  const AdaptationResults kept = run_adaptation(o, maps);
  ASSERT_EQ(kept.runs.size(), full.runs.size());
  std::map<std::pair<int, std::string>, std::set<int>> drawn;  // (replicate, situation) -> maps run in the full run
  for (const AdaptationRun& r : full.runs)
    for (const AdaptationTrial& t : r.trials) drawn[{r.replicate, t.situation}].insert(t.map);
  for (std::size_t i = 0; i < kept.runs.size(); ++i) {
    const AdaptationRun& r = kept.runs[i];
    if (r.variant == "ei-flat") {
      EXPECT_TRUE(same_trials(full.runs[i], r));
      continue;
    }
    for (const AdaptationTrial& t : r.trials) {
      EXPECT_TRUE(t.situation == "medium_stairs" || t.situation == "hard_stairs")
          << r.variant << " ran " << t.situation;
      // 2 of the 3 maps are drawn: a map the full run used is one the restricted run may use.
      const auto it = drawn.find({r.replicate, t.situation});
      if (it != drawn.end() && it->second.size() == 2) {
        EXPECT_EQ(it->second.count(t.map), 1u);
      }
    }
  }
  o.weighed_situations = {"medium_stairs", "flat/remove:1"};  // not a prior of case A
  EXPECT_THROW(o.validate(), InputError);
  o.weighed_situations = {"flat", "flat"};
  EXPECT_THROW(o.validate(), InputError);
}

// GaitEvidence::kSimulated: the variants over all the maps learn from each gait run what every
// prior situation's simulator predicts for it; the single-map variants are unchanged, and runs
// stay deterministic whatever the threads.
TEST(HexapodAdaptation, SimulatedGaitEvidenceChangesOnlyTheVariantsOverAllTheMaps) {
  AdaptationOptions o = small_options("A");
  o.variants = {"ei-flat", "ei-random", "mlei"};
  o.iterations = 5;
  o.test_iterations = {5};
  o.threads = 1;
  const auto maps = random_maps(o.adaptation_case, 3);
  o.gait_evidence = GaitEvidence::kMapValue;
  const AdaptationResults by_map = run_adaptation(o, maps);
  o.gait_evidence = GaitEvidence::kSimulated;
  const AdaptationResults simulated = run_adaptation(o, maps);
  o.threads = 2;
  const AdaptationResults threaded = run_adaptation(o, maps);
  ASSERT_EQ(by_map.runs.size(), simulated.runs.size());
  std::map<std::string, int> differs;
  for (std::size_t i = 0; i < by_map.runs.size(); ++i)
    for (std::size_t t = 0; t < by_map.runs[i].trials.size(); ++t) {
      const AdaptationTrial &a = by_map.runs[i].trials[t], &b = simulated.runs[i].trials[t],
                            &c = threaded.runs[i].trials[t];
      differs[by_map.runs[i].variant] +=
          a.cell != b.cell || a.situation != b.situation || a.map != b.map || a.log_likelihood != b.log_likelihood;
      EXPECT_EQ(b.cell, c.cell);
      EXPECT_EQ(b.reward, c.reward);
      EXPECT_EQ(b.log_likelihood, c.log_likelihood);
    }
  EXPECT_EQ(differs["ei-flat"], 0);
  EXPECT_GT(differs["ei-random"], 0);
  EXPECT_GT(differs["mlei"], 0);
  EXPECT_EQ(parse_gait_evidence("simulated"), GaitEvidence::kSimulated);
  EXPECT_EQ(to_string(parse_gait_evidence("map")), "map");
  EXPECT_THROW(parse_gait_evidence("sim"), InputError);
}

// Every map as each situation predicts it (made-up evaluations: the map's value plus 0.3 per
// situation after its own): the variants over all the maps run a drawn map's gait chosen by some
// situation's prediction of it, the first trial is the gait of the best mean prediction, ei-flat is
// unchanged, the runs do not depend on the threads, and missing evaluations are refused.
TEST(HexapodAdaptation, SituationsPredictEveryMapsGaits) {
  AdaptationOptions o = small_options("A");
  o.variants = {"ei-flat", "ei-random", "mlei"};
  o.iterations = 4;
  o.test_iterations = {4};
  o.threads = 1;
  o.policy_spread_scale = 0;
  const auto maps = random_maps(o.adaptation_case, 3);
  MapEvaluations evaluations;
  for (const auto& [name, of_situation] : maps)
    for (const qd::GridArchive& map : of_situation) {
      evaluations[name].emplace_back();
      for (std::size_t j = 0; j < o.adaptation_case.priors.size(); ++j) {
        qd::GridArchive evaluated(map.shape(), map.genome_size());
        const bool own = o.adaptation_case.priors[j].name() == name;
        for (const qd::Elite* e : map.elites()) evaluated.insert(e->descriptor, e->reward + (own ? 0 : 0.3 * j), e->genome);
        evaluations[name].back().push_back(std::move(evaluated));
      }
    }
  const AdaptationResults by_maps = run_adaptation(o, maps);
  o.situations_predict_every_map = true;
  const AdaptationResults by_situations = run_adaptation(o, maps, evaluations);
  o.threads = 2;
  const AdaptationResults threaded = run_adaptation(o, maps, evaluations);
  std::set<std::string> views;
  for (std::size_t i = 0; i < by_situations.runs.size(); ++i) {
    const AdaptationRun &r = by_situations.runs[i], &m = by_maps.runs[i];
    for (std::size_t t = 0; t < r.trials.size(); ++t) {
      const AdaptationTrial& e = r.trials[t];
      EXPECT_EQ(e.cell, threaded.runs[i].trials[t].cell);
      EXPECT_EQ(e.predicted_by, threaded.runs[i].trials[t].predicted_by);
      if (r.variant == "ei-flat") {
        EXPECT_EQ(e.cell, m.trials[t].cell);
        EXPECT_EQ(e.predicted_by, "flat");
        continue;
      }
      views.insert(e.predicted_by);
      // The prediction is the chosen situation's, of the map's gait in that cell.
      std::size_t j = 0;
      while (o.adaptation_case.priors[j].name() != e.predicted_by) ++j;
      const double own = maps.at(e.situation).at(static_cast<std::size_t>(e.map)).at(e.cell)->reward;
      EXPECT_DOUBLE_EQ(e.predicted, own + (e.predicted_by == e.situation ? 0 : 0.3 * static_cast<double>(j)));
    }
    if (r.variant == "mlei") {
      EXPECT_EQ(r.candidates, m.candidates);  // the same cells, each held by more priors
      EXPECT_EQ(r.pairs, m.pairs * o.adaptation_case.priors.size());
    }
  }
  // The first trial: the gait whose predictions have the best mean, over every map (one replicate
  // drawing all of them).
  const auto mean_of = [&](const std::string& situation, int k, std::size_t cell) {
    double sum = 0;
    for (const qd::GridArchive& p : evaluations.at(situation).at(static_cast<std::size_t>(k))) sum += p.at(cell)->reward;
    return sum / static_cast<double>(o.adaptation_case.priors.size());
  };
  double best = -1e300;
  for (const auto& [name, of_situation] : maps)
    for (int k = 0; k < 3; ++k)
      for (const qd::Elite* e : of_situation[static_cast<std::size_t>(k)].elites()) best = std::max(best, mean_of(name, k, e->cell));
  AdaptationOptions all = o;
  all.replicates = 1;
  all.maps_per_replicate = 3;
  all.variants = {"mlei"};
  const AdaptationTrial first = run_adaptation(all, maps, evaluations).runs.front().trials.front();
  EXPECT_DOUBLE_EQ(mean_of(first.situation, first.map, first.cell), best);
  EXPECT_GT(views.size(), 1u);  // MLEI and random selection use several situations' predictions
  AdaptationOptions bad = o;
  EXPECT_THROW(run_adaptation(bad, maps), InputError);  // no evaluations
  bad.gait_evidence = GaitEvidence::kMapValue;
  EXPECT_THROW(bad.validate(), InputError);
  EXPECT_TRUE(parse_adaptation_priors("situations"));
  EXPECT_FALSE(parse_adaptation_priors("maps"));
  EXPECT_THROW(parse_adaptation_priors("simulators"), InputError);
}

// No variant runs the same gait (map, cell) twice while it has new ones (bo::RepeatRule::kNewPair).
TEST(HexapodAdaptation, NoVariantRepeatsAGait) {
  AdaptationOptions o = small_options("A");
  o.iterations = 8;
  o.test_iterations = {8};
  const AdaptationResults res = run_adaptation(o, random_maps(o.adaptation_case, 3));
  for (const AdaptationRun& r : res.runs) {
    std::set<std::string> seen;
    for (const AdaptationTrial& t : r.trials) {
      EXPECT_FALSE(t.repeat);
      EXPECT_TRUE(seen.insert(t.situation + "#" + std::to_string(t.map) + "@" + std::to_string(t.cell)).second)
          << r.variant << " replicate " << r.replicate << " ran a gait twice";
    }
  }
}

TEST(HexapodAdaptation, RejectsBadOptions) {
  AdaptationOptions o = small_options("B");
  EXPECT_THROW(o.validate(), InputError);  // ei-right, but the medium stairs are not a prior
  o.variants = {"mlei", "ei-flat"};
  EXPECT_NO_THROW(o.validate());
  o.variants = {"mlei", "ucb"};
  EXPECT_THROW(o.validate(), InputError);
  o.variants = {"mlei", "ei-flat", "mlei"};  // a variant twice would count its runs twice in the tests
  EXPECT_THROW(o.validate(), InputError);
  o = small_options("A");
  o.test_iterations = {4};
  EXPECT_THROW(o.validate(), InputError);
  o = small_options("A");
  o.policy_spread_scale = -1;
  EXPECT_THROW(o.validate(), InputError);
  o.policy_spread_scale = 1;
  o.maps_per_replicate = 1;  // a spread between one situation's maps needs two of them
  EXPECT_THROW(o.validate(), InputError);
  o = small_options("A");
  auto maps = random_maps(o.adaptation_case, 1);  // fewer maps than a replicate draws
  EXPECT_THROW(run_adaptation(o, maps), InputError);
  // As many maps as a replicate draws: every replicate would be the same run, so refused, unless
  // there is one replicate.
  maps = random_maps(o.adaptation_case, 2);
  try {
    run_adaptation(o, maps);
    ADD_FAILURE() << "replicates that cannot differ were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one run repeated"), std::string::npos) << e.what();
  }
  o.replicates = 1;
  o.iterations = 1;
  o.test_iterations = {1};
  EXPECT_NO_THROW(run_adaptation(o, maps));
}

TEST(HexapodAdaptation, VariantsUseTheirMapsAndRunsAreDeterministic) {
  AdaptationOptions o = small_options("A");
  const auto maps = random_maps(o.adaptation_case, 3);
  o.threads = 1;
  const AdaptationResults one = run_adaptation(o, maps);
  o.threads = 2;
  const AdaptationResults two = run_adaptation(o, maps);
  ASSERT_EQ(one.runs.size(), 8u);
  const tasks::hexapod::Scenario target(tasks::hexapod::Environment::kHardStairs, {},
                                        tasks::hexapod::ControllerKind::k54);
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    const AdaptationRun& r = one.runs[i];
    ASSERT_EQ(r.trials.size(), 3u);
    double best = -1e300;
    for (std::size_t t = 0; t < r.trials.size(); ++t) {
      const AdaptationTrial& e = r.trials[t];
      const qd::Elite* elite = maps.at(e.situation).at(static_cast<std::size_t>(e.map)).at(e.cell);
      ASSERT_NE(elite, nullptr) << "a trial ran an empty cell";
      EXPECT_EQ(e.predicted, elite->reward);
      if (t == 0) {
        EXPECT_EQ(e.reward, tasks::hexapod::evaluate(target, elite->genome).reward);  // the gait that ran
      }
      best = std::max(best, e.reward);
      EXPECT_EQ(e.best, best);
      if (r.variant == "ei-flat") {
        EXPECT_EQ(e.situation, "flat");
      } else if (r.variant == "ei-right") {
        EXPECT_EQ(e.situation, "hard_stairs");
      }
      const AdaptationTrial& f = two.runs[i].trials[t];
      EXPECT_EQ(e.reward, f.reward);
      EXPECT_EQ(e.cell, f.cell);
      EXPECT_EQ(e.situation + std::to_string(e.map), f.situation + std::to_string(f.map));
    }
  }
  // Own cells (the default): ei-flat searches the cells of its one map, MLEI the union of its 8.
  EXPECT_EQ(one.runs[0].candidates, maps.at("flat").at(static_cast<std::size_t>(one.runs[0].trials[0].map)).size());
  EXPECT_GE(one.runs[6].candidates, one.runs[0].candidates);

  const AdaptationSummary s = summarize(one);
  EXPECT_EQ(s.tests.size(), 3u);  // MLEI against the 3 baselines at trial 3
  int chosen = 0;
  for (const auto& [situation, n] : s.mlei_choices) chosen += n;
  EXPECT_EQ(chosen, 2 * 3);
  const auto dir = test::fresh_dir("test_hexapod_adaptation_out");
  write_adaptation_results(one, s, dir);
  for (const char* f : {"trials.csv", "summary.csv", "summary.txt", "setup.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
}

TEST(HexapodAdaptation, FirstTrialIsTheBestPredictedCell) {
  AdaptationOptions o = small_options("A");
  o.variants = {"ei-flat"};
  o.replicates = 1;
  o.iterations = 1;
  o.test_iterations = {};
  const auto maps = random_maps(o.adaptation_case, 2);
  const AdaptationResults r = run_adaptation(o, maps);
  const AdaptationTrial& first = r.runs[0].trials[0];
  const qd::GridArchive& map = maps.at("flat").at(static_cast<std::size_t>(first.map));
  EXPECT_EQ(first.predicted, map.best()->reward);
}

TEST(HexapodPriorMaps, CachedMapsAreReusedAndOtherSettingsRefused) {
  const auto dir = test::fresh_dir("test_hexapod_prior_maps");
  PriorMapOptions o;
  o.maps_per_situation = 2;
  o.evaluations = 40;
  o.map_elites.initial = 20;
  o.map_elites.batch = 20;
  const Situation flat;
  const std::vector<qd::GridArchive> built = prior_maps(flat, o, dir);
  ASSERT_EQ(built.size(), 2u);
  EXPECT_FALSE(built[0].empty());
  EXPECT_FALSE(built[0] == built[1]);  // two independent runs
  EXPECT_TRUE(std::filesystem::exists(dir / "flat-none-0.bin"));
  EXPECT_TRUE(std::filesystem::exists(dir / "flat-none-1.json"));
  o.threads = 2;  // the maps do not depend on the threads
  const std::vector<qd::GridArchive> again = prior_maps(flat, o, dir);
  EXPECT_TRUE(again[0] == built[0] && again[1] == built[1]);
  EXPECT_TRUE(build_prior_map(flat, o, 1) == built[1]);

  PriorMapOptions other = o;
  other.evaluations = 60;
  try {
    prior_maps(flat, other, dir);
    ADD_FAILURE() << "a map built with other settings was reused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flat-none-0.bin"), std::string::npos) << e.what();
  }
  // Maps of other emitters are other settings too; the paper's mutation needs no entry in the
  // record, so maps cached before emitters existed stay valid.
  EXPECT_EQ(test::read_text(dir / "flat-none-0.json").find("emitters"), std::string::npos);
  PriorMapOptions iso = o;
  iso.map_elites.emitters = qd::parse_emitters("iso-line");
  EXPECT_THROW(prior_maps(flat, iso, dir), InputError);
  const auto iso_dir = test::fresh_dir("test_hexapod_prior_maps_iso");
  const std::vector<qd::GridArchive> iso_maps = prior_maps(flat, iso, iso_dir);
  EXPECT_FALSE(iso_maps[0] == built[0]);
  EXPECT_NE(test::read_text(iso_dir / "flat-none-0.json").find("\"iso-line\""), std::string::npos);
  EXPECT_TRUE(prior_maps(flat, iso, iso_dir)[1] == iso_maps[1]);
  std::ofstream(dir / "flat-none-0.json") << "{ not json";
  EXPECT_THROW(prior_maps(flat, o, dir), InputError);
  std::filesystem::remove(dir / "flat-none-0.json");
  EXPECT_THROW(prior_maps(flat, o, dir), InputError);  // a map without its record is not trusted
}

TEST(HexapodAdaptCli, EndToEndWithATinyBudgetAndBadUsage) {
  const auto dir = test::fresh_dir("test_hexapod_adapt_cli");
  const std::string common =
      " --maps " + (dir / "maps").string() + " --out " + (dir / "out").string() + " --no-plots --quiet";
  const std::string tiny =
      " --maps-per-situation 3 --map-evaluations 40 --maps-per-replicate 2 --replicates 2"
      " --iterations 2 --test-iterations 2";
  auto adapt = [&](const std::string& args) { return test::run_mlei("hexapod adapt " + args + common).code; };
  EXPECT_EQ(adapt("--case B" + tiny), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "summary.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "maps" / "hard_stairs-none-0.bin"));
  auto setup = [&] { return test::read_text(dir / "out" / "setup.json"); };
  EXPECT_NE(setup().find("\"pool_situations\": true"), std::string::npos);  // the mlei protocol's preset
  EXPECT_NE(setup().find("\"policy_spread_scale\": 1.0"), std::string::npos);
  EXPECT_NE(setup().find("\"cell_mean_shrinkage\": 1.0"), std::string::npos);
  EXPECT_NE(setup().find("\"reward_unit\": \"prior-spread\""), std::string::npos);
  EXPECT_NE(setup().find("\"gait_evidence\": \"simulated\""), std::string::npos);
  EXPECT_NE(setup().find("\"priors\": \"situations\""), std::string::npos);
  EXPECT_NE(setup().find("\"gap_stds\": [\n        0.0,\n        0.25,"), std::string::npos);  // the learned gap
  // The run again from its setup.json alone: the same trials (but for the time each took).
  std::filesystem::copy_file(dir / "out" / "setup.json", dir / "first_setup.json");
  const std::string first_trials = without_last_column(test::read_text(dir / "out" / "trials.csv"));
  EXPECT_EQ(test::run_mlei("hexapod adapt --config " + (dir / "first_setup.json").string() + " --maps " +
                           (dir / "maps").string() + " --out " + (dir / "again").string() + " --no-plots --quiet")
                .code,
            0);
  EXPECT_EQ(without_last_column(test::read_text(dir / "again" / "trials.csv")), first_trials);
  // --protocol over that file switches every protocol setting, another flag only its own.
  EXPECT_EQ(adapt("--config " + (dir / "first_setup.json").string() + " --protocol paper --cells own --iterations 3"), 0);
  EXPECT_NE(setup().find("\"gait_evidence\": \"map\""), std::string::npos);
  EXPECT_NE(setup().find("\"iterations\": 3,"), std::string::npos);
  EXPECT_NE(setup().find("\"replicates\": 2,"), std::string::npos);  // the file's
  // A plain object of some options; a setup.json that lacks some (written before 0.8.0) is refused.
  std::ofstream(dir / "partial.json") << "{\"case\": \"B\", \"seed\": 2}";
  EXPECT_EQ(adapt("--config " + (dir / "partial.json").string() + tiny), 0);
  EXPECT_NE(setup().find("\"seed\": 2,"), std::string::npos);
  std::ofstream(dir / "old_setup.json") << "{\"case\": \"B\", \"options\": {\"replicates\": 2}}";
  EXPECT_EQ(adapt("--config " + (dir / "old_setup.json").string()), 2);
  std::ofstream(dir / "bad.json") << "{\"replicate\": 2}";
  EXPECT_EQ(adapt("--config " + (dir / "bad.json").string()), 2);
  EXPECT_EQ(adapt("--config " + (dir / "missing.json").string()), 2);
  EXPECT_EQ(adapt("--case B --fit-sigma-f maybe" + tiny), 2);
  // One map per situation has no sibling to measure the policy spread by: refused, unless it is off.
  const std::string single =
      " --maps-per-situation 3 --map-evaluations 40 --maps-per-replicate 1 --replicates 2"
      " --iterations 2 --test-iterations 2";
  EXPECT_EQ(adapt("--case B" + single), 2);
  EXPECT_EQ(adapt("--case B --policy-spread 0" + single), 0);
  EXPECT_EQ(adapt("--case B --protocol paper --cells own" + tiny), 0);
  EXPECT_NE(setup().find("\"pool_situations\": false"), std::string::npos);
  EXPECT_NE(setup().find("\"policy_spread_scale\": 0.0"), std::string::npos);
  EXPECT_NE(setup().find("\"cell_mean_shrinkage\": 1.0"), std::string::npos);
  EXPECT_NE(setup().find("\"reward_unit\": \"absolute\""), std::string::npos);
  EXPECT_NE(setup().find("\"gait_evidence\": \"map\""), std::string::npos);
  EXPECT_EQ(adapt("--case B --protocol paper --cells own --pool-situations true" + tiny), 0);
  EXPECT_NE(setup().find("\"pool_situations\": true"), std::string::npos);  // a flag overrides the preset
  // Shrinkage and the maps' own values as evidence are for maps predicting their own gaits.
  EXPECT_EQ(adapt("--case B --shrinkage 0.5" + tiny), 2);
  EXPECT_EQ(adapt("--case B --priors maps --shrinkage 0.5" + tiny), 0);
  EXPECT_NE(setup().find("\"cell_mean_shrinkage\": 0.5"), std::string::npos);
  EXPECT_EQ(adapt("--case B --shrinkage 2" + tiny), 2);
  EXPECT_EQ(adapt("--case B --situations easy_stairs,hard_stairs" + tiny), 0);
  EXPECT_NE(setup().find("\"weighed_situations\": [\n      \"easy_stairs\",\n      \"hard_stairs\"\n    ]"),
            std::string::npos);
  EXPECT_EQ(adapt("--case B --situations medium_stairs" + tiny), 2);  // the target, not a prior of B
  EXPECT_EQ(adapt("--case B --priors maps --gait-evidence map" + tiny), 0);
  EXPECT_NE(setup().find("\"gait_evidence\": \"map\""), std::string::npos);
  EXPECT_EQ(adapt("--case B --gait-evidence simulation" + tiny), 2);
  EXPECT_EQ(adapt("--case Q"), 2);
  EXPECT_EQ(adapt("--case B --variants ei-right" + tiny), 2);
  EXPECT_EQ(adapt("--iterations 0"), 2);
}

// The summary on hand-made runs: quartiles of the best distances, and a test whose direction is
// known (MLEI's 3 bests all above the baseline's: U = 9, exact two-sided p = 2 / C(6, 3) = 0.1).
TEST(HexapodReport, SummaryOfHandMadeRuns) {
  AdaptationResults res;
  res.options = small_options("A");
  res.options.variants = {"ei-flat", "mlei"};
  res.options.replicates = 3;
  res.options.iterations = 1;
  res.options.test_iterations = {1};
  const double best[2][3] = {{0.0, 1.0, 2.0}, {3.0, 4.0, 5.0}};
  for (int v = 0; v < 2; ++v)
    for (int r = 0; r < 3; ++r) {
      AdaptationRun run;
      run.variant = res.options.variants[static_cast<std::size_t>(v)];
      run.replicate = r;
      AdaptationTrial t;
      t.situation = "flat";
      t.reward = t.best = best[v][r];
      run.trials.push_back(t);
      res.runs.push_back(run);
    }
  const AdaptationSummary s = summarize(res);
  EXPECT_EQ(s.median[0][0], 1.0);
  EXPECT_EQ(s.q25[1][0], 3.5);
  EXPECT_EQ(s.q75[1][0], 4.5);
  ASSERT_EQ(s.tests.size(), 1u);
  EXPECT_EQ(s.tests[0].u, 9.0);
  EXPECT_NEAR(s.tests[0].p_value, 0.1, 1e-12);
  EXPECT_TRUE(s.tests[0].reference_larger);
  EXPECT_EQ(s.mlei_choices.at("flat"), 3);
  EXPECT_NE(format_summary(res, s).find("MLEI higher"), std::string::npos);
}

// ei-right needs a prior situation that corresponds to the target: cases B, D and F have none.
TEST(HexapodCases, DefaultVariantsLeaveOutEiRightWhereNoPriorIsRight) {
  for (const AdaptationCase& c : paper_cases()) {
    const std::vector<std::string> v = default_variants(c);
    const bool has_right = std::find(v.begin(), v.end(), "ei-right") != v.end();
    EXPECT_EQ(has_right, c.right_prior >= 0) << c.id;
    EXPECT_EQ(v.size(), has_right ? 4u : 3u) << c.id;
    EXPECT_EQ(v.back(), "mlei") << c.id;
  }
  EXPECT_EQ(default_variants(paper_case("B")), (std::vector<std::string>{"ei-flat", "ei-random", "mlei"}));
}
