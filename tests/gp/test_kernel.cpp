#include <gtest/gtest.h>

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/gp/kernel.hpp"

using namespace mlei;
using namespace mlei::gp;

TEST(Kernel, SquaredExponentialClosedForm) {
  Kernel k(KernelType::kSquaredExponentialArd, 2);
  Vector p(3);
  p << std::log(0.5), std::log(2.0), std::log(1.5);  // l = (0.5, 2), sf = 1.5
  k.set_log_params(p);
  Vector a(2), b(2);
  a << 0.1, 0.2;
  b << 0.4, -0.6;
  double r2 = (0.3 / 0.5) * (0.3 / 0.5) + (0.8 / 2.0) * (0.8 / 2.0);
  EXPECT_NEAR(k(a, b), 2.25 * std::exp(-0.5 * r2), 1e-14);
  EXPECT_NEAR(k(a, a), 2.25, 1e-14);
}

TEST(Kernel, Matern52ClosedForm) {
  Kernel k(KernelType::kMatern52Ard, 1);
  Vector a(1), b(1);
  a << 0.0;
  b << 0.7;
  double r = 0.7;
  EXPECT_NEAR(k(a, b), (1 + std::sqrt(5.0) * r + 5.0 * r * r / 3.0) * std::exp(-std::sqrt(5.0) * r), 1e-14);
}

TEST(Kernel, CrossMatchesPointwise) {
  for (KernelType t : {KernelType::kSquaredExponentialArd, KernelType::kMatern52Ard}) {
    Kernel k(t, 3);
    Vector p(4);
    p << -0.3, 0.2, 0.5, 0.1;
    k.set_log_params(p);
    Matrix A = Matrix::Random(3, 4), B = Matrix::Random(3, 5);
    Matrix C = k.cross(A, B);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 5; ++j) EXPECT_NEAR(C(i, j), k(A.col(i), B.col(j)), 1e-12);
  }
}

TEST(Kernel, CrossRowsIsTheTransposedCross) {
  for (KernelType t : {KernelType::kSquaredExponentialArd, KernelType::kMatern52Ard}) {
    Kernel k(t, 3);
    Vector p(4);
    p << 0.4, -0.2, 0.1, -0.3;
    k.set_log_params(p);
    Matrix A = Matrix::Random(3, 4), B = Matrix::Random(3, 7), out;
    k.cross_rows(B.transpose(), A, out);
    EXPECT_LT((out - k.cross(A, B).transpose()).norm(), 1e-12);
  }
}

// Far-apart points: correlations (and their derivatives) are either the closed form or exactly 0,
// never a subnormal number (the slow path of Intel CPUs), and 0 only where the closed form is below
// 1e-95.
TEST(Kernel, FarCorrelationsAreExactZerosNotSubnormals) {
  for (KernelType t : {KernelType::kSquaredExponentialArd, KernelType::kMatern52Ard}) {
    const bool se = t == KernelType::kSquaredExponentialArd;
    Eigen::ArrayXd r2 = Eigen::ArrayXd::LinSpaced(20001, 0.0, 2e5), d;
    const Eigen::ArrayXd given = r2;
    correlations_inplace(t, r2, &d);
    int zeros = 0;
    for (Eigen::Index i = 0; i < r2.size(); ++i) {
      ASSERT_NE(std::fpclassify(r2[i]), FP_SUBNORMAL) << "r2 = " << given[i];
      ASSERT_NE(std::fpclassify(d[i]), FP_SUBNORMAL) << "r2 = " << given[i];
      const double r = std::sqrt(5.0 * given[i]);  // sqrt5 times the distance
      const double exact = se ? std::exp(-0.5 * given[i]) : (1 + r + r * r / 3.0) * std::exp(-r);
      const double exact_derivative = se ? exact : (5.0 / 3.0) * (1 + r) * std::exp(-r);
      if (r2[i] == 0.0) {
        ++zeros;
        EXPECT_LT(exact, 1e-95) << "r2 = " << given[i];
        EXPECT_EQ(d[i], 0.0);
      } else {
        EXPECT_NEAR(r2[i] / exact, 1.0, 1e-13) << "r2 = " << given[i];
        EXPECT_NEAR(d[i] / exact_derivative, 1.0, 1e-13) << "r2 = " << given[i];
      }
    }
    // The sweep reaches far beyond both cut-offs (r2 = 437 for se, 10 440 for matern52).
    EXPECT_GT(zeros, 18000);
  }
}

TEST(Kernel, RejectsBadParameters) {
  Kernel k(KernelType::kSquaredExponentialArd, 2);
  EXPECT_THROW(k.set_log_params(Vector::Zero(2)), InputError);
  Vector p = Vector::Zero(3);
  p[0] = NAN;
  EXPECT_THROW(k.set_log_params(p), InputError);
  EXPECT_THROW(parse_kernel_type("rbf2"), InputError);
  EXPECT_EQ(parse_kernel_type("matern52"), KernelType::kMatern52Ard);
}
