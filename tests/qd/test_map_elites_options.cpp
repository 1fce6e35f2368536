// MAP-Elites' option table (qd/map_elites_options.hpp): every field round-trips, the two defaults
// that depend on other options follow them in any key order, and bad values are refused by key.
#include <gtest/gtest.h>

#include <limits>

#include "mlei/core/error.hpp"
#include "mlei/qd/emitter.hpp"
#include "mlei/qd/map_elites_options.hpp"

using namespace mlei;
using nlohmann::json;

TEST(MapElitesOptions, EveryFieldRoundTripsAndDiffersFromItsDefault) {
  const auto& table = qd::map_elites_option_table();
  const json changed{{"initial", 0},
                     {"batch", 300},
                     {"emitters", "iso-line:2"},
                     {"archive_learning_rate", 0.5},
                     {"threshold_min", -3.5},
                     {"mutation", "polynomial"},
                     {"mutation_rate", 0.1},
                     {"grid_steps", 10},
                     {"eta", 20.0}};
  const qd::MapElitesOptions o = qd::configure_map_elites(changed, 0.0);
  EXPECT_EQ(o.initial, 0u);
  EXPECT_EQ(o.batch, 300u);
  EXPECT_EQ(o.emitters, qd::parse_emitters("iso-line:2"));
  EXPECT_EQ(o.archive_learning_rate, 0.5);
  EXPECT_EQ(o.threshold_min, -3.5);
  EXPECT_EQ(o.variation.kind, qd::MutationKind::kPolynomial);
  EXPECT_EQ(o.variation.rate, 0.1);
  EXPECT_EQ(o.variation.grid_steps, 10);
  EXPECT_EQ(o.variation.eta, 20.0);
  const json written = table.to_json(o), defaults = table.to_json(qd::MapElitesOptions{});
  EXPECT_EQ(written.size(), table.keys().size());
  for (const std::string& key : table.keys()) EXPECT_NE(written[key], defaults[key]) << key;
  // What the table writes reads back to the same options (the emitters as their JSON array).
  EXPECT_EQ(qd::configure_map_elites(written, 0.0), o);
}

TEST(MapElitesOptions, TheLearningRateFollowsTheEmittersAndTheThresholdTheTask) {
  const qd::MapElitesOptions paper = qd::configure_map_elites(json::object(), -2.0);
  EXPECT_EQ(paper.emitters, qd::MapElitesOptions{}.emitters);
  EXPECT_EQ(paper.archive_learning_rate, 1.0);
  EXPECT_EQ(paper.threshold_min, -2.0);  // the task's QD offset
  // "archive_learning_rate" sorts before "emitters" in a JSON object: the given one still wins.
  EXPECT_EQ(qd::configure_map_elites(json{{"emitters", "cma-mae:3"}}, 0.0).archive_learning_rate, 0.01);
  EXPECT_EQ(qd::configure_map_elites(json{{"emitters", "cma-mae:3"}, {"archive_learning_rate", 0.2}}, 0.0)
                .archive_learning_rate,
            0.2);
  EXPECT_EQ(qd::configure_map_elites(json{{"threshold_min", 4.0}}, -2.0).threshold_min, 4.0);
}

TEST(MapElitesOptions, BadValuesAreRefusedNamingTheKey) {
  auto message = [](const json& config) {
    try {
      qd::configure_map_elites(config, 0.0);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"emiters", "mutation"}}).find("unknown option 'emiters'"), std::string::npos);
  EXPECT_NE(message({{"emitters", "cma"}}).find("'emitters'"), std::string::npos);
  EXPECT_NE(message({{"mutation", "gaussian"}}).find("'mutation'"), std::string::npos);
  EXPECT_NE(message({{"batch", -1}}).find("'batch' has the wrong type"), std::string::npos);
  EXPECT_NE(message({{"batch", 0}}).find("'batch' must be >= 1 (got 0)"), std::string::npos);
  EXPECT_NE(message({{"mutation_rate", 2.0}}).find("'mutation_rate' must be in [0, 1] (got 2)"), std::string::npos);
  EXPECT_NE(message({{"archive_learning_rate", 0.0}}).find("'archive_learning_rate' must be in (0, 1]"),
            std::string::npos);
  // The same ranges for options made in code (validate checks them through the table).
  qd::MapElitesOptions bad;
  bad.variation.eta = 0;
  EXPECT_THROW(bad.validate(), InputError);
  bad = {};
  bad.threshold_min = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(bad.validate(), InputError);
  EXPECT_NE(message({{"emitters", "cma-me:15"}, {"batch", 10}}).find("15 emitters"), std::string::npos);
}
