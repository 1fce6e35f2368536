// The simulated reality gap at a tiny budget: the gap of a reality with itself is none, the
// experiment runs every replicate as a session (its journal holds the trials), the same trials in
// this process and through real `mlei session` processes, and its results depend only on the seed,
// not on how many sessions run at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "mlei/core/error.hpp"
#include "mlei/experiments/reality_gap.hpp"
#include "mlei/tasks/hexapod/reality.hpp"
#include "run_mlei.hpp"
#include "session_process.hpp"

using namespace mlei;
namespace fs = std::filesystem;

namespace {

// The tests' maps, built once per build folder and shared by the tests of this file (ctest runs them
// one at a time: RESOURCE_LOCK in CMakeLists.txt).
fs::path shared_maps() { return fs::path(MLEI_BINARY_DIR) / "test_data" / "reality_gap_maps"; }

experiments::RealityGapOptions tiny(const fs::path& dir, int threads) {
  experiments::RealityGapOptions o;
  o.maps = shared_maps();
  o.prior_maps.maps_per_situation = 2;  // so that two replicates draw different maps
  o.prior_maps.evaluations = 400;
  o.replicates = 2;
  o.iterations = 3;
  o.maps_per_replicate = 1;
  o.variants = {"ei-intact", "mlei"};
  o.policy_spread_scale = 0;  // one map per situation: no sibling to measure the spread by
  o.test_iterations = {3};
  o.threads = threads;
  o.work_dir = dir / ("sessions" + std::to_string(threads));
  return o;
}

std::size_t lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

}  // namespace

TEST(RealityGap, ARealityHasNoGapWithItselfAndTheDefaultOneHasSome) {
  const fs::path dir = test::fresh_dir("mlei_reality_gap_measure");
  const experiments::RealityGapOptions o = tiny(dir, 0);
  const qd::GridArchive map =
      experiments::prior_maps(experiments::parse_situation("flat"), o.prior_maps, o.maps).front();
  experiments::GapOptions g;
  g.gaits = 12;
  const tasks::hexapod::Scenario sim;
  const experiments::GapMeasurement same = experiments::measure_reality_gap(map, sim, sim, g);
  EXPECT_EQ(same.simulator, same.reality);
  EXPECT_DOUBLE_EQ(same.spearman, 1.0);
  EXPECT_EQ(same.median_loss, 0.0);
  EXPECT_DOUBLE_EQ(same.best_tenth_kept, 1.0);
  const tasks::hexapod::Scenario real(tasks::hexapod::Environment::kFlat, {}, tasks::hexapod::ControllerKind::k54,
                                      tasks::hexapod::reality_model("default"));
  const experiments::GapMeasurement gap = experiments::measure_reality_gap(map, sim, real, g);
  EXPECT_EQ(gap.simulator, same.simulator);  // the same gaits, drawn by the seed
  EXPECT_NE(gap.reality, gap.simulator);
  EXPECT_LT(gap.spearman, 1.0);
  g.gaits = 1;
  EXPECT_THROW(experiments::measure_reality_gap(map, sim, real, g), InputError);
}

TEST(RealityGap, EveryReplicateIsASessionAndTheResultsDependOnlyOnTheSeed) {
  const fs::path dir = test::fresh_dir("mlei_reality_gap_run");
  experiments::RealityGapOptions processes = tiny(dir, 1);
  processes.open_session = cli::session_process_opener(test::kMlei);  // as the command line runs them
  const experiments::RealityGapResults one = experiments::run_reality_gap(processes);
  const experiments::RealityGapResults two = experiments::run_reality_gap(tiny(dir, 2));  // in this process
  ASSERT_EQ(one.runs.size(), 2u * 2u * 2u);       // conditions x variants x replicates
  ASSERT_EQ(one.comparisons.size(), 1u);          // one reality
  ASSERT_EQ(one.comparisons.front().size(), 2u);  // its two robots
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    const experiments::RealityRun &a = one.runs[i], &b = two.runs[i];
    ASSERT_EQ(a.trials.size(), 3u);
    EXPECT_EQ(a.best, b.best) << a.condition << " " << a.variant << " " << a.replicate;
    for (std::size_t t = 0; t < a.trials.size(); ++t) EXPECT_EQ(a.trials[t].cell, b.trials[t].cell);
    // EI runs one map, the intact robot's; the session's journal holds every trial.
    if (a.variant == "ei-intact") {
      for (const auto& t : a.trials) EXPECT_EQ(t.prior.rfind("flat-none-", 0), 0u) << t.prior;
    }
    const fs::path journal = dir / "sessions1" / "default" / a.condition / a.variant /
                             ("replicate-" + std::to_string(a.replicate)) / "journal.jsonl";
    EXPECT_EQ(lines(journal), 3u);
    // MLEI's priors are the 7 drawn maps as each of the 7 situations predicts them (the maps
    // evaluated in every situation, beside them); its tells carry each one's simulated distance for
    // the gait, and the prior that ran it predicts its own stored value, since the simulators are
    // deterministic.
    if (a.variant == "mlei") {
      for (const auto& t : a.trials) EXPECT_NE(t.prior.find(".bin"), std::string::npos) << t.prior;
      EXPECT_TRUE(fs::exists(shared_maps() / "flat-none-0@flat-remove:3.bin"));
    }
    std::ifstream in(journal);
    std::size_t t = 0;
    for (std::string line; std::getline(in, line); ++t) {
      const nlohmann::json entry = nlohmann::json::parse(line);
      if (a.variant == "ei-intact") {
        EXPECT_FALSE(entry.contains("predictions"));
        continue;
      }
      ASSERT_TRUE(entry.contains("predictions")) << line;
      EXPECT_EQ(entry.at("predictions").size(), 49u);  // 7 maps x 7 situations
      const std::vector<double> p = entry.at("predictions").get<std::vector<double>>();
      EXPECT_NE(std::find(p.begin(), p.end(), a.trials[t].predicted), p.end()) << line;
    }
  }
  // mlei learns each situation's gap: its trials carry the chosen map's posterior gap, which the
  // exact models do not have.
  // (The first trial is the maps' best cell: no data, no gap yet.)
  for (const auto& r : one.runs)
    for (std::size_t t = 0; t < r.trials.size(); ++t)
      EXPECT_EQ(std::isnan(r.trials[t].gap), r.variant == "ei-intact" || t == 0) << r.variant << " " << t;
  // The other MLEI variants: no predictions told without the simulated evidence, exact ones, and the
  // maps as priors with their situation's gap learned.
  experiments::RealityGapOptions others = tiny(dir, 1);
  others.variants = {"mlei-map", "mlei-exact", "mlei-learned", "mlei-max", "mlei-flat"};
  others.replicates = 1;
  others.work_dir = dir / "sessions_others";
  const experiments::RealityGapResults other = experiments::run_reality_gap(others);
  EXPECT_TRUE(other.comparisons.front().front().tests.empty());  // mlei, the reference, did not run
  const auto journal_of = [&](const std::string& variant) {
    return test::read_text(dir / "sessions_others" / "default" / one.runs.back().condition / variant / "replicate-0" /
                           "journal.jsonl");
  };
  EXPECT_EQ(journal_of("mlei-map").find("predictions"), std::string::npos);
  for (const std::string v : {"mlei-exact", "mlei-learned"}) {  // a prediction per map: 7
    const std::string line = journal_of(v).substr(0, journal_of(v).find('\n'));
    EXPECT_EQ(nlohmann::json::parse(line).at("predictions").size(), 7u) << v;
  }
  // mlei-max: the same 49 priors as mlei, each its own (the maximum over the situations).
  const std::string max_line = journal_of("mlei-max").substr(0, journal_of("mlei-max").find('\n'));
  EXPECT_EQ(nlohmann::json::parse(max_line).at("predictions").size(), 49u);
  // mlei-flat: an eighth situation per map, every gait at one constant, told with every trial and
  // its own likelihood group.
  const std::string flat_line = journal_of("mlei-flat").substr(0, journal_of("mlei-flat").find('\n'));
  const nlohmann::json flat_predictions = nlohmann::json::parse(flat_line).at("predictions");
  ASSERT_EQ(flat_predictions.size(), 56u);  // 7 maps x 8 situations
  const double constant = flat_predictions[7].get<double>();
  for (std::size_t m = 0; m < 7; ++m) EXPECT_EQ(flat_predictions[8 * m + 7].get<double>(), constant) << m;
  double sum = 0;  // the constant is the mean of every map's values
  std::size_t n = 0;
  for (const experiments::Situation& situation : experiments::paper_case("E").priors)
    for (const qd::GridArchive& m : experiments::prior_maps(situation, others.prior_maps, others.maps))
      for (const qd::Elite* e : m.elites()) sum += e->reward, ++n;
  EXPECT_NEAR(constant, sum / static_cast<double>(n), 1e-12);
  const auto bo_of = [&](const fs::path& sessions, const std::string& variant) {
    return nlohmann::json::parse(test::read_text(sessions / "default" / one.runs.back().condition / variant /
                                                 "replicate-0" / "session.json"))
        .at("bo");
  };
  // The process was given the same BO options, as the file it read.
  EXPECT_EQ(nlohmann::json::parse(test::read_text(dir / "sessions1" / "default" / one.runs.back().condition / "mlei" /
                                                  "replicate-0" / "bo.json")),
            bo_of(dir / "sessions1", "mlei"));
  EXPECT_FALSE(bo_of(dir / "sessions_others", "mlei-max").at("policy_mixture").get<bool>());
  const nlohmann::json flat_groups = bo_of(dir / "sessions_others", "mlei-flat").at("likelihood_groups");
  EXPECT_EQ(flat_groups.size(), 56u);
  EXPECT_EQ(*std::max_element(flat_groups.begin(), flat_groups.end()), 7);
  EXPECT_TRUE(bo_of(dir / "sessions1", "mlei").at("policy_mixture").get<bool>());
  for (const auto& r : other.runs)
    for (std::size_t t = 0; t < r.trials.size(); ++t)
      EXPECT_EQ(std::isnan(r.trials[t].gap),
                (r.variant != "mlei-learned" && r.variant != "mlei-max" && r.variant != "mlei-flat") || t == 0)
          << r.variant;
  experiments::RealityGapOptions bad = tiny(dir, 1);
  bad.maps_per_replicate = 3;  // of 2 maps per situation
  EXPECT_THROW(experiments::run_reality_gap(bad), InputError);
  bad = tiny(dir, 1);
  bad.maps_per_replicate = 2;  // every replicate would draw the same maps
  try {
    experiments::run_reality_gap(bad);
    ADD_FAILURE() << "replicates that cannot differ were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one run repeated"), std::string::npos) << e.what();
  }
  bad.replicates = 1;
  EXPECT_NO_THROW(bad.validate());
  bad = tiny(dir, 1);
  bad.variants = {"mlei", "mlei"};
  EXPECT_THROW(experiments::run_reality_gap(bad), InputError);
  bad.variants = {"mlei-perfect"};
  EXPECT_THROW(experiments::run_reality_gap(bad), InputError);
  bad = tiny(dir, 1);
  bad.gap.stds = {0.5, 0.25};  // not increasing
  EXPECT_THROW(experiments::run_reality_gap(bad), InputError);
  bad = tiny(dir, 1);
  bad.policy_spread_scale = 1;  // with one map per replicate
  EXPECT_THROW(experiments::run_reality_gap(bad), InputError);
  bad = tiny(dir, 1);
  bad.realities = {"mars"};
  EXPECT_THROW(experiments::run_reality_gap(bad), InputError);
  bad.realities = {"default", "default"};
  EXPECT_THROW(experiments::run_reality_gap(bad), InputError);
  bad.realities = {};
  EXPECT_THROW(experiments::run_reality_gap(bad), InputError);
}

// Several realities: a table each, in the order given, and the replicates of all of them pooled;
// a reality's runs are those of the same reality run alone, and the map simulator itself has no gap.
TEST(RealityGap, SeveralRealitiesAreEachTabledAndPooled) {
  const fs::path dir = test::fresh_dir("mlei_reality_gap_realities");
  experiments::RealityGapOptions o = tiny(dir, 2);
  o.iterations = 2;
  o.test_iterations = {2};
  o.gap_gaits = 6;
  o.realities = {"simulator", "default"};
  const experiments::RealityGapResults both = experiments::run_reality_gap(o);
  ASSERT_EQ(both.comparisons.size(), 2u);
  ASSERT_EQ(both.pooled.size(), 2u);  // per condition
  ASSERT_EQ(both.gaps.size(), 2u);
  EXPECT_DOUBLE_EQ(both.gaps[0].spearman, 1.0);
  EXPECT_EQ(both.gaps[0].median_loss, 0.0);
  EXPECT_EQ(both.runs.size(), 2u * 2u * 2u * 2u);  // realities x conditions x variants x replicates
  EXPECT_EQ(both.runs.front().reality, "simulator");
  EXPECT_EQ(both.runs.back().reality, "default");
  // Pooled: every reality's replicates, 2 x 2 per variant.
  const experiments::Comparison& pooled = both.pooled.front();
  ASSERT_EQ(pooled.variants, o.variants);
  o.realities = {"default"};
  o.work_dir = dir / "alone";
  const experiments::RealityGapResults alone = experiments::run_reality_gap(o);
  ASSERT_EQ(alone.runs.size(), 8u);
  for (std::size_t i = 0; i < alone.runs.size(); ++i) EXPECT_EQ(alone.runs[i].best, both.runs[8 + i].best);
  EXPECT_TRUE(alone.pooled.empty());
  const fs::path out = dir / "out";
  o.realities = {"simulator", "default"};
  experiments::write_reality_gap(both, o, out);
  const std::string summary = test::read_text(out / "summary.txt");
  EXPECT_NE(summary.find("reality 'simulator'"), std::string::npos) << summary;
  EXPECT_NE(summary.find("all 2 realities pooled (4 replicates per variant)"), std::string::npos) << summary;
  const nlohmann::json setup = nlohmann::json::parse(test::read_text(out / "setup.json"));
  EXPECT_EQ(setup.at("realities").size(), 2u);
  EXPECT_EQ(setup.at("realities")[1].at("reality"), "default");
  EXPECT_EQ(lines(out / "trials.csv"), 1u + 16u * 2u);  // a row per trial
}
