#include "mlei/tasks/hexapod/reality_factors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"
#include "mlei/tasks/hexapod/controller.hpp"

namespace mlei::tasks::hexapod {
namespace {

std::span<double> one(double& v) { return {&v, 1}; }

std::vector<RealityFactor> make_table() {
  const ModelOptions sim;
  // The random ranges: a robot that a careful person built from the model's parts, so each factor
  // stays near the simulator's value, in the direction real hardware errs.
  return {
      {"dt", "s", [](ModelOptions& m) { return one(m.time_step); }, 0.0005, 0.02, 0.002, 0.002,
       "the real world is not coarse: always the fine step of the reality 'default' (the simulator's own model, "
       "converged, docs/hexapod.md)"},
      {"servo_kp", "N m/rad", [](ModelOptions& m) { return one(m.servo_kp); }, 1, 100, 0.7 * sim.servo_kp,
       1.3 * sim.servo_kp,
       "+-30 %: a servo's stiffness is the model's least known number (its controller's gains are not published)"},
      {"servo_force_limit", "N m", [](ModelOptions& m) { return one(m.servo_force_limit); }, 0.5, 30,
       0.75 * sim.servo_force_limit, 1.05 * sim.servo_force_limit,
       "-25 % to +5 %: a motor seldom gives more torque than its data sheet, often less (battery, heat, wear)"},
      {"speed_limit", "rad/s", [](ModelOptions& m) { return one(m.speed_limit); }, 0.5, 20, 0.75 * sim.speed_limit,
       1.05 * sim.speed_limit, "-25 % to +5 %: the same motor, the same reasons"},
      {"friction", "", [](ModelOptions& m) { return one(m.friction); }, 0.1, 2, 0.6, 1.1,
       "0.6 to 1.1: the floor is not the model's; most are slipperier than rubber on concrete (1)"},
      {"torso_mass_scale", "", [](ModelOptions& m) { return one(m.torso_mass_scale); }, 0.5, 2, 1.0, 1.15,
       "+0 to +15 %: a built robot is heavier than its drawing (battery, cables, screws), never lighter"},
      {"leg_mass_scale", "", [](ModelOptions& m) { return one(m.leg_mass_scale); }, 0.5, 2, 1.0, 1.15,
       "+0 to +15 %: the same, for the legs"},
      {"joint_offset", "rad", [](ModelOptions& m) { return std::span<double>(m.joint_offset); }, -0.3, 0.3, -0.05,
       0.05,
       "+-0.05 rad (3 degrees) per joint: what a careful calibration of the servos' zeros leaves; 0.3 rad is a "
       "misassembled robot"},
      {"leg_strength", "", [](ModelOptions& m) { return std::span<double>(m.leg_strength); }, 0.1, 2, 0.85, 1.05,
       "0.85 to 1.05 per leg: servos of one batch differ by a few percent, and one may be worn"},
  };
}

// "servo_kp", "joint_offset[4] (knee1_1)", "leg_strength[2] (leg 2)".
std::string value_name(const RealityFactor& f, std::size_t k, std::size_t count) {
  if (count == 1) return f.name;
  const std::string index = std::string(f.name) + "[" + std::to_string(k) + "]";
  if (count == static_cast<std::size_t>(kJoints))
    return index + " (" + joint_name(static_cast<int>(k) / kJointsPerLeg, static_cast<int>(k) % kJointsPerLeg) + ")";
  return index + " (leg " + std::to_string(k) + ")";
}

}  // namespace

const std::vector<RealityFactor>& reality_factors() {
  static const std::vector<RealityFactor> table = make_table();
  return table;
}

std::vector<double> factor_values(const RealityFactor& factor, const ModelOptions& model) {
  ModelOptions copy = model;
  const std::span<double> v = factor.values(copy);
  return {v.begin(), v.end()};
}

const RealityFactor& reality_factor(std::string_view name) {
  for (const RealityFactor& f : reality_factors())
    if (name == f.name) return f;
  throw Error("hexapod: no reality factor '" + std::string(name) + "'");  // a bug of the caller, not input
}

std::string allowed_range(const RealityFactor& f) {
  std::ostringstream m;
  m << '[' << f.min << ", " << f.max << ']' << (*f.unit ? " " : "") << f.unit;
  return m.str();
}

void check_factor_value(const RealityFactor& f, double value, const std::string& what) {
  if (std::isfinite(value) && value >= f.min && value <= f.max) return;
  std::ostringstream m;
  m << what << ' ' << value << " is outside its allowed range " << allowed_range(f);
  throw InputError(m.str());
}

void check_factor_ranges(const ModelOptions& model, const std::string& where) {
  for (const RealityFactor& f : reality_factors()) {
    const std::vector<double> v = factor_values(f, model);
    for (std::size_t k = 0; k < v.size(); ++k) check_factor_value(f, v[k], where + ": " + value_name(f, k, v.size()));
  }
}

ModelOptions random_reality(std::uint64_t seed) {
  Rng rng(seed, {stream_tag("reality")});
  ModelOptions m;
  for (const RealityFactor& f : reality_factors())
    for (double& v : f.values(m)) {
      // A fixed factor draws nothing; the clamp keeps a rounding of lo + (hi - lo) u inside [lo, hi].
      v = f.random_min == f.random_max ? f.random_min
                                       : std::clamp(rng.uniform(f.random_min, f.random_max), f.random_min, f.random_max);
    }
  return m;
}

}  // namespace mlei::tasks::hexapod
