#include "mlei/tasks/arm.hpp"

#include <cmath>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei::tasks {

PlanarArm::PlanarArm() : PlanarArm(Vector::Ones(5)) {}

PlanarArm::PlanarArm(Vector link_lengths) : links_(std::move(link_lengths)) {
  require(links_.size() > 0, "planar arm: needs at least one link");
  require((links_.array() > 0).all() && links_.allFinite(), "planar arm: link lengths must be positive");
}

Box PlanarArm::joint_box() const {
  return Box(Vector::Constant(dofs(), -M_PI), Vector::Constant(dofs(), M_PI));
}

Eigen::Matrix2Xd PlanarArm::joint_positions(const Vector& joints) const {
  require(joints.size() == links_.size(), "planar arm: expected " + std::to_string(links_.size()) +
                                              " joint angles, got " + std::to_string(joints.size()));
  require(joints.allFinite(), "planar arm: joint angles must be finite");
  Eigen::Matrix2Xd p(2, links_.size() + 1);
  p.col(0).setZero();
  double angle = 0;
  for (Eigen::Index i = 0; i < links_.size(); ++i) {
    angle += joints[i];
    p.col(i + 1) = p.col(i) + links_[i] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  return p;
}

Eigen::Vector2d PlanarArm::forward(const Vector& joints) const {
  return joint_positions(joints).rightCols<1>();
}

double PlanarArm::reward(const Vector& joints, const Eigen::Vector2d& target) const {
  return -(forward(joints) - target).norm();
}

}  // namespace mlei::tasks
