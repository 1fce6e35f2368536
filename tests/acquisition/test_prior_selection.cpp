#include <gtest/gtest.h>

#include "mlei/acquisition/prior_selection.hpp"
#include "mlei/core/error.hpp"

using namespace mlei;
using namespace mlei::acquisition;

// The rules themselves are tested in tests/selection.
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
