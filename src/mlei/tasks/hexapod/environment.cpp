#include "mlei/tasks/hexapod/environment.hpp"

#include <cmath>

#include "mlei/core/error.hpp"

namespace mlei::hexapod {

Environment parse_environment(std::string_view name) {
  std::string n(name);
  for (char& c : n) c = c == '-' ? '_' : c;
  if (n == "flat") return Environment::kFlat;
  if (n == "easy_stairs") return Environment::kEasyStairs;
  if (n == "medium_stairs") return Environment::kMediumStairs;
  if (n == "hard_stairs") return Environment::kHardStairs;
  throw InputError("unknown hexapod environment '" + std::string(name) +
                   "' (expected flat, easy_stairs, medium_stairs or hard_stairs)");
}

std::string_view environment_name(Environment env) {
  switch (env) {
    case Environment::kFlat: return "flat";
    case Environment::kEasyStairs: return "easy_stairs";
    case Environment::kMediumStairs: return "medium_stairs";
    case Environment::kHardStairs: return "hard_stairs";
  }
  return "flat";
}

std::vector<Environment> all_environments() {
  return {Environment::kFlat, Environment::kEasyStairs, Environment::kMediumStairs, Environment::kHardStairs};
}

StairsSpec stairs_spec(Environment env) {
  // The paper's table (section IV-B-4): height, width, depth in metres.
  switch (env) {
    case Environment::kFlat: return {};
    case Environment::kEasyStairs: return {0.04, 1.2, 0.50};
    case Environment::kMediumStairs: return {0.05, 1.2, 0.20};
    case Environment::kHardStairs: return {0.075, 1.2, 0.25};
  }
  return {};
}

std::vector<StepBox> stair_boxes(Environment env) {
  const StairsSpec s = stairs_spec(env);
  std::vector<StepBox> boxes;
  if (s.depth <= 0) return boxes;
  const int steps = static_cast<int>(std::ceil(kStairsLength / s.depth - 1e-9));
  for (int k = 0; k < steps; ++k) {
    const double x0 = kStairsStartX + k * s.depth;
    boxes.push_back({x0, x0 + s.depth, s.width, (k + 1) * s.height});
  }
  return boxes;
}

}  // namespace mlei::hexapod
