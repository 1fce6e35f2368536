#include "mlei/tasks/hexapod/descriptors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mlei::tasks::hexapod {

RollPitchYaw relative_rpy(const double q0[4], const double q[4]) {
  // r = conj(q0) * q
  const double w0 = q0[0], x0 = -q0[1], y0 = -q0[2], z0 = -q0[3];
  const double w = w0 * q[0] - x0 * q[1] - y0 * q[2] - z0 * q[3];
  const double x = w0 * q[1] + x0 * q[0] + y0 * q[3] - z0 * q[2];
  const double y = w0 * q[2] - x0 * q[3] + y0 * q[0] + z0 * q[1];
  const double z = w0 * q[3] + x0 * q[2] - y0 * q[1] + z0 * q[0];
  RollPitchYaw a;
  a.roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  a.pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  a.yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return a;
}

bool turned_over(const double quat[4]) {
  // World z component of the body's z axis: R[2][2] = 1 - 2 (x^2 + y^2).
  const double x = quat[1], y = quat[2];
  return 1 - 2 * (x * x + y * y) < 0;
}

double orientation_bin(double proportion) {
  // Sferes2's MAP-Elites (the paper's maps): round(5 p), capped at the last of the 5 bins.
  const int bin = std::clamp(static_cast<int>(std::round(proportion * 5)), 0, 4);
  return bin / 5.0;
}

void OrientationDescriptor::add(const RollPitchYaw& a) {
  constexpr double t = 0.005 * std::numbers::pi;
  const double angles[3] = {a.pitch, a.roll, a.yaw};
  for (int i = 0; i < 3; ++i) {
    counts_[2 * i] += angles[i] > t;
    counts_[2 * i + 1] += angles[i] < -t;
  }
  ++samples_;
}

Vector OrientationDescriptor::proportions() const {
  Vector p = Vector::Zero(6);
  if (samples_ == 0) return p;
  for (int i = 0; i < 6; ++i) p[i] = static_cast<double>(counts_[i]) / samples_;
  return p;
}

Vector OrientationDescriptor::value() const {
  Vector p = proportions();
  for (int i = 0; i < 6; ++i) p[i] = orientation_bin(p[i]);
  return p;
}

}  // namespace mlei::tasks::hexapod
