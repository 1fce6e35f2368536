// `mlei map-elites --task hexapod`: the paper's behavior-performance maps (section IV-B-3).
#include <memory>

#include "map_elites_task.hpp"
#include "mlei/tasks/hexapod/repertoire.hpp"

namespace mlei::cli {

MapElitesTask make_hexapod_task(const MapElitesTaskArgs& args) {
  auto scenario = std::make_shared<const tasks::hexapod::Scenario>(tasks::hexapod::Scenario::parse(args.env, args.damage, args.ctrl));
  const tasks::hexapod::DescriptorKind descriptor = tasks::hexapod::parse_descriptor(args.descriptor);
  std::string description = "hexapod " + scenario->name() + " descriptor=" + args.descriptor;
  return MapElitesTask{description, tasks::hexapod::descriptor_grid(descriptor), static_cast<int>(scenario->parameter_count()),
                       tasks::hexapod::make_evaluator(scenario, descriptor), tasks::hexapod::kRewardLowerBound};
}

}  // namespace mlei::cli
