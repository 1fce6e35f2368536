#include <gtest/gtest.h>

#include <set>

#include "mlei/acquisition/prior_selection.hpp"
#include "mlei/core/error.hpp"

using namespace mlei;
using namespace mlei::acquisition;

TEST(PriorSelection, MleiWeighsEveryPriorByItsLikelihood) {
  Rng rng(1);
  PriorChoice c = choose_priors(PriorSelection::kMlei, {-3, -1, -2}, 0, rng);
  EXPECT_EQ(c.priors, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c.log_weights, (std::vector<double>{-3, -1, -2}));
  const PriorChoice a = choose_priors(PriorSelection::kAverage, {-3, -1, -2}, 0, rng);  // the same weights
  EXPECT_EQ(a.priors, c.priors);
  EXPECT_EQ(a.log_weights, c.log_weights);
  EXPECT_EQ(parse_prior_selection(to_string(PriorSelection::kAverage)), PriorSelection::kAverage);
  const PriorChoice m = choose_priors(PriorSelection::kCombine, {-3, -1, -2}, 0, rng);  // every prior is mixed
  EXPECT_EQ(m.priors, c.priors);
  EXPECT_EQ(parse_prior_selection(to_string(PriorSelection::kCombine)), PriorSelection::kCombine);
  EXPECT_THROW(parse_prior_selection("mixture"), InputError);
}

TEST(PriorSelection, FixedAndRandom) {
  Rng rng(1);
  PriorChoice f = choose_priors(PriorSelection::kFixed, {-3, -1, -2}, 2, rng);
  EXPECT_EQ(f.priors, std::vector<int>{2});
  EXPECT_EQ(f.log_weights, std::vector<double>{0.0});
  std::set<int> seen;
  for (int i = 0; i < 200; ++i) seen.insert(choose_priors(PriorSelection::kRandom, {0, 0, 0, 0}, 0, rng).priors[0]);
  EXPECT_EQ(seen.size(), 4u);
  EXPECT_THROW(choose_priors(PriorSelection::kFixed, {0, 0}, 2, rng), InputError);
  EXPECT_THROW(choose_priors(PriorSelection::kMlei, {}, 0, rng), InputError);
  EXPECT_THROW(parse_prior_selection("best"), InputError);
}

TEST(PriorSelection, PoolingSumsEachGroupsLogLikelihoods) {
  const std::vector<double> ll{-1.0, -2.0, -0.5, -4.0, 0.25};
  EXPECT_EQ(pool_log_likelihoods(ll, {}), ll);  // no groups: unchanged
  // groups {0, 1, 0, 2, 1}: 0 -> -1.5, 1 -> -1.75, 2 -> -4
  EXPECT_EQ(pool_log_likelihoods(ll, {0, 1, 0, 2, 1}), (std::vector<double>{-1.5, -1.75, -1.5, -4.0, -1.75}));
  // one group per prior: each keeps its own
  EXPECT_EQ(pool_log_likelihoods(ll, {4, 3, 2, 1, 0}), ll);
  EXPECT_THROW(pool_log_likelihoods(ll, {0, 1}), InputError);
}
