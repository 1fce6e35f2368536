// The BO test functions against the literature (Surjanovic & Bingham's Virtual Library of
// Simulation Experiments): the global minimum at every published minimiser, values worked by hand
// at other points, no random point of the domain below the minimum, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "mlei/core/error.hpp"
#include "mlei/tasks/test_functions.hpp"

using namespace mlei;
using namespace mlei::tasks;

TEST(TestFunctions, TheSuiteHasTheIssuesFunctionsWithTheirDimensions) {
  const std::vector<std::pair<std::string, int>> expected = {
      {"branin", 2},  {"six-hump-camel", 2},    {"goldstein-price", 2}, {"hartmann3", 3}, {"hartmann6", 6},
      {"ackley5", 5}, {"ackley5-offcentre", 5}, {"rosenbrock4", 4},     {"ackley10", 10}, {"ackley10-offcentre", 10},
      {"levy10", 10}, {"rosenbrock10", 10}};
  ASSERT_EQ(test_functions().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(test_functions()[i].name(), expected[i].first);
    EXPECT_EQ(test_functions()[i].dim(), expected[i].second) << expected[i].first;
    EXPECT_GT(test_functions()[i].noise_std(), 0) << expected[i].first;
  }
}

TEST(TestFunctions, EveryPublishedMinimiserIsInTheDomainAndGivesTheMinimum) {
  for (const TestFunction& f : test_functions())
    for (const Vector& x : f.minimizers()) {
      EXPECT_TRUE(f.domain().contains(x)) << f.name();
      EXPECT_NEAR(f(x), f.minimum(), 1e-9) << f.name();
    }
  EXPECT_NEAR(test_function("branin").minimum(), 0.397887, 1e-6);
  EXPECT_NEAR(test_function("six-hump-camel").minimum(), -1.0316, 1e-4);
  EXPECT_EQ(test_function("goldstein-price").minimum(), 3.0);
  EXPECT_NEAR(test_function("hartmann3").minimum(), -3.86278, 1e-5);
  EXPECT_NEAR(test_function("hartmann6").minimum(), -3.32237, 1e-5);
  EXPECT_EQ(test_function("branin").minimizers().size(), 3u);
  EXPECT_EQ(test_function("six-hump-camel").minimizers().size(), 2u);
}

TEST(TestFunctions, ValuesWorkedByHand) {
  // Branin at 0: (0 - 6)^2 + 10 (1 - 1/(8 pi)) + 10.
  EXPECT_NEAR(test_function("branin")(Vector{{0, 0}}), 56 - 10 / (8 * std::numbers::pi), 1e-12);
  // Six-Hump Camel at (1, 1): (4 - 2.1 + 1/3) + 1 + 0.
  EXPECT_NEAR(test_function("six-hump-camel")(Vector{{1, 1}}), 4 - 2.1 + 1.0 / 3 + 1, 1e-12);
  // Goldstein-Price at 0: (1 + 19) (30 + 0).
  EXPECT_NEAR(test_function("goldstein-price")(Vector{{0, 0}}), 600, 1e-12);
  // Ackley at (1, ..., 1): -20 e^-0.2 - e^1 + 20 + e.
  EXPECT_NEAR(test_function("ackley5")(Vector::Ones(5)), 20 * (1 - std::exp(-0.2)), 1e-12);
  // Rosenbrock at 0: d - 1 terms of (0 - 1)^2.
  EXPECT_NEAR(test_function("rosenbrock4")(Vector::Zero(4)), 3, 1e-12);
  EXPECT_NEAR(test_function("rosenbrock10")(Vector::Zero(10)), 9, 1e-12);
  // Levy at x_i = -3 (w_i = 0): sin^2(0) + 9 (w-1)^2 (1 + 10 sin^2(1)) + (w-1)^2 (1 + sin^2(0)).
  EXPECT_NEAR(test_function("levy10")(Vector::Constant(10, -3)), 9 * (1 + 10 * std::pow(std::sin(1.0), 2)) + 1, 1e-12);
  // Hartmann at the far corner: the terms of the 4 centres, each tiny; only compare its sign.
  EXPECT_LT(test_function("hartmann6")(Vector::Ones(6)), 0);
}

TEST(TestFunctions, NoRandomPointOfTheDomainIsBelowTheMinimum) {
  std::mt19937_64 rng(7);
  for (const TestFunction& f : test_functions()) {
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 20000; ++i) {
      Vector unit(f.dim());
      for (int j = 0; j < f.dim(); ++j) unit[j] = u(rng);
      ASSERT_GE(f(f.domain().from_unit(unit)), f.minimum() - 1e-9) << f.name();
    }
  }
}

TEST(TestFunctions, TheOffCentreAckleyHasItsOptimumAwayFromTheCentre) {
  const TestFunction& f = test_function("ackley5-offcentre");
  const Vector centre = f.domain().from_unit(Vector::Constant(5, 0.5));
  EXPECT_GT(f(centre), 5.0);  // at 2.5 in every coordinate
  EXPECT_NEAR(f.domain().to_unit(f.minimizers()[0])[0], 1.0 / 3, 1e-12);
  const TestFunction& symmetric = test_function("ackley5");
  EXPECT_NEAR(symmetric.domain().to_unit(symmetric.minimizers()[0])[0], 0.5, 1e-12);
}

TEST(TestFunctions, BadInputIsRefusedNamingWhatIsWrong) {
  try {
    test_function("branin3");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown test function 'branin3'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("hartmann6"), std::string::npos);
  }
  EXPECT_THROW(test_function("branin")(Vector::Zero(3)), InputError);
  EXPECT_THROW(test_function("hartmann3")(Vector{{0.5, NAN, 0.5}}), InputError);
  std::set<std::string> names;
  for (const TestFunction& f : test_functions()) EXPECT_TRUE(names.insert(f.name()).second) << f.name();
}
