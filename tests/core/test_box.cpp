#include <gtest/gtest.h>

#include <cmath>

#include "mlei/core/box.hpp"
#include "mlei/core/error.hpp"

using namespace mlei;

TEST(Box, RoundTripsThroughUnitCube) {
  Vector lo(3), hi(3), x(3);
  lo << -M_PI, 0, -5;
  hi << M_PI, 1, 5;
  x << 1.0, 0.25, -2.5;
  Box box(lo, hi);
  Vector u = box.to_unit(x);
  EXPECT_NEAR(u[1], 0.25, 1e-15);
  EXPECT_NEAR(u[2], 0.25, 1e-15);
  EXPECT_TRUE((box.from_unit(u) - x).norm() < 1e-12);
  EXPECT_TRUE(box.contains(x));
}

TEST(Box, RejectsBadBounds) {
  EXPECT_THROW(Box(Vector::Zero(2), Vector::Ones(3)), InputError);
  EXPECT_THROW(Box(Vector::Ones(2), Vector::Ones(2)), InputError);
  Vector hi = Vector::Ones(2);
  hi[1] = NAN;
  EXPECT_THROW(Box(Vector::Zero(2), hi), InputError);
  EXPECT_THROW(Box::unit(0), InputError);
}
