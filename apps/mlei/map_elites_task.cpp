#include "map_elites_task.hpp"

#include <memory>

#include "mlei/core/error.hpp"
#include "mlei/tasks/arm_repertoire.hpp"
#include "mlei/tasks/linear_projection.hpp"

namespace mlei::cli {
namespace {

MapElitesTask make_arm_task(const MapElitesTaskArgs& args) {
  auto arm = std::make_shared<const tasks::ArmRepertoire>(tasks::ArmRepertoireOptions{args.arm_dofs, args.arm_bins});
  return MapElitesTask{arm->describe(), arm->grid(), arm->genome_size(),
                       [arm](const Vector& genome) { return arm->evaluate(genome); },
                       tasks::ArmRepertoire::reward_lower_bound()};
}

MapElitesTask make_projection_task(const MapElitesTaskArgs& args) {
  tasks::LinearProjectionOptions o;
  o.function = tasks::parse_projected_function(args.task, "--task");
  o.dims = args.projection_dims;
  o.bins = args.projection_bins;
  auto task = std::make_shared<const tasks::LinearProjection>(o);
  return MapElitesTask{task->describe(), task->grid(), task->genome_size(),
                       [task](const Vector& genome) { return task->evaluate(genome); },
                       tasks::LinearProjection::reward_lower_bound()};
}

}  // namespace

MapElitesTask make_map_elites_task(const MapElitesTaskArgs& args) {
  if (args.task == "arm") return make_arm_task(args);
  if (args.task == "hexapod") return make_hexapod_task(args);
  if (args.task == "sphere" || args.task == "rastrigin") return make_projection_task(args);
  throw InputError("--task: unknown task '" + args.task + "' (choose arm, hexapod, sphere or rastrigin)");
}

}  // namespace mlei::cli
