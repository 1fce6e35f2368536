#include "mlei/tasks/hexapod/environment.hpp"

#include "mlei/core/error.hpp"

namespace mlei::tasks::hexapod {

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

std::string to_string(Environment env) {
  switch (env) {
    case Environment::kFlat:
      return "flat";
    case Environment::kEasyStairs:
      return "easy_stairs";
    case Environment::kMediumStairs:
      return "medium_stairs";
    case Environment::kHardStairs:
      return "hard_stairs";
  }
  return "flat";
}

std::vector<Environment> all_environments() {
  return {Environment::kFlat, Environment::kEasyStairs, Environment::kMediumStairs, Environment::kHardStairs};
}

StairsSpec stairs_spec(Environment env) {
  // The paper's table (section IV-B-4): height, width, depth in metres.
  switch (env) {
    case Environment::kFlat:
      return {};
    case Environment::kEasyStairs:
      return {0.04, 1.2, 0.50};
    case Environment::kMediumStairs:
      return {0.05, 1.2, 0.20};
    case Environment::kHardStairs:
      return {0.075, 1.2, 0.25};
  }
  return {};
}

std::vector<StepBox> stair_boxes(Environment env) {
  const StairsSpec s = stairs_spec(env);
  std::vector<StepBox> boxes;
  if (s.depth <= 0) return boxes;
  // Where the reference's boxes end: box i is (2.8 - 0.5 i) m long centred on 1.9 + 0.25 i (easy),
  // (2.6 - 0.2 i) on 1.8 + 0.1 i (medium), (2.6 - 0.25 i) on 1.8 + 0.125 i (hard).
  const double end = env == Environment::kEasyStairs ? 3.3 : 3.1;
  for (int k = 0; k < kStairsSteps; ++k)
    boxes.push_back({kStairsStartX + k * s.depth, end, s.width, (k + 1) * s.height});
  return boxes;
}

}  // namespace mlei::tasks::hexapod
