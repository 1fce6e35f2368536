#pragma once
// The behavior descriptors of an episode: the paper's body orientation (6-D) and Nature 2015's
// duty cycle (6-D), and the torso angles they are computed from.
#include <array>

#include "mlei/core/types.hpp"

namespace mlei::tasks::hexapod {

/// Torso angles (rad) of a rotation, intrinsic z-y-x (yaw, then pitch, then roll).
struct RollPitchYaw {
  double roll = 0, pitch = 0, yaw = 0;
};

/// The rotation from unit quaternion q0 to q (both w, x, y, z), expressed in q0's frame, as
/// roll, pitch, yaw.
RollPitchYaw relative_rpy(const double q0[4], const double q[4]);

/// True when the torso's up axis points below the horizontal (the robot has turned over).
bool turned_over(const double quat[4]);

/// The bin value of a proportion: one of {0, 0.2, 0.4, 0.6, 0.8}, round(5 p) / 5 capped at 0.8, as
/// Sferes2 bins the paper's maps: [0, 0.1) -> 0, [0.1, 0.3) -> 0.2, ..., [0.7, 1] -> 0.8.
double orientation_bin(double proportion);

/// Accumulates samples and gives the paper's 6-D body-orientation descriptor, in the order of its
/// equation: pitch > +t, pitch < -t, roll > +t, roll < -t, yaw > +t, yaw < -t, with t = 0.005 pi,
/// each proportion binned by orientation_bin.
class OrientationDescriptor {
 public:
  void add(const RollPitchYaw& a);
  int samples() const { return samples_; }
  /// The binned descriptor (zeros when no sample was taken).
  Vector value() const;
  /// The proportions before binning.
  Vector proportions() const;

 private:
  std::array<int, 6> counts_{};
  int samples_ = 0;
};

}  // namespace mlei::tasks::hexapod
