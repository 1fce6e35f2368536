#include "mlei/tasks/hexapod/repertoire.hpp"

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::tasks::hexapod {

constexpr NameTable<DescriptorKind, 2> kDescriptors{
    {{DescriptorKind::kBodyOrientation, "body-orientation"}, {DescriptorKind::kDutyCycle, "duty-cycle"}}};

DescriptorKind parse_descriptor(std::string_view name) {
  return parse_name(kDescriptors, std::string(name), "hexapod descriptor");
}
std::string to_string(DescriptorKind kind) { return name_of(kDescriptors, kind); }

CellLayout descriptor_grid(DescriptorKind kind) {
  return CellLayout::uniform(6, 5, kind == DescriptorKind::kBodyOrientation ? Binning::kFloor : Binning::kRound);
}

qd::EvaluationResult to_evaluation(const EpisodeResult& episode, DescriptorKind kind) {
  if (episode.simulation_failed()) return qd::EvaluationResult::dead();
  qd::EvaluationResult r;
  r.reward = episode.reward;
  r.descriptor = kind == DescriptorKind::kBodyOrientation ? episode.orientation : episode.duty_cycle;
  return r;
}

qd::Evaluator make_evaluator(std::shared_ptr<const Scenario> scenario, DescriptorKind kind) {
  require(scenario != nullptr, "hexapod evaluator: no scenario given");
  return [scenario, kind](const Vector& genome) { return to_evaluation(evaluate(*scenario, genome), kind); };
}

}  // namespace mlei::tasks::hexapod
