// core/option_table.hpp on a table written here: ranges refused by key at read time and for values
// made in code, their text, the range in the description, and a range on a key that does not exist.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/core/option_table.hpp"

using namespace mlei;

namespace {

struct RunOptions {
  int replicates = 3;
  double rate = 0.5;
  std::vector<double> stds{0.0, 1.0};
  std::string name = "a";
};

const OptionTable<RunOptions>& table() {
  static const OptionTable<RunOptions> t(
      "run options",
      with_ranges<RunOptions>({plain_option<RunOptions, int>(
                                   "replicates", "replicates", [](RunOptions & r) -> auto& { return r.replicates; }),
                               plain_option<RunOptions, double>(
                                   "rate", "a rate", [](RunOptions & r) -> auto& { return r.rate; }),
                               plain_option<RunOptions, std::vector<double>>(
                                   "stds", "stds", [](RunOptions & r) -> auto& { return r.stds; }),
                               plain_option<RunOptions, std::string>(
                                   "name", "a name", [](RunOptions & r) -> auto& { return r.name; })},
                              {{"replicates", OptionRange::at_least(1)},
                               {"rate", OptionRange::above_up_to(0, 1)},
                               {"stds", OptionRange::at_least(0)}}));
  return t;
}

std::string error_of(const nlohmann::json& config) {
  try {
    table().from_json(config, RunOptions{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(OptionRange, ContainsAndText) {
  EXPECT_TRUE(OptionRange::at_least(0).contains(0));
  EXPECT_FALSE(OptionRange::above(0).contains(0));
  EXPECT_TRUE(OptionRange::above_up_to(0, 1).contains(1));
  EXPECT_FALSE(OptionRange::above_up_to(0, 1).contains(1.5));
  EXPECT_FALSE(OptionRange{}.contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(OptionRange::closed(0, 1).contains(std::nan("")));
  EXPECT_EQ(OptionRange::at_least(1).text(), ">= 1");
  EXPECT_EQ(OptionRange::above(0).text(), "> 0");
  EXPECT_EQ(OptionRange::closed(0, 1).text(), "in [0, 1]");
  EXPECT_EQ(OptionRange::above_up_to(0, 0.5).text(), "in (0, 0.5]");
  EXPECT_EQ(OptionRange{}.text(), "finite");
}

TEST(OptionTable, RangesAreRefusedByKeyWhenReadAndWhenMadeInCode) {
  EXPECT_EQ(error_of({{"replicates", 0}}), "run options: 'replicates' must be >= 1 (got 0)");
  EXPECT_EQ(error_of({{"rate", 0.0}}), "run options: 'rate' must be in (0, 1] (got 0)");
  EXPECT_EQ(error_of({{"stds", {0.5, -1}}}), "run options: 'stds' must be >= 0 (got -1)");
  EXPECT_EQ(error_of({{"replicates", 2}, {"rate", 1.0}, {"stds", {0, 3}}, {"name", "b"}}), "no error");
  RunOptions r;
  EXPECT_NO_THROW(table().check_ranges(r));
  r.rate = std::numeric_limits<double>::quiet_NaN();  // NaN is in no range
  EXPECT_THROW(table().check_ranges(r), InputError);
  r = RunOptions{};
  r.stds = {1, -0.5};
  EXPECT_THROW(table().check_ranges(r), InputError);
  // The description carries the range; an option without one has none.
  const std::vector<OptionInfo> d = table().describe();
  ASSERT_TRUE(d[1].range.has_value());
  EXPECT_EQ(d[1].range->text(), "in (0, 1]");
  EXPECT_FALSE(d[3].range.has_value());
  // A range for a key the table does not have is a programming error.
  EXPECT_THROW(with_ranges<RunOptions>({}, {{"nope", OptionRange{}}}), std::logic_error);
}
