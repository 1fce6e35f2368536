// `mlei hexapod adapt`'s options as data: the table, the protocols as settings, a run's
// configuration from a file and flags.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "expect_input_error.hpp"
#include "mlei/core/option_table.hpp"
#include "mlei/experiments/adaptation_options.hpp"
#include "mlei/experiments/reality_gap_options.hpp"

namespace mlei::experiments {
namespace {

using nlohmann::json;

// Every key of `a` (recursively into objects) is one of `b`'s, and the other way round.
void expect_same_keys(const json& a, const json& b, const std::string& where = "") {
  for (auto it = a.begin(); it != a.end(); ++it) {
    ASSERT_TRUE(b.contains(it.key())) << where + it.key();
    if (it.value().is_object()) expect_same_keys(it.value(), b[it.key()], where + it.key() + ".");
  }
  for (auto it = b.begin(); it != b.end(); ++it) EXPECT_TRUE(a.contains(it.key())) << where + it.key();
}

// The paper's code's settings (hexapod.md, "The paper's BO settings"), and ours.
TEST(AdaptationOptions, TheProtocolsSetWhatThePapersCodeAndOursDo) {
  const AdaptationOptions paper = adaptation_options(Protocol::kPaper);
  EXPECT_EQ(paper.protocol, Protocol::kPaper);
  EXPECT_EQ(paper.cells, CellSet::kIntersection);
  EXPECT_EQ(paper.policy_spread_scale, 0.0);
  EXPECT_EQ(paper.gait_evidence, GaitEvidence::kMapValue);
  EXPECT_FALSE(paper.pool_situations);
  EXPECT_FALSE(paper.situations_predict_every_map);
  EXPECT_FALSE(paper.bo.fit.fit_signal_variance);
  EXPECT_TRUE(paper.bo.fit.warm_start);
  EXPECT_FALSE(paper.bo.fit.restart_from_initial);
  EXPECT_EQ(paper.bo.fit.initial_length_scale, 0.2);
  EXPECT_EQ(paper.bo.reward_unit, bo::RewardUnit::kAbsolute);
  EXPECT_TRUE(paper.bo.gap.is_exact());

  const AdaptationOptions ours = adaptation_options(Protocol::kMlei);
  EXPECT_EQ(ours.protocol, Protocol::kMlei);
  EXPECT_EQ(ours.cells, CellSet::kOwn);
  EXPECT_EQ(ours.policy_spread_scale, 1.0);
  EXPECT_EQ(ours.gait_evidence, GaitEvidence::kSimulated);
  EXPECT_TRUE(ours.pool_situations);
  EXPECT_TRUE(ours.situations_predict_every_map);
  EXPECT_EQ(ours.cell_mean_shrinkage, 1.0);
  EXPECT_FALSE(ours.bo.fit.fit_signal_variance);
  EXPECT_TRUE(ours.bo.fit.warm_start);
  EXPECT_TRUE(ours.bo.fit.restart_from_initial);
  EXPECT_EQ(ours.bo.fit.initial_length_scale, 0.2);
  EXPECT_EQ(ours.bo.reward_unit, bo::RewardUnit::kPriorSpread);
  EXPECT_EQ(ours.bo.gap.stds, bo::GapPrior::learned().stds);
  // The defaults are the mlei protocol, key for key.
  EXPECT_EQ(adaptation_option_table().to_json(ours), adaptation_option_table().to_json(configure_adaptation({})));
  EXPECT_EQ(ours.adaptation_case.id, "A");
  EXPECT_EQ(ours.variants, default_variants(paper_case("A")));
}

TEST(AdaptationOptions, BothProtocolsNameTheSameSettings) {
  const json paper = adaptation_protocol_settings(Protocol::kPaper);
  const json ours = adaptation_protocol_settings(Protocol::kMlei);
  expect_same_keys(paper, ours);
  EXPECT_NE(paper, ours);
  EXPECT_EQ(ours["protocol"], "mlei");
  // Applying one over the other switches every setting: paper over mlei is the paper's options.
  const OptionTable<AdaptationOptions>& table = adaptation_option_table();
  EXPECT_EQ(table.to_json(table.from_json(paper, adaptation_options(Protocol::kMlei))),
            table.to_json(adaptation_options(Protocol::kPaper)));
  EXPECT_EQ(table.to_json(table.from_json(ours, adaptation_options(Protocol::kPaper))),
            table.to_json(adaptation_options(Protocol::kMlei)));
}

// Every field changed from its default is written and read back to the same value.
TEST(AdaptationOptions, EveryFieldRoundTrips) {
  AdaptationOptions o = adaptation_options(Protocol::kMlei);
  o.adaptation_case = paper_case("E");
  o.variants = {"ei-flat", "mlei-average"};
  o.replicates = 7;
  o.iterations = 4;
  o.maps_per_replicate = 3;
  o.test_iterations = {2, 4};
  o.seed = 99;
  o.threads = 1;
  o.protocol = Protocol::kPaper;
  o.cells = CellSet::kIntersection;
  o.imputation_variance_scale = 0.5;
  o.policy_spread_scale = 0.25;
  o.gait_evidence = GaitEvidence::kMapValue;
  o.cell_mean_shrinkage = 0.75;
  o.pool_situations = false;
  o.situations_predict_every_map = false;
  o.weighed_situations = {"flat", "flat/remove:0"};
  o.maps.maps_per_situation = 4;
  o.maps.evaluations = 400;
  o.maps.seed = 3;
  set_prior_map_emitters(o.maps, "cma-mae:5", "test");
  o.bo.likelihood_weight = 0.5;
  o.bo.gap = bo::GapPrior{{0, 1}, {1, 3}};

  const OptionTable<AdaptationOptions>& table = adaptation_option_table();
  const json written = table.to_json(o);
  const AdaptationOptions read = table.from_json(written, AdaptationOptions{});
  EXPECT_EQ(table.to_json(read), written);
  // Each field differs from the default, so the round trip is no accident of defaults.
  const json defaults = table.to_json(configure_adaptation({}));
  for (const std::string& key : table.keys()) {
    if (key == "bo") continue;  // its fields round-trip in test_options_json.cpp
    EXPECT_NE(written[key], defaults[key]) << key;
  }
  EXPECT_EQ(read.adaptation_case.id, "E");
  EXPECT_EQ(read.maps.map_elites.emitters.size(), o.maps.map_elites.emitters.size());
  EXPECT_EQ(read.maps.map_elites.archive_learning_rate, o.maps.map_elites.archive_learning_rate);
  EXPECT_EQ(read.bo.gap.weights, (std::vector<double>{1, 3}));
  // The description lists every key, the nested ones under theirs.
  std::vector<std::string> described;
  for (const OptionInfo& i : table.describe()) described.push_back(i.key);
  for (const std::string& key : table.keys())
    EXPECT_NE(std::find(described.begin(), described.end(), key), described.end()) << key;
  EXPECT_NE(std::find(described.begin(), described.end(), "bo.gap_stds"), described.end());
  EXPECT_NE(std::find(described.begin(), described.end(), "maps.evaluations"), described.end());
}

TEST(AdaptationOptions, AConfigurationIsTheProtocolThenItsValues) {
  // A protocol's settings first, then the configuration's own values over them.
  const AdaptationOptions o = configure_adaptation({{"protocol", "paper"}, {"cells", "own"}, {"case", "E"}});
  EXPECT_EQ(o.protocol, Protocol::kPaper);
  EXPECT_EQ(o.cells, CellSet::kOwn);
  EXPECT_EQ(o.policy_spread_scale, 0.0);
  EXPECT_EQ(o.bo.reward_unit, bo::RewardUnit::kAbsolute);
  // Case E has a right prior: its default variants include ei-right, and given ones are kept.
  EXPECT_EQ(o.variants, default_variants(paper_case("E")));
  EXPECT_EQ(configure_adaptation({{"case", "E"}, {"variants", {"mlei"}}}).variants, std::vector<std::string>{"mlei"});
  // A nested object changes only the keys it names.
  const AdaptationOptions nested = configure_adaptation({{"bo", {{"likelihood_weight", 0.5}}}});
  EXPECT_EQ(nested.bo.likelihood_weight, 0.5);
  EXPECT_EQ(nested.bo.reward_unit, bo::RewardUnit::kPriorSpread);
  EXPECT_EQ(nested.bo.fit.initial_length_scale, 0.2);
}

// The file, then the flags: a protocol among the flags replaces every setting the protocols differ
// on, including those the file set; every other flag replaces only its own.
TEST(AdaptationOptions, FlagsGoOverAFileAndAProtocolFlagOverItsSettings) {
  const OptionTable<AdaptationOptions>& table = adaptation_option_table();
  const json mlei_file = table.to_json(adaptation_options(Protocol::kMlei));
  const json paper_file = table.to_json(adaptation_options(Protocol::kPaper));
  const auto run = [](const json& file, const json& flags) {
    return configure_adaptation(layer_configuration(file, flags, adaptation_protocol_settings));
  };
  EXPECT_EQ(table.to_json(run(mlei_file, {{"protocol", "paper"}})), paper_file);
  EXPECT_EQ(table.to_json(run(paper_file, {{"protocol", "mlei"}})), mlei_file);
  EXPECT_EQ(table.to_json(run(paper_file, json::object())), paper_file);  // the file's protocol is kept
  const AdaptationOptions both = run(paper_file, {{"protocol", "mlei"}, {"cells", "intersection"}, {"seed", 5}});
  EXPECT_EQ(both.cells, CellSet::kIntersection);
  EXPECT_EQ(both.gait_evidence, GaitEvidence::kSimulated);
  EXPECT_EQ(both.seed, 5u);
  json partial = {{"replicates", 3}};
  EXPECT_EQ(run(partial, {{"iterations", 4}}).replicates, 3);
  EXPECT_EQ(run(partial, {{"replicates", 4}}).replicates, 4);
  EXPECT_EQ(run(nullptr, json::object()).replicates, 30);
}

TEST(AdaptationOptions, BadConfigurationsNameTheKey) {
  using test::expect_input_error;
  expect_input_error([] { configure_adaptation({{"replicate", 3}}); }, "unknown option 'replicate' (known: case,");
  expect_input_error([] { configure_adaptation({{"replicates", 2.5}}); }, "'replicates' has the wrong type (2.5");
  expect_input_error([] { configure_adaptation({{"seed", -1}}); }, "'seed' has the wrong type");
  expect_input_error([] { configure_adaptation({{"variants", {"mlei", 3}}}); }, "'variants' has the wrong type");
  expect_input_error([] { configure_adaptation({{"cells", "some"}}); }, "'cells': unknown cell set 'some'");
  expect_input_error([] { configure_adaptation({{"case", "G"}}); }, "'case':");
  expect_input_error([] { configure_adaptation({{"protocol", "ours"}}); }, "unknown protocol 'ours'");
  expect_input_error(
      [] {
        configure_adaptation({{"bo", {{"kernal", "se"}}}});
      },
      "'bo': BO options: unknown option 'kernal'");
  expect_input_error(
      [] {
        configure_adaptation({{"maps", {{"emitters", "cma-xx"}}}});
      },
      "'maps': prior map options: 'emitters'");
  expect_input_error([] { configure_adaptation(json::array()); }, "must be a JSON object");
  expect_input_error([] { layer_configuration(json::array(), json::object(), adaptation_protocol_settings); },
                     "expected a JSON object");
  // A protocol's settings must name options: a typo there is caught.
  expect_input_error(
      [] {
        protocol_settings(Protocol::kMlei, {{"cells", "own"}}, {{"cell", "intersection"}});
      },
      "'cell' is not an option");
}

// The reality gap's options: every field round-trips, a list of realities is expanded as on the
// command line, and bad values are refused by name.
TEST(RealityGapOptions, EveryFieldRoundTripsAndRealityListsExpand) {
  const OptionTable<RealityGapOptions>& table = reality_gap_option_table();
  RealityGapOptions o =
      configure_reality_gap({{"realities", {"default", "random:2..4"}},
                             {"variants", {"ei-intact", "mlei"}},
                             {"replicates", 4},
                             {"iterations", 6},
                             {"maps_per_replicate", 2},
                             {"test_iterations", {3, 6}},
                             {"seed", 8},
                             {"gap_gaits", 50},
                             {"policy_spread_scale", 0.5},
                             {"reward_unit", "absolute"},
                             {"gap_stds", {0, 1}},
                             {"gap_weights", {2, 1}},
                             {"gap_shrinkage", true},
                             {"group_pooling", "mean"},
                             {"likelihood_weight", 0.5},
                             {"prior_scale_std", 0.2},
                             {"prior_offset_std", 0.3},
                             {"signal_std", 0.5},
                             {"threads", 1},
                             {"maps", {{"maps_per_situation", 4}, {"evaluations", 100}, {"seed", 2}}}});
  EXPECT_EQ(o.realities, (std::vector<std::string>{"default", "random:2", "random:3", "random:4"}));
  EXPECT_EQ(o.gap.stds, (std::vector<double>{0, 1}));
  EXPECT_EQ(o.group_pooling, acquisition::GroupPooling::kMean);
  EXPECT_EQ(o.prior_maps.evaluations, 100u);
  const json written = table.to_json(o);
  EXPECT_EQ(table.to_json(table.from_json(written, RealityGapOptions{})), written);
  const json defaults = table.to_json(RealityGapOptions{});
  for (const std::string& key : table.keys()) EXPECT_NE(written[key], defaults[key]) << key;
  o.work_dir = "sessions";  // set by the command, not an option of the run
  o.validate();
  using test::expect_input_error;
  expect_input_error([] { configure_reality_gap({{"realites", {"default"}}}); }, "unknown option 'realites'");
  expect_input_error([] { configure_reality_gap({{"realities", {"random:x"}}}); }, "'realities':");
  expect_input_error([] { configure_reality_gap({{"reward_unit", "metres"}}); }, "'reward_unit':");
  expect_input_error([] { configure_reality_gap({{"gap_gaits", -2}}); }, "'gap_gaits' has the wrong type");
}

// A flag's text read by its option's kind, and refused naming the flag.
TEST(OptionTable, FlagTextIsReadByKind) {
  EXPECT_EQ(option_value_from_text(OptionKind::kBool, "true", "--x"), true);
  EXPECT_EQ(option_value_from_text(OptionKind::kBool, "0", "--x"), false);
  EXPECT_EQ(option_value_from_text(OptionKind::kInt, "-3", "--x"), -3);
  EXPECT_EQ(option_value_from_text(OptionKind::kUnsigned, "7", "--x"), 7u);
  EXPECT_EQ(option_value_from_text(OptionKind::kNumber, "0.25", "--x"), 0.25);
  EXPECT_EQ(option_value_from_text(OptionKind::kText, "a,b", "--x"), "a,b");
  EXPECT_EQ(option_value_from_text(OptionKind::kInts, "5,10", "--x"), json({5, 10}));
  EXPECT_EQ(option_value_from_text(OptionKind::kNumbers, "0,0.5", "--x"), json({0.0, 0.5}));
  EXPECT_EQ(option_value_from_text(OptionKind::kTexts, "a,b", "--x"), json({"a", "b"}));
  EXPECT_EQ(option_value_from_text(OptionKind::kTexts, "", "--x"), json::array());
  using test::expect_input_error;
  expect_input_error([] { option_value_from_text(OptionKind::kBool, "maybe", "--fit"); },
                     "--fit: 'maybe' is not true or false");
  expect_input_error([] { option_value_from_text(OptionKind::kInt, "2.5", "--n"); }, "--n: '2.5' is not an integer");
  expect_input_error([] { option_value_from_text(OptionKind::kUnsigned, "-1", "--seed"); }, "--seed: '-1' is negative");
  expect_input_error([] { option_value_from_text(OptionKind::kNumber, "1e999", "--s"); },
                     "--s: '1e999' is not a number");
  expect_input_error([] { option_value_from_text(OptionKind::kNumbers, "1,x", "--g"); }, "--g: 'x' is not a number");
  // Paths into nested options.
  json o = json::object();
  set_option_at(o, "bo.kernel", "se");
  set_option_at(o, "seed", 3);
  EXPECT_EQ(o, json({{"bo", {{"kernel", "se"}}}, {"seed", 3}}));
  EXPECT_EQ(option_at(o, "bo.kernel"), "se");
  EXPECT_TRUE(option_at(o, "bo.noise").is_null());
  EXPECT_TRUE(option_at(o, "seed.x").is_null());
}

}  // namespace
}  // namespace mlei::experiments
