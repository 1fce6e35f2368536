#include <gtest/gtest.h>

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/gp/kernel.hpp"

using namespace mlei;
using namespace mlei::gp;

TEST(Kernel, SquaredExponentialClosedForm) {
  Kernel k(KernelType::SquaredExponentialArd, 2);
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
  Kernel k(KernelType::Matern52Ard, 1);
  Vector a(1), b(1);
  a << 0.0;
  b << 0.7;
  double r = 0.7;
  EXPECT_NEAR(k(a, b), (1 + std::sqrt(5.0) * r + 5.0 * r * r / 3.0) * std::exp(-std::sqrt(5.0) * r), 1e-14);
}

TEST(Kernel, CrossMatchesPointwise) {
  for (KernelType t : {KernelType::SquaredExponentialArd, KernelType::Matern52Ard}) {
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
  for (KernelType t : {KernelType::SquaredExponentialArd, KernelType::Matern52Ard}) {
    Kernel k(t, 3);
    Vector p(4);
    p << 0.4, -0.2, 0.1, -0.3;
    k.set_log_params(p);
    Matrix A = Matrix::Random(3, 4), B = Matrix::Random(3, 7), out;
    k.cross_rows(B.transpose(), A, out);
    EXPECT_LT((out - k.cross(A, B).transpose()).norm(), 1e-12);
  }
}

TEST(Kernel, RejectsBadParameters) {
  Kernel k(KernelType::SquaredExponentialArd, 2);
  EXPECT_THROW(k.set_log_params(Vector::Zero(2)), InputError);
  Vector p = Vector::Zero(3);
  p[0] = NAN;
  EXPECT_THROW(k.set_log_params(p), InputError);
  EXPECT_THROW(parse_kernel_type("rbf2"), InputError);
  EXPECT_EQ(parse_kernel_type("matern52"), KernelType::Matern52Ard);
}
