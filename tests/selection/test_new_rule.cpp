// A new prior-selection rule is one class and one register_strategy call: this rule, written here,
// runs through bo::Optimizer, its option goes through the BO options' JSON, and it makes the very
// trials of the built-in rule it mimics.
#include <gtest/gtest.h>

#include <memory>

#include "mlei/bo/optimizer.hpp"
#include "mlei/bo/options_json.hpp"
#include "mlei/core/error.hpp"
#include "mlei/selection/registry.hpp"

using namespace mlei;

namespace {

// EI under the prior `counted_from_end` places before the last one: fixed, counted backwards.
class FromEnd : public selection::ChoiceStrategy {
 public:
  explicit FromEnd(const selection::Params& p) : back_(p.at("counted_from_end").get<int>()) {}
  std::string name() const override { return "from-end"; }
  std::unique_ptr<selection::Strategy> clone() const override { return std::make_unique<FromEnd>(*this); }
  acquisition::PriorChoice choose(const selection::Problem& problem, const std::vector<double>&, Rng&) const override {
    return {{problem.num_priors - 1 - back_}, {0.0}};
  }

 private:
  int back_;
};

void register_from_end() {
  static const bool once = [] {
    selection::register_strategy({"from-end",
                                  "EI under a prior counted from the last",
                                  {{"counted_from_end", 0, "how many priors before the last"}},
                                  [](const selection::Params& p) { return std::make_unique<FromEnd>(p); }});
    return true;
  }();
  (void)once;
}

std::vector<prior::PriorPtr> bumps() {
  std::vector<prior::PriorPtr> priors;
  for (double c : {0.2, 0.5, 0.8})
    priors.push_back(std::make_shared<prior::FunctionPrior>(
        "bump", [c](const Vector& x) { return -(x.array() - c).square().sum(); }));
  return priors;
}

Matrix grid(int n) {
  Matrix X(2, n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) X.col(i * n + j) << i / (n - 1.0), j / (n - 1.0);
  return X;
}

double objective(const Vector& x) { return -(x.array() - 0.45).square().sum() + 0.1 * x[0]; }

}  // namespace

TEST(NewRule, RunsThroughTheOptimizerAsTheBuiltInRuleItMimics) {
  register_from_end();
  bo::Options mine;
  mine.seed = 5;
  mine.selection = "from-end";
  mine.selection_options["counted_from_end"] = 1;
  bo::Options fixed = mine;
  fixed.selection = "fixed";
  fixed.selection_options = {{"fixed_prior", 1}};
  for (bool finite : {true, false}) {
    auto run = [&](const bo::Options& o) {
      std::unique_ptr<bo::Optimizer> opt = finite ? std::make_unique<bo::Optimizer>(Box::unit(2), grid(15), bumps(), o)
                                                  : std::make_unique<bo::Optimizer>(Box::unit(2), bumps(), o);
      opt->run(objective, 7);
      return opt->trace();
    };
    const bo::Trace a = run(mine), b = run(fixed);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].x, b[i].x) << "trial " << i << (finite ? " on the grid" : " in the box");
      EXPECT_EQ(a[i].prior, b[i].prior);
      if (!a[i].random) {
        EXPECT_EQ(a[i].prior, 1);
      }
    }
  }
}

TEST(NewRule, ItsOptionsGoThroughTheJsonCodecAndAreChecked) {
  register_from_end();
  const nlohmann::json all = bo::options_to_json(bo::Options{});
  ASSERT_TRUE(all.contains("counted_from_end"));
  EXPECT_EQ(all.at("counted_from_end"), 0);
  const bo::Options o = bo::options_from_json({{"selection", "from-end"}, {"counted_from_end", 2}});
  EXPECT_EQ(o.selection, "from-end");
  EXPECT_EQ(o.selection_options.at("counted_from_end"), 2);
  EXPECT_EQ(bo::options_to_json(o).at("counted_from_end"), 2);
  EXPECT_THROW(bo::options_from_json({{"counted_from_end", "two"}}), InputError);
  bool listed = false;
  for (const auto& [key, help] : bo::option_help()) {
    listed |= key == "counted_from_end" && help == "how many priors before the last";
    if (key == "selection") {
      EXPECT_NE(help.find("from-end (EI under a prior counted from the last)"), std::string::npos);
    }
  }
  EXPECT_TRUE(listed);
}
