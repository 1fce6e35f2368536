#include <gtest/gtest.h>

#include <cmath>

#include "mlei/acquisition/expected_improvement.hpp"

using namespace mlei::acquisition;

// Reference values of log h(z), h(z) = phi(z) + z Phi(z), computed with mpmath at 50 digits.
struct LogHCase {
  double z, log_h;
};

TEST(ExpectedImprovement, LogHMatchesHighPrecisionValues) {
  const LogHCase cases[] = {
      {0, -0.91893853320467274178},      {1, 0.080026218849306940029},      {-1, -2.4851210257126413368},
      {-3, -7.8696860596030285171},      {-5, -16.744301162660990143},      {-10, -55.553122036122355927},
      {-20, -206.91783850942509785},     {-40, -808.29856835661996024},     {-100, -5010.1295788002497923},
      {-1000, -500014.73445209115845},   {-1e5, -5000000023.9447894634},    {5, 1.6094379231264313851},
      {30, 3.4011973816621553754},
  };
  for (const auto& c : cases) EXPECT_NEAR(log_ei_h(c.z), c.log_h, 1e-11 * std::max(1.0, std::abs(c.log_h))) << c.z;
}

TEST(ExpectedImprovement, ClosedFormValues) {
  EXPECT_NEAR(expected_improvement(0, 1, 0), 0.39894228040143267794, 1e-15);
  EXPECT_NEAR(expected_improvement(1, 1, 0), 1.0833154705876862984, 1e-15);
  EXPECT_NEAR(expected_improvement(0, 2, 1), 0.39559311480261205919, 1e-15);
  // Jitter shifts the mean.
  EXPECT_NEAR(expected_improvement(1.5, 1, 0, 0.5), 1.0833154705876862984, 1e-15);
  // No uncertainty: the plain improvement.
  EXPECT_EQ(expected_improvement(2, 0, 1), 1);
  EXPECT_EQ(expected_improvement(0, 0, 1), 0);
}

TEST(ExpectedImprovement, LogEiIsFiniteWhereEiUnderflows) {
  // z = -40: EI ~ 1e-351 underflows to 0 in double; log EI stays exact.
  EXPECT_EQ(expected_improvement(-40, 1, 0), 0.0);
  EXPECT_NEAR(log_expected_improvement(-40, 1, 0), -808.29856835661996024, 1e-9);
  EXPECT_NEAR(log_expected_improvement(-80, 2, 0), std::log(2.0) + -808.29856835661996024, 1e-9);
  EXPECT_EQ(log_expected_improvement(0, 0, 1), -INFINITY);
  EXPECT_NEAR(log_expected_improvement(3, 0, 1), std::log(2.0), 1e-15);
}

TEST(ExpectedImprovement, BoundIsAnUpperBound) {
  for (double mu = -30; mu <= 30; mu += 0.37)
    for (double sigma : {1e-8, 0.01, 0.3, 1.0, 7.0}) {
      double bound = log_expected_improvement_bound(mu, sigma, 0.5), exact = log_expected_improvement(mu, sigma, 0.5);
      EXPECT_GE(bound + 1e-12 * (1 + std::abs(bound)), exact) << mu << " " << sigma;
      // Tight in the far tail: within log(1.5) for z < -1, and the gap shrinks like 2 / z^2.
      double z = (mu - 0.5) / sigma;
      if (z < -1) {
        EXPECT_LT(bound - exact, std::log(1.5) + 1e-14 * std::abs(exact)) << z;
      }
      if (z < -10) {
        EXPECT_LT(bound - exact, 2.5 / (z * z) + 1e-14 * std::abs(exact)) << z;
      }
    }
}

TEST(ExpectedImprovement, LogHIsSmoothAcrossBranches) {
  // The implementation switches formula at z = -1 and z = -100: no jump there.
  for (double z : {-1.0, -100.0}) {
    double below = log_ei_h(z - 1e-9), above = log_ei_h(z + 1e-9);
    EXPECT_NEAR(below, above, 1e-6 * std::abs(z));
  }
}

TEST(ExpectedImprovement, UpperConfidenceBound) { EXPECT_EQ(upper_confidence_bound(1, 0.5, 2), 2); }
