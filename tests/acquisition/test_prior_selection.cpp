#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
  // The mean: a group of priors that hold the same data counts it once.
  EXPECT_EQ(pool_log_likelihoods(ll, {0, 1, 0, 2, 1}, GroupPooling::kMean),
            (std::vector<double>{-0.75, -0.875, -0.75, -4.0, -0.875}));
  EXPECT_EQ(parse_group_pooling("mean"), GroupPooling::kMean);
  EXPECT_EQ(to_string(parse_group_pooling("sum")), "sum");
  EXPECT_THROW(parse_group_pooling("product"), InputError);
}

// Posterior sampling: a group drawn with probability proportional to the mean likelihood of its
// priors (a uniform prior over the groups), returned whole with its priors' weights.
TEST(PriorSelection, SampleDrawsAGroupInProportionToItsLikelihood) {
  Rng rng(7);
  const int draws = 4000;
  auto share = [&](const std::vector<double>& ll, const std::vector<int>& groups, int prior) {
    int hits = 0;
    for (int i = 0; i < draws; ++i) {
      const PriorChoice c = choose_priors(PriorSelection::kSample, ll, 0, rng, groups);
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

  const PriorChoice c = choose_priors(PriorSelection::kSample, {-1, -1, -9, -9}, 0, rng, {0, 0, 1, 1});
  EXPECT_EQ(c.log_weights.size(), c.priors.size());
  EXPECT_EQ(c.priors.size(), 2u);
  for (std::size_t k = 0; k < c.priors.size(); ++k)
    EXPECT_EQ(c.log_weights[k], (std::vector<double>{-1, -1, -9, -9})[static_cast<std::size_t>(c.priors[k])]);
  Rng a(3), b(3);  // deterministic for a seed
  for (int i = 0; i < 20; ++i)
    EXPECT_EQ(choose_priors(PriorSelection::kSample, {0, -0.5, -1}, 0, a).priors,
              choose_priors(PriorSelection::kSample, {0, -0.5, -1}, 0, b).priors);
  EXPECT_THROW(choose_priors(PriorSelection::kSample, {0, NAN}, 0, rng), InputError);
  EXPECT_THROW(choose_priors(PriorSelection::kSample, {0, 0}, 0, rng, {0}), InputError);
  EXPECT_EQ(parse_prior_selection(to_string(PriorSelection::kSample)), PriorSelection::kSample);
}
