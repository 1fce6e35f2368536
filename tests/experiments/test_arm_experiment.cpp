#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mlei/core/error.hpp"
#include "mlei/core/hash.hpp"
#include "mlei/experiments/arm_options.hpp"
#include "mlei/experiments/arm_report.hpp"
#include "run_mlei.hpp"

using namespace mlei;
using namespace mlei::experiments;
namespace fs = std::filesystem;

namespace {
ArmExperimentOptions small_options() {
  ArmExperimentOptions o;
  o.replicates = 3;
  o.iterations = 3;
  o.test_episodes = {2, 6};
  o.bo.box_search.global_evaluations = 200;
  o.bo.box_search.local_evaluations = 50;
  o.bo.fit.iterations = 50;
  return o;
}

}  // namespace

TEST(ArmSetup, ThePapersTenPriors) {
  ArmSetup s = ArmSetup::paper(5);
  ASSERT_EQ(s.prior_targets.size(), 9u);
  EXPECT_EQ(s.prior_targets[0], Eigen::Vector2d(3.6, 3.3));
  EXPECT_EQ(s.prior_targets[3], Eigen::Vector2d(-3.0, -3.0));
  for (std::size_t k = 4; k < 9; ++k) EXPECT_LE(s.prior_targets[k].cwiseAbs().maxCoeff(), 3.0);
  EXPECT_EQ(ArmSetup::paper(5).prior_targets, s.prior_targets);
  EXPECT_NE(ArmSetup::paper(6).prior_targets[4], s.prior_targets[4]);
  auto priors = s.priors();
  ASSERT_EQ(priors.size(), 10u);
  Vector q = Vector::Zero(5);  // end effector at (5, 0)
  EXPECT_EQ((*priors[0])(q), 0.0);
  EXPECT_NEAR((*priors[3])(q), -5.0, 1e-12);  // target [0, 0]
  EXPECT_NEAR(s.reward(q), -std::hypot(2.0, 3.0), 1e-12);
}

TEST(ArmExperiment, DeterministicWhateverTheThreadsAndVariantsShareInitialTrials) {
  ArmExperimentOptions o = small_options();
  o.threads = 1;
  ArmResults a = run_arm_experiment(o);
  o.threads = 2;
  ArmResults b = run_arm_experiment(o);
  ASSERT_EQ(a.runs.size(), 12u);
  for (std::size_t i = 0; i < a.runs.size(); ++i)
    for (std::size_t e = 0; e < a.runs[i].trace.size(); ++e) EXPECT_EQ(a.runs[i].trace[e].x, b.runs[i].trace[e].x);
  // Replicate 1 of every variant starts from the same three random trials.
  for (std::size_t v = 1; v < 4; ++v)
    for (int e = 0; e < 3; ++e) EXPECT_EQ(a.runs[v * 3 + 1].trace[e].x, a.runs[1].trace[e].x);
  for (const ArmRun& run : a.runs) {
    ASSERT_EQ(run.trace.size(), 6u);
    for (std::size_t e = 1; e < run.trace.size(); ++e)
      EXPECT_GE(run.trace[e].best_reward, run.trace[e - 1].best_reward);
    EXPECT_EQ(run.prior_names.size(), run.variant == "mlei" || run.variant == "ei-random" ? 10u : 1u);
  }
}

TEST(ArmExperiment, SummaryIsConsistentWithTheRuns) {
  ArmResults r = run_arm_experiment(small_options());
  ArmSummary s = summarize(r);
  auto best = r.best_distances();
  ASSERT_EQ(s.variants.size(), 4u);
  for (std::size_t v = 0; v < 4; ++v) {
    ASSERT_EQ(s.median[v].size(), 6u);
    for (std::size_t e = 0; e < 6; ++e) {
      EXPECT_LE(s.q25[v][e], s.median[v][e]);
      EXPECT_LE(s.median[v][e], s.q75[v][e]);
    }
    std::vector<double> last{best[v][0][5], best[v][1][5], best[v][2][5]};
    std::sort(last.begin(), last.end());
    EXPECT_EQ(s.median[v][5], last[1]);
  }
  ASSERT_EQ(s.tests.size(), 3u * 2u);  // 3 baselines x 2 test episodes
  for (const VariantTest& t : s.tests) {
    EXPECT_GE(t.p_value, 0.0);
    EXPECT_LE(t.p_value, 1.0);
  }
  EXPECT_NE(format_summary(r, s).find("MLEI"), std::string::npos);
}

TEST(ArmExperiment, RejectsBadOptions) {
  ArmExperimentOptions o = small_options();
  o.replicates = 0;
  EXPECT_THROW(run_arm_experiment(o), InputError);
  o = small_options();
  o.variants = {"mlei", "ucb-magic"};
  EXPECT_THROW(run_arm_experiment(o), InputError);
  o = small_options();
  o.test_episodes = {50};
  EXPECT_THROW(run_arm_experiment(o), InputError);
}

TEST(ArmCli, EndToEndWithASmallBudget) {
  fs::path out = fs::temp_directory_path() / "mlei_test_arm_cli";
  fs::remove_all(out);
  ASSERT_EQ(
      test::run_mlei("arm --replicates 2 --iterations 2 --fit-iterations 30 --no-plots --quiet --out " + out.string())
          .code,
      0);
  for (const char* f : {"episodes.csv", "summary.csv", "summary.txt", "setup.json", "solution.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::string episodes = test::read_text(out / "episodes.csv");
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 1 + 4 * 2 * 5);  // header + rows
  EXPECT_EQ(episodes.rfind("variant,replicate,episode,reward,distance,best_distance", 0), 0u);
  EXPECT_NE(test::read_text(out / "setup.json").find("\"targets_seed\": 5"), std::string::npos);
  // The run again from its setup.json: the same episodes (but for the time each step took).
  const fs::path again = out.string() + "_again";
  fs::remove_all(again);
  fs::copy_file(out / "setup.json", out.string() + "_setup.json", fs::copy_options::overwrite_existing);
  ASSERT_EQ(
      test::run_mlei("arm --config " + out.string() + "_setup.json --no-plots --quiet --out " + again.string()).code,
      0);
  const auto without_seconds = [](const std::string& csv) {  // the ask_seconds column, the 12th
    std::istringstream in(csv);
    std::string out_text, line;
    while (std::getline(in, line)) {
      int field = 1;
      bool quoted = false;
      for (char c : line) {
        if (c == '"') quoted = !quoted;
        if (c == ',' && !quoted) ++field;
        if (field != 12) out_text += c;
      }
      out_text += "\n";
    }
    return out_text;
  };
  EXPECT_EQ(without_seconds(test::read_text(again / "episodes.csv")), without_seconds(episodes));
  // A flag beside the file replaces its value; --protocol all the protocol's settings.
  ASSERT_EQ(test::run_mlei("arm --config " + out.string() +
                           "_setup.json --protocol paper --replicates 1 --no-plots "
                           "--quiet --out " +
                           again.string())
                .code,
            0);
  const std::string setup = test::read_text(again / "setup.json");
  EXPECT_NE(setup.find("\"box_search\": \"direct-bobyqa\""), std::string::npos);
  EXPECT_NE(setup.find("\"replicates\": 1,"), std::string::npos);
  EXPECT_NE(setup.find("\"fit_iterations\": 30,"), std::string::npos);  // the file's
  std::ofstream(out.string() + "_bad.json") << "{\"bo\": {\"kernel\": \"rbf\"}}";
  EXPECT_EQ(test::run_mlei("arm --config " + out.string() + "_bad.json --no-plots --quiet --out /tmp/mlei_never").code,
            2);
  fs::remove_all(out);
  fs::remove_all(again);
}

// The paper protocol is the paper's code: sigma_f fixed at 1, warm starts, DIRECT-L + BOBYQA;
// ours differs only where docs/arm-experiment.md says why.
TEST(ArmProtocol, PresetsAndTheirRecord) {
  const bo::Options paper = arm_options(Protocol::kPaper).bo, ours = arm_options(Protocol::kMlei).bo;
  EXPECT_FALSE(paper.fit.fit_signal_variance);
  EXPECT_TRUE(paper.fit.warm_start);
  EXPECT_FALSE(paper.fit.restart_from_initial);
  EXPECT_EQ(paper.box_search.strategy, search::BoxStrategy::kDirectBobyqa);
  EXPECT_EQ(ours.box_search.strategy, search::BoxStrategy::kRandomCandidates);
  EXPECT_TRUE(ours.fit.restart_from_initial);
  EXPECT_GT(ours.box_search.local_candidates, 0);
  EXPECT_EQ(ArmExperimentOptions{}.protocol, Protocol::kMlei);
  // The protocols as settings: the same keys, each switching every setting of the other.
  const nlohmann::json paper_settings = arm_protocol_settings(Protocol::kPaper);
  const nlohmann::json our_settings = arm_protocol_settings(Protocol::kMlei);
  EXPECT_EQ(paper_settings["bo"].size(), our_settings["bo"].size());
  for (auto it = paper_settings["bo"].begin(); it != paper_settings["bo"].end(); ++it)
    EXPECT_TRUE(our_settings["bo"].contains(it.key())) << it.key();
  const OptionTable<ArmExperimentOptions>& table = arm_option_table();
  EXPECT_EQ(table.to_json(table.from_json(paper_settings, arm_options(Protocol::kMlei))),
            table.to_json(arm_options(Protocol::kPaper)));
  const nlohmann::json config = {{"protocol", "paper"}, {"bo", {{"local_scale", 0.1}}}};
  const ArmExperimentOptions configured = configure_arm(config);
  EXPECT_EQ(configured.bo.box_search.local_scale, 0.1);
  EXPECT_EQ(configured.bo.box_search.strategy, search::BoxStrategy::kDirectBobyqa);
  EXPECT_EQ(table.to_json(configure_arm(nullptr)), table.to_json(ArmExperimentOptions{}));
  EXPECT_EQ(parse_protocol("paper"), Protocol::kPaper);
  EXPECT_THROW(parse_protocol("limbo"), InputError);
  fs::path out = fs::temp_directory_path() / "mlei_test_arm_protocol";
  fs::remove_all(out);
  ASSERT_EQ(test::run_mlei("arm --protocol paper --replicates 1 --iterations 1 --variants mlei --fit-iterations 5 "
                           "--no-plots --quiet --out " +
                           out.string())
                .code,
            0);
  const std::string setup = test::read_text(out / "setup.json");
  EXPECT_NE(setup.find("\"protocol\": \"paper\""), std::string::npos);
  EXPECT_NE(setup.find("\"box_search\": \"direct-bobyqa\""), std::string::npos);
  // A flag overrides the preset.
  ASSERT_EQ(test::run_mlei("arm --protocol paper --inner-search random --replicates 1 --iterations 1 --variants mlei "
                           "--fit-iterations 5 --no-plots --quiet --out " +
                           out.string())
                .code,
            0);
  EXPECT_NE(test::read_text(out / "setup.json").find("\"box_search\": \"random\""), std::string::npos);
  EXPECT_EQ(test::run_mlei("arm --protocol limbo --no-plots --quiet --out /tmp/mlei_never").code, 2);
  EXPECT_EQ(test::run_mlei("arm --inner-search cmaes --no-plots --quiet --out /tmp/mlei_never").code, 2);
  fs::remove_all(out);
}

TEST(ArmCli, BadUsageExitsWithTwo) {
  EXPECT_EQ(test::run_mlei("arm --replicates 0 --no-plots --quiet --out /tmp/mlei_never").code, 2);
  EXPECT_EQ(test::run_mlei("arm --variants mlei,bogus --no-plots --quiet --out /tmp/mlei_never").code, 2);
  EXPECT_EQ(test::run_mlei("arm --no-such-option").code, 2);
  EXPECT_EQ(test::run_mlei("arm --replicates abc").code, 2);
  EXPECT_EQ(test::run_mlei("nonsense").code, 2);
  EXPECT_EQ(test::run_mlei("--help").code, 0);
  EXPECT_EQ(test::run_mlei("arm --help").code, 0);
  EXPECT_FALSE(fs::exists("/tmp/mlei_never"));
}

// The exact trace of a short run, pinned: the results of the default build must be the same on
// every CPU that runs it (docs/reproducibility.md), so any change of arithmetic (compiler
// flags, instruction set, the order of a sum) must show here. Only the builds with the fixed
// instruction set promise that; a -march=native build skips it. A deliberate change of the
// numbers updates the constant, and the arm tables (README, docs/arm-experiment.md) with it.
TEST(ArmExperiment, PinnedTraceOfTheReproducibleBuild) {
#ifndef MLEI_PINNED_ARITHMETIC
  GTEST_SKIP() << "pinned for the default build (-march=x86-64-v3, no sanitizers); this one: -march=" << MLEI_ARCH_NAME;
#else
  ArmExperimentOptions o = small_options();
  Fnv1a hash;
  for (Protocol protocol : {Protocol::kMlei, Protocol::kPaper}) {
    o.protocol = protocol;
    o.bo = arm_options(protocol).bo;
    o.bo.box_search.global_evaluations = 200;
    o.bo.box_search.local_evaluations = 50;
    o.bo.fit.iterations = 50;
    for (const ArmRun& run : run_arm_experiment(o).runs)
      for (const bo::TraceEntry& e : run.trace) {
        hash.add(e.x.data(), sizeof(double) * static_cast<std::size_t>(e.x.size()));
        hash.add(&e.reward, sizeof e.reward).add(&e.prior, sizeof e.prior).add(&e.acquisition, sizeof e.acquisition);
        hash.add(e.log_likelihoods.data(), sizeof(double) * e.log_likelihoods.size());
      }
  }
  EXPECT_EQ(hash.value(), 0x3c5eeb7b56d1affeULL) << std::hex << "trace hash 0x" << hash.value();
#endif
}
