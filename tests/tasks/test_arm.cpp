#include <gtest/gtest.h>

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/tasks/arm.hpp"

using namespace mlei;
using mlei::tasks::PlanarArm;

TEST(PlanarArm, StraightArmReachesFiveMetres) {
  PlanarArm arm;
  Eigen::Vector2d p = arm.forward(Vector::Zero(5));
  EXPECT_NEAR(p.x(), 5.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
}

TEST(PlanarArm, RightAnglesFoldTheArm) {
  PlanarArm arm;
  Vector q(5);
  q << M_PI / 2, 0, -M_PI / 2, 0, M_PI;  // up 2 m, right 2 m, then back 1 m
  Eigen::Vector2d p = arm.forward(q);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 2.0, 1e-12);
  EXPECT_NEAR(arm.reward(q, Eigen::Vector2d(4.0, 6.0)), -5.0, 1e-12);
}

TEST(PlanarArm, JointPositionsChainLinks) {
  PlanarArm arm;
  Vector q = Vector::Constant(5, 0.3);
  Eigen::Matrix2Xd pts = arm.joint_positions(q);
  ASSERT_EQ(pts.cols(), 6);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR((pts.col(i + 1) - pts.col(i)).norm(), 1.0, 1e-12);
}

TEST(PlanarArm, RejectsWrongJointCount) {
  PlanarArm arm;
  EXPECT_THROW(arm.forward(Vector::Zero(4)), InputError);
  Vector q = Vector::Zero(5);
  q[2] = NAN;
  EXPECT_THROW(arm.forward(q), InputError);
}
