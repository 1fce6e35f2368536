#include "mlei/tasks/hexapod/environment.hpp"

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::tasks::hexapod {

// The names with '_', and with '-' as aliases (medium-stairs).
constexpr NameTable<Environment, 7> kEnvironments{{{Environment::kFlat, "flat"},
                                                   {Environment::kEasyStairs, "easy_stairs"},
                                                   {Environment::kMediumStairs, "medium_stairs"},
                                                   {Environment::kHardStairs, "hard_stairs"},
                                                   {Environment::kEasyStairs, "easy-stairs"},
                                                   {Environment::kMediumStairs, "medium-stairs"},
                                                   {Environment::kHardStairs, "hard-stairs"}}};

Environment parse_environment(std::string_view name) {
  return parse_name(kEnvironments, std::string(name), "hexapod environment");
}
std::string to_string(Environment env) { return name_of(kEnvironments, env); }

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
