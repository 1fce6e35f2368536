#include <gtest/gtest.h>
#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/stats/statistics.hpp"

using namespace mlei;
using namespace mlei::stats;

// Reference p-values from SciPy 1.10: scipy.stats.mannwhitneyu(x, y, alternative="two-sided").
TEST(MannWhitney, ExactSmallSamples) {
  std::vector<double> a{0.12, 0.5, 0.33, 0.9, 1.2, 0.05, 0.7}, b{1.5, 0.8, 2.1, 1.1, 0.95, 1.7};
  MannWhitneyResult r = mann_whitney_u(a, b);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.u, 4.0);
  EXPECT_NEAR(r.p_value, 0.013986013986013986, 1e-12);
}

TEST(MannWhitney, NormalApproximationWithTies) {
  std::vector<double> x{2.0,  -2.6, 0.4, -0.6, -0.5, -0.2, -2.0, -0.2, -0.9, 3.3, 0.2, -0.4, -0.3, -0.7, -1.1,
                        -0.4, 0.5,  -0.2, 1.0, -0.2, 0.0,  1.5,  0.5,  -0.5, -0.2, 0.5, 1.9, -0.3, -0.2, 1.0};
  std::vector<double> y{-0.4, 0.2, 1.4, 1.1, 0.6, 1.2, -2.3, 1.5, -0.5, -1.2, 0.8, 1.2, 0.1, -0.6, 0.5,
                        0.4,  1.9, 1.2, 0.7, 1.6, 0.3, -0.4, 1.1, 1.1,  0.3,  -0.3, 0.7, -2.0, 1.2, 1.0};
  MannWhitneyResult r = mann_whitney_u(x, y);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.u, 322.5);
  EXPECT_NEAR(r.p_value, 0.06011517374915486, 1e-12);
  std::vector<double> x2{1, 2, 2, 3, 3, 3, 4, 5, 6, 7, 8, 9}, y2{3, 4, 4, 5, 6, 6, 7, 8, 9, 10, 11, 12, 13};
  MannWhitneyResult r2 = mann_whitney_u(x2, y2);
  EXPECT_EQ(r2.u, 34.5);
  EXPECT_NEAR(r2.p_value, 0.018808447352436995, 1e-12);
}

TEST(MannWhitney, IdenticalSamplesAndBadInput) {
  EXPECT_EQ(mann_whitney_u({1, 1, 1}, {1, 1}).p_value, 1.0);
  EXPECT_THROW(mann_whitney_u({}, {1.0}), InputError);
  EXPECT_THROW(mann_whitney_u({NAN}, {1.0}), InputError);
}

TEST(Quantile, LinearInterpolationLikeNumpy) {
  std::vector<double> s{4, 1, 3, 2};
  EXPECT_EQ(quantile(s, 0.0), 1);
  EXPECT_EQ(quantile(s, 1.0), 4);
  EXPECT_DOUBLE_EQ(quantile(s, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(s, 0.25), 1.75);  // numpy.quantile([1,2,3,4], 0.25)
  EXPECT_THROW(quantile({}, 0.5), InputError);
  EXPECT_THROW(quantile(s, 1.5), InputError);
}

TEST(Ranks, TiesShareTheirMeanRank) {
  const std::vector<double> r = mid_ranks({3.0, 1.0, 2.0, 1.0, 5.0});
  EXPECT_EQ(r, (std::vector<double>{4, 1.5, 3, 1.5, 5}));
  EXPECT_THROW(mid_ranks({1.0, NAN}), InputError);
}

TEST(Spearman, ClosedFormsWithAndWithoutTies) {
  // No ties: rho = 1 - 6 sum d^2 / (n (n^2 - 1)) = 1 - 6 * 4 / 120.
  EXPECT_DOUBLE_EQ(spearman_rho({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8);
  // Ties: Pearson of the ranks (1, 2.5, 2.5, 4) and (1, 3, 2, 4) = 4.5 / sqrt(4.5 * 5).
  EXPECT_NEAR(spearman_rho({1, 2, 2, 3}, {1, 3, 2, 4}), 4.5 / std::sqrt(22.5), 1e-15);
  // Only the order matters.
  const std::vector<double> x{0.3, -1.0, 2.5, 0.7, 9.0};
  std::vector<double> expx, neg;
  for (double v : x) expx.push_back(std::exp(v)), neg.push_back(-v);
  EXPECT_DOUBLE_EQ(spearman_rho(x, expx), 1.0);
  EXPECT_DOUBLE_EQ(spearman_rho(x, neg), -1.0);
}

TEST(Spearman, BadInput) {
  EXPECT_THROW(spearman_rho({1, 2, 3}, {1, 2}), InputError);
  EXPECT_THROW(spearman_rho({1}, {1}), InputError);
  EXPECT_THROW(spearman_rho({1, 1, 1}, {1, 2, 3}), InputError);
  EXPECT_THROW(spearman_rho({1, NAN}, {1, 2}), InputError);
}
