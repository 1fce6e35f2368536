#pragma once
// The planar arm of the paper's first experiment (section IV-A).
#include "mlei/core/box.hpp"
#include "mlei/core/types.hpp"

namespace mlei::tasks {

/// A planar arm of `link_lengths.size()` revolute joints, based at the origin, every joint
/// angle relative to the previous link.
class PlanarArm {
 public:
  /// 5 links of 1 m, as in the paper.
  PlanarArm();
  explicit PlanarArm(Vector link_lengths);

  int dofs() const { return static_cast<int>(links_.size()); }
  /// Joint space: [-pi, pi] per joint.
  Box joint_box() const;
  /// End-effector position (forward kinematics). Throws InputError on a wrong joint count.
  Eigen::Vector2d forward(const Vector& joints) const;
  /// Positions of the base, each joint and the end effector (dofs + 1 points), for drawing.
  Eigen::Matrix2Xd joint_positions(const Vector& joints) const;
  /// Minus the distance from the end effector to `target`.
  double reward(const Vector& joints, const Eigen::Vector2d& target) const;

 private:
  Vector links_;
};

}  // namespace mlei::tasks
