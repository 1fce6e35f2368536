#pragma once
// The factors a reality changes, in one table: each one's name (in reality files and in
// describe_reality), the range a file may give it, and the range random:SEED draws it from. The
// same table is docs/hexapod-experiments.md's ("The reality gap, simulated").
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mlei/tasks/hexapod/robot_model.hpp"

namespace mlei::tasks::hexapod {

struct RealityFactor {
  const char* name;  ///< the key in a reality file, e.g. "servo_kp"
  const char* unit;  ///< for messages and docs: "s", "N m/rad", "" for a ratio
  /// The factor's values in a model: one number, or one per joint (18) or per leg (6).
  std::span<double> (*values)(ModelOptions& model);
  double min, max;                ///< what a file (or a flag) may give: a robot, not a broken one
  double random_min, random_max;  ///< what random:SEED draws, uniformly, for every value
  const char* why;                ///< the reason for the random range, one sentence
};

/// Every factor, in the order of reality files, descriptions and the random draw. The random
/// ranges are around the map simulator's values (ModelOptions' defaults).
const std::vector<RealityFactor>& reality_factors();

/// Values of the factor in a const model (a copy of them).
std::vector<double> factor_values(const RealityFactor& factor, const ModelOptions& model);

/// The factor of that name; Error (a caller's bug) for another name.
const RealityFactor& reality_factor(std::string_view name);
/// "[1, 100] N m/rad".
std::string allowed_range(const RealityFactor& factor);
/// Throws InputError "WHAT VALUE is outside its allowed range [min, max] unit" unless the value is
/// in the factor's range (what: e.g. "--servo-kp").
void check_factor_value(const RealityFactor& factor, double value, const std::string& what);

/// Throws InputError unless every factor of the model is in its [min, max]; `where` starts the
/// message (e.g. "reality file r.json"), which names the factor and its range.
void check_factor_ranges(const ModelOptions& model, const std::string& where);

/// The reality random:SEED: the map simulator with every factor drawn from its random range, the
/// same for a seed on every machine (a seeded stream of mlei/core/random.hpp).
ModelOptions random_reality(std::uint64_t seed);

}  // namespace mlei::tasks::hexapod
