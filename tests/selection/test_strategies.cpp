// The built-in prior-selection rules' choices of priors, their options and the registry's errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "expect_input_error.hpp"
#include "mlei/core/error.hpp"
#include "mlei/selection/registry.hpp"

using namespace mlei;
using namespace mlei::selection;
using acquisition::PriorChoice;
using mlei::test::expect_input_error;

namespace {

// What the rule `name` searches at these log weights (only the groups matter to the choice).
PriorChoice choice_of(const std::string& name, const std::vector<double>& log_weights, Rng& rng,
                      const std::vector<int>& groups = {}, const Params& options = Params::object()) {
  const std::unique_ptr<Strategy> s = make_strategy(name, options);
  const auto* c = dynamic_cast<const ChoiceStrategy*>(s.get());
  EXPECT_NE(c, nullptr) << name << " chooses priors";
  const std::vector<int> none;
  Problem problem;
  problem.num_priors = static_cast<int>(log_weights.size());
  problem.likelihood_groups = &groups;
  problem.policy_groups = &none;
  return c->choose(problem, log_weights, rng);
}

}  // namespace

TEST(Selection, MleiWeighsEveryPriorByItsLikelihood) {
  Rng rng(1);
  const PriorChoice c = choice_of("mlei", {-3, -1, -2}, rng);
  EXPECT_EQ(c.priors, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c.log_weights, (std::vector<double>{-3, -1, -2}));
  EXPECT_EQ(every_prior({-3, -1, -2}).log_weights, c.log_weights);
}

TEST(Selection, FixedAndRandom) {
  Rng rng(1);
  const PriorChoice f = choice_of("fixed", {-3, -1, -2}, rng, {}, {{"fixed_prior", 2}});
  EXPECT_EQ(f.priors, std::vector<int>{2});
  EXPECT_EQ(f.log_weights, std::vector<double>{0.0});
  std::set<int> seen;
  for (int i = 0; i < 200; ++i) seen.insert(choice_of("random", {0, 0, 0, 0}, rng).priors[0]);
  EXPECT_EQ(seen.size(), 4u);
  // The fixed prior must be one of the priors.
  const acquisition::AcquisitionSpec ei;
  expect_input_error([&] { make_strategy("fixed", {{"fixed_prior", 2}})->check(2, ei, true); }, "fixed prior 2");
  EXPECT_NO_THROW(make_strategy("fixed", {{"fixed_prior", 1}})->check(2, ei, true));
}

// Posterior sampling: a group drawn with probability proportional to the mean likelihood of its
// priors (a uniform prior over the groups), returned whole with its priors' weights.
TEST(Selection, SampleDrawsAGroupInProportionToItsLikelihood) {
  Rng rng(7);
  const int draws = 4000;
  auto share = [&](const std::vector<double>& ll, const std::vector<int>& groups, int prior) {
    int hits = 0;
    for (int i = 0; i < draws; ++i) {
      const PriorChoice c = choice_of("sample", ll, rng, groups);
      hits += std::find(c.priors.begin(), c.priors.end(), prior) != c.priors.end();
    }
    return static_cast<double>(hits) / draws;
  };
  // Pooled weights (0, 0 | log 3, log 3): group 1 with probability 3/4 (binomial sd 0.007).
  EXPECT_NEAR(share({0, 0, std::log(3.0), std::log(3.0)}, {0, 0, 1, 1}, 2), 0.75, 0.03);
  // Group means: (1 + 3) / 2 = 2 against 2: even.
  EXPECT_NEAR(share({0, std::log(3.0), std::log(2.0)}, {0, 0, 1}, 2), 0.5, 0.03);
  // No groups: each prior alone, in proportion to its own likelihood (1 : 2 : 1).
  EXPECT_NEAR(share({0, std::log(2.0), 0}, {}, 1), 0.5, 0.03);
  // Likelihoods far below the smallest double still compare; all impossible: even.
  EXPECT_NEAR(share({-800, -1000}, {}, 0), 1.0, 1e-12);
  const double none = -std::numeric_limits<double>::infinity();
  EXPECT_NEAR(share({none, none}, {}, 0), 0.5, 0.03);

  const PriorChoice c = choice_of("sample", {-1, -1, -9, -9}, rng, {0, 0, 1, 1});
  EXPECT_EQ(c.log_weights.size(), c.priors.size());
  EXPECT_EQ(c.priors.size(), 2u);
  for (std::size_t k = 0; k < c.priors.size(); ++k)
    EXPECT_EQ(c.log_weights[k], (std::vector<double>{-1, -1, -9, -9})[static_cast<std::size_t>(c.priors[k])]);
  Rng a(3), b(3);  // deterministic for a seed
  for (int i = 0; i < 20; ++i)
    EXPECT_EQ(choice_of("sample", {0, -0.5, -1}, a).priors, choice_of("sample", {0, -0.5, -1}, b).priors);
  EXPECT_THROW(choice_of("sample", {0, NAN}, rng), InputError);
  EXPECT_THROW(choice_of("sample", {0, 0}, rng, {0}), InputError);
}

TEST(Selection, RulesThatNeedEiOrCandidatesSaySo) {
  acquisition::AcquisitionSpec ucb;
  ucb.kind = acquisition::AcquisitionKind::kUcb;
  for (const char* name : {"mlei", "average", "combine"})
    EXPECT_THROW(make_strategy(name, {})->check(3, ucb, true), InputError) << name;
  for (const char* name : {"fixed", "random", "sample"}) EXPECT_NO_THROW(make_strategy(name, {})->check(3, ucb, true));
  expect_input_error([&] { make_strategy("combine", {})->check(3, {}, false); }, "no per-prior gap");
  for (const char* name : {"average", "combine"}) EXPECT_TRUE(make_strategy(name, {})->needs_candidates()) << name;
  for (const char* name : {"mlei", "fixed", "random", "sample"})
    EXPECT_FALSE(make_strategy(name, {})->needs_candidates());
}

TEST(Selection, RegistryListsTheBuiltInRulesAndRefusesBadNamesAndOptions) {
  std::vector<std::string> names;
  for (const StrategyInfo& r : strategies()) names.push_back(r.name);
  for (const char* name : {"mlei", "fixed", "random", "average", "combine", "sample"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  for (const StrategyInfo& r : strategies()) EXPECT_EQ(make_strategy(r.name, {})->name(), r.name);
  // An unknown rule lists the known ones.
  expect_input_error([] { make_strategy("mixture", {}); }, "unknown prior selection 'mixture' (expected mlei, fixed");
  // Options: unknown keys, wrong types and bad values name themselves; other rules' keys are fine.
  expect_input_error([] { make_strategy("mlei", {{"temperature", 2}}); }, "'temperature'");
  expect_input_error([] { make_strategy("fixed", {{"fixed_prior", 1.5}}); }, "'fixed_prior' must be an integer");
  expect_input_error([] { make_strategy("mlei", {{"policy_mixture", 1}}); }, "'policy_mixture' must be true or false");
  expect_input_error([] { make_strategy("combine", {{"combination_weight_std", -1}}); }, "combination_weight_std");
  expect_input_error([] { make_strategy("combine", {{"combination_offset_std", NAN}}); }, "combination_offset_std");
  EXPECT_NO_THROW(make_strategy("mlei", {{"fixed_prior", 3}, {"combination_weight_std", 1}}));
  EXPECT_NO_THROW(make_strategy("combine", {{"combination_weight_std", 2}}));  // an integer is a number
  expect_input_error([] { make_strategy("mlei", nlohmann::json::array()); }, "JSON object");
  EXPECT_EQ(option_value({{"fixed_prior", 4}}, "fixed_prior"), 4);
  EXPECT_EQ(option_value({}, "combination_offset_std"), 0.5);
  // Names and option keys are taken once.
  expect_input_error(
      [] {
        register_strategy({"mlei", "again", {}, [](const Params&) { return make_strategy("mlei", {}); }});
      },
      "registered already");
  expect_input_error(
      [] {
        register_strategy(
            {"mlei-twin", "", {{"fixed_prior", 0, ""}}, [](const Params&) { return make_strategy("mlei", {}); }});
      },
      "'fixed_prior' of rule 'mlei-twin' is rule 'fixed''s");
  expect_input_error([] { register_strategy({"", "", {}, nullptr}); }, "a name and a factory");
}

TEST(Selection, FirstTrialNames) {
  EXPECT_EQ(parse_first_trial("mean"), FirstTrial::kMean);
  EXPECT_EQ(to_string(parse_first_trial("best")), "best");
  EXPECT_THROW(parse_first_trial("median"), InputError);
}
