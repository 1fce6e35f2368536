#pragma once
// The terrains of the paper's experiments (section IV-B-4): flat ground and three flights of
// stairs going up along +x in front of the robot.
#include <string>
#include <string_view>
#include <vector>

namespace mlei::hexapod {

enum class Environment { kFlat, kEasyStairs, kMediumStairs, kHardStairs };

/// "flat", "easy_stairs", "medium_stairs" or "hard_stairs" (also with '-' for '_'); throws
/// InputError naming the value otherwise.
Environment parse_environment(std::string_view name);
std::string_view environment_name(Environment env);
std::vector<Environment> all_environments();

/// One step of a flight, a box resting on the ground: x in [x_begin, x_end], |y| <= width / 2,
/// z in [0, top].
struct StepBox {
  double x_begin, x_end, width, top;
};

/// The step sizes of an environment (all zero for flat ground).
struct StairsSpec {
  double height = 0, width = 0, depth = 0;
};
StairsSpec stairs_spec(Environment env);

/// Where the first step starts (m, in front of the robot's start at x = 0) and how long the
/// flight is: 10 s of the fastest gaits stay on it.
inline constexpr double kStairsStartX = 0.35;
inline constexpr double kStairsLength = 4.0;

/// The boxes of the flight, bottom step first (empty for flat ground).
std::vector<StepBox> stair_boxes(Environment env);

}  // namespace mlei::hexapod
