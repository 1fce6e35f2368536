#pragma once
// The terrains of the paper's experiments (section IV-B-4): flat ground and three flights of
// stairs going up along +x in front of the robot.
#include <string>
#include <string_view>
#include <vector>

namespace mlei::tasks::hexapod {

enum class Environment { kFlat, kEasyStairs, kMediumStairs, kHardStairs };

/// "flat", "easy_stairs", "medium_stairs" or "hard_stairs" (also with '-' for '_'); throws
/// InputError naming the value otherwise.
Environment parse_environment(std::string_view name);
std::string to_string(Environment env);
std::vector<Environment> all_environments();

/// One step of a flight, a box resting on the ground: x in [x_begin, x_end], |y| <= width / 2,
/// z in [0, top]. The boxes of a flight are nested (each one shorter than the one under it and
/// ending where it ends), so their union is five steps and a plateau.
struct StepBox {
  double x_begin, x_end, width, top;
};

/// The step sizes of an environment (all zero for flat ground).
struct StairsSpec {
  double height = 0, width = 0, depth = 0;
};
StairsSpec stairs_spec(Environment env);

/// The paper's code (hexapod_simu's _add_*_stairs): five steps, the first starting 0.5 m in front
/// of the robot's start at x = 0, then a plateau; the episode stops once the robot has covered
/// 3 m (EpisodeOptions::max_distance), so the plateau's end is never reached.
inline constexpr int kStairsSteps = 5;
inline constexpr double kStairsStartX = 0.5;

/// The boxes of the flight, bottom step first (empty for flat ground): box i starts at
/// kStairsStartX + i * depth, its top is (i + 1) * height, and every box ends where the plateau
/// ends (3.3 m for the easy stairs, 3.1 m for the medium and hard ones).
std::vector<StepBox> stair_boxes(Environment env);

}  // namespace mlei::tasks::hexapod
