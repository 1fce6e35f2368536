#include "mlei/tasks/hexapod/controller.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::tasks::hexapod {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kFilterHalfWidth = 10;
// The reference computes sigma as the integer division 10 / 3.
constexpr double kFilterSigma = static_cast<double>(kFilterHalfWidth / 3);

std::array<double, 2 * kFilterHalfWidth + 1> gaussian_kernel() {
  std::array<double, 2 * kFilterHalfWidth + 1> k{};
  double sum = 0;
  for (int i = -kFilterHalfWidth; i <= kFilterHalfWidth; ++i) {
    k[i + kFilterHalfWidth] = std::exp(-(i * i) / (2 * kFilterSigma * kFilterSigma));
    sum += k[i + kFilterHalfWidth];
  }
  for (double& v : k) v /= sum;
  return k;
}

int wrap(long i) { return static_cast<int>(((i % kSignalSamples) + kSignalSamples) % kSignalSamples); }

}  // namespace

constexpr NameTable<ControllerKind, 2> kControllers{{{ControllerKind::k36, "36"}, {ControllerKind::k54, "54"}}};

ControllerKind parse_controller(std::string_view name) {
  return parse_name(kControllers, std::string(name), "hexapod controller");
}
std::string to_string(ControllerKind kind) { return name_of(kControllers, kind); }

std::size_t parameter_count(ControllerKind kind) { return kind == ControllerKind::k36 ? 36 : 54; }

std::array<double, kSignalSamples> periodic_signal(double amplitude, double phase, double duty, SignalLevels levels) {
  std::array<double, kSignalSamples> raw{};
  const int high = static_cast<int>(std::floor(duty * kSignalSamples));
  const double low = levels == SignalLevels::kPlusMinus ? -amplitude : 0.0;
  for (int i = 0; i < kSignalSamples; ++i) raw[i] = i < high ? amplitude : low;
  static const auto kernel = gaussian_kernel();
  std::array<double, kSignalSamples> smooth{};
  for (int i = 0; i < kSignalSamples; ++i) {
    double s = 0;
    for (int j = -kFilterHalfWidth; j <= kFilterHalfWidth; ++j) s += raw[wrap(i + j)] * kernel[j + kFilterHalfWidth];
    smooth[i] = s;
  }
  const int shift = static_cast<int>(std::floor(phase * kSignalSamples));
  std::array<double, kSignalSamples> out{};
  for (int i = 0; i < kSignalSamples; ++i) out[i] = smooth[wrap(i + shift)];
  return out;
}

void validate_parameters(ControllerKind kind, const Vector& params) {
  const auto expected = parameter_count(kind);
  if (static_cast<std::size_t>(params.size()) != expected) {
    std::ostringstream msg;
    msg << "the " << to_string(kind) << "-parameter hexapod controller needs " << expected << " parameters, got "
        << params.size();
    throw InputError(msg.str());
  }
  for (Eigen::Index i = 0; i < params.size(); ++i) {
    if (!(params[i] >= 0.0 && params[i] <= 1.0)) {
      std::ostringstream msg;
      msg << "hexapod controller parameter " << i << " is " << params[i] << ", outside [0, 1]";
      throw InputError(msg.str());
    }
  }
}

OpenLoopController::OpenLoopController(ControllerKind kind, const Vector& params) : kind_(kind) {
  validate_parameters(kind, params);
  const int per_leg = kind == ControllerKind::k36 ? 6 : 9;
  const int signals = per_leg / 3;
  for (int leg = 0; leg < kLegs; ++leg) {
    for (int s = 0; s < signals; ++s) {
      const int base = leg * per_leg + 3 * s;
      // The 54-parameter controller's third signal swings between +a and 0 (the paper's code).
      const SignalLevels levels = s == 2 ? SignalLevels::kPlusZero : SignalLevels::kPlusMinus;
      signals_[leg][s] = periodic_signal(params[base], params[base + 1], params[base + 2], levels);
    }
  }
}

JointTargets OpenLoopController::targets_at_sample(long k) const {
  const int i = wrap(k);
  JointTargets q{};
  for (int leg = 0; leg < kLegs; ++leg) {
    const double hip = -(kPi / 8) * signals_[leg][0][i];
    const double knee1 = (kPi / 4) * signals_[leg][1][i];
    // 54 parameters: s3 in [0, a] keeps knee 2 in the paper's [-knee1, -knee1 + pi/4]: the tibia
    // is vertical when s3 = 0 and at most pi/4 off the vertical.
    const double knee2 = kind_ == ControllerKind::k36 ? -knee1 : -knee1 + (kPi / 4) * signals_[leg][2][i];
    q[leg * 3 + 0] = hip;
    q[leg * 3 + 1] = knee1;
    q[leg * 3 + 2] = knee2;
  }
  return q;
}

JointTargets OpenLoopController::targets(double t) const {
  // The small epsilon keeps t = k * 0.01 computed in floating point on sample k.
  return targets_at_sample(static_cast<long>(std::floor(t * kSignalSamples + 1e-9)));
}

Vector tripod_gait_36() {
  const double hip_phase[6] = {0, 0.5, 0, 0, 0.5, 0};
  const double knee_phase[6] = {0.25, 0.75, 0.25, 0.75, 0.25, 0.75};
  Vector p(36);
  for (int leg = 0; leg < 6; ++leg) p.segment(6 * leg, 6) << 1, hip_phase[leg], 0.5, 0.25, knee_phase[leg], 0.5;
  return p;
}

}  // namespace mlei::tasks::hexapod
