// Variation operators: values stay on the grid and in bounds; the per-gene rate is right.
#include <gtest/gtest.h>

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/qd/variation.hpp"

using namespace mlei;
using namespace mlei::qd;

TEST(Variation, GridValuesAreTheTwentyOneSferesValues) {
  EXPECT_EQ(grid_value(0, 20), 0.0);
  EXPECT_EQ(grid_value(20, 20), 1.0);
  EXPECT_DOUBLE_EQ(grid_value(7, 20), 0.35);
  EXPECT_TRUE(on_grid(0.35, 20));
  EXPECT_TRUE(on_grid(grid_value(13, 20), 20));
  EXPECT_FALSE(on_grid(0.351, 20));
  EXPECT_FALSE(on_grid(1.05, 20));
  EXPECT_FALSE(on_grid(NAN, 20));
}

TEST(Variation, RandomGridGenomesUseEveryValueUniformly) {
  VariationOptions o;
  Rng rng(1);
  std::vector<int> count(21, 0);
  const int n = 21000;
  for (int i = 0; i < n / 10; ++i) {
    Vector g = random_genome(10, o, rng);
    for (double v : g) {
      ASSERT_TRUE(on_grid(v, 20)) << v;
      ++count[std::lround(v * 20)];
    }
  }
  // Each value expects 1000 draws (sd ~ 31); 5 sd bounds.
  for (int k = 0; k <= 20; ++k) EXPECT_NEAR(count[k], 1000, 160) << "value " << k;
}

TEST(Variation, GridMutationStaysOnTheGridWithTheRightRate) {
  VariationOptions o;  // rate 5 %, 21 values
  Rng rng(2);
  Vector parent = Vector::Constant(50, 0.5);
  long changed = 0, genes = 0;
  for (int i = 0; i < 4000; ++i) {
    Vector c = mutate(parent, o, rng);
    for (int j = 0; j < c.size(); ++j) {
      ASSERT_TRUE(on_grid(c[j], 20));
      changed += c[j] != parent[j];
      ++genes;
    }
  }
  // A mutated gene is redrawn among all 21 values: it changes with probability 0.05 * 20 / 21.
  double expected = 0.05 * 20.0 / 21.0;
  double rate = double(changed) / double(genes);
  EXPECT_NEAR(rate, expected, 0.004) << rate;  // sd of the estimate ~ 0.0007
}

TEST(Variation, RateZeroAndOne) {
  VariationOptions o;
  Rng rng(3);
  Vector parent = Vector::Constant(30, 0.25);
  o.rate = 0;
  EXPECT_EQ(mutate(parent, o, rng), parent);
  o.rate = 1;
  Vector c = mutate(parent, o, rng);
  int same = 0;
  for (double v : c) same += v == 0.25;
  EXPECT_LT(same, 10);  // each gene stays with probability 1/21
}

TEST(Variation, PolynomialMutationStaysInBoundsAndIsLocal) {
  VariationOptions o;
  o.kind = MutationKind::kPolynomial;
  o.rate = 1;
  o.eta = 20;
  Rng rng(4);
  for (double start : {0.0, 0.01, 0.5, 0.99, 1.0}) {
    Vector parent = Vector::Constant(1000, start);
    Vector c = mutate(parent, o, rng);
    EXPECT_TRUE((c.array() >= 0).all() && (c.array() <= 1).all()) << start;
    // With eta = 20 steps are small: the mean absolute step is well under 0.1.
    EXPECT_LT((c - parent).cwiseAbs().mean(), 0.1) << start;
  }
  // From the middle, the step distribution is symmetric.
  Vector mid = Vector::Constant(20000, 0.5);
  Vector c = mutate(mid, o, rng);
  EXPECT_NEAR((c - mid).mean(), 0.0, 0.003);
  EXPECT_GT((c - mid).cwiseAbs().mean(), 0.005);
}

TEST(Variation, PolynomialRateIsPerGene) {
  VariationOptions o;
  o.kind = MutationKind::kPolynomial;
  Rng rng(5);
  Vector parent = Vector::Constant(100000, 0.5);
  Vector c = mutate(parent, o, rng);
  double changed = double((c.array() != parent.array()).count()) / double(parent.size());
  EXPECT_NEAR(changed, 0.05, 0.005);
}

TEST(Variation, OptionsAreValidated) {
  VariationOptions o;
  o.rate = 1.5;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.grid_steps = 0;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.eta = -1;
  EXPECT_THROW(o.validate(), InputError);
}
