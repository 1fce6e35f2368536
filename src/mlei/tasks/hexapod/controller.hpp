#pragma once
// The open-loop periodic gait controller of Cully et al. (Nature 2015), in its 36-parameter
// variant (the Nature maps) and the paper's 54-parameter variant (knee 2 driven separately).
// A pure function of (parameters, time): no state, safe to share between threads.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "mlei/core/types.hpp"

namespace mlei::tasks::hexapod {

inline constexpr int kLegs = 6;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kJoints = kLegs * kJointsPerLeg;
/// Samples of one period of a signal; the period is 1 s, so a sample lasts 10 ms.
inline constexpr int kSignalSamples = 100;

enum class ControllerKind {
  k36,  ///< per leg (a, phi, d) of the hip signal then of the knee signal; knee 2 = -knee 1
  k54,  ///< per leg (a, phi, d) of hip, knee 1 and knee 2 signals; knee 2 = -knee 1 + (pi/4) s3, s3 in [0, a]
};

/// The two levels of a square wave: +a and -a (hip and knee 1), or +a and 0 (the 54-parameter
/// controller's knee 2, so that the tibia is vertical when the signal is low).
enum class SignalLevels { kPlusMinus, kPlusZero };

/// "36" or "54"; throws InputError naming the value otherwise.
ControllerKind parse_controller(std::string_view name);
std::string to_string(ControllerKind kind);
std::size_t parameter_count(ControllerKind kind);

/// One period of a periodic signal: a square wave that is +a for floor(100 d) of its 100 samples
/// and -a (or 0) for the rest, smoothed by a circular Gaussian (half-width 10, sigma 3 samples)
/// and shifted forward by floor(100 phi) samples. All arguments in [0, 1].
std::array<double, kSignalSamples> periodic_signal(double amplitude, double phase, double duty,
                                                   SignalLevels levels = SignalLevels::kPlusMinus);

/// Joint targets (rad) in the order leg 0..5, (hip, knee 1, knee 2) per leg.
using JointTargets = std::array<double, kJoints>;

/// The controller: precomputes the signals of a parameter vector once, then answers the joint
/// targets at any time. Throws InputError if the count is wrong for the kind, or a value is
/// outside [0, 1] or NaN (the message names the index and the value).
class OpenLoopController {
 public:
  OpenLoopController(ControllerKind kind, const Vector& params);

  /// The targets at time t >= 0 (s); the signals repeat every second.
  JointTargets targets(double t) const;
  /// The targets at sample index k of the period (k mod 100).
  JointTargets targets_at_sample(long k) const;
  ControllerKind kind() const { return kind_; }

 private:
  ControllerKind kind_;
  // Per leg and per signal (hip, knee 1, knee 2): one period.
  std::array<std::array<std::array<double, kSignalSamples>, 3>, kLegs> signals_{};
};

/// Throws InputError unless params has the kind's count and every value is in [0, 1].
void validate_parameters(ControllerKind kind, const Vector& params);

/// A tripod gait for the 36-parameter controller: legs 0, 2, 4 swing forward at t = 0 and legs
/// 1, 3, 5 half a period later. The hip signal moves left and right feet in opposite directions
/// (hexapod.md), hence the right legs' half-period hip phase; each knee lifts around its swing.
/// The reference gait of the tests and benchmarks.
Vector tripod_gait_36();

}  // namespace mlei::tasks::hexapod
