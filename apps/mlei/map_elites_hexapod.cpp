// `mlei map-elites --task hexapod`: the paper's behavior-performance maps (section IV-B-3).
#include <memory>

#include "map_elites_task.hpp"
#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/episode.hpp"

namespace mlei::cli {

MapElitesTask make_hexapod_task(const MapElitesTaskArgs& args) {
  auto scenario = std::make_shared<const hexapod::Scenario>(hexapod::Scenario::parse(args.env, args.damage, args.ctrl));
  bool orientation = args.descriptor == "body-orientation";
  if (!orientation && args.descriptor != "duty-cycle")
    throw InputError("--descriptor: unknown descriptor '" + args.descriptor +
                     "' (choose body-orientation or duty-cycle)");
  // Body orientation takes the values {0, 0.2, ..., 0.8}: 5 Floor bins give each its own cell,
  // as in the paper. Duty cycles lie in [0, 1]; Round bins centred on {0, 0.25, ..., 1} are how
  // the Sferes2 maps of Intelligent Trial & Error binned them.
  GridShape grid = GridShape::uniform(6, 5, orientation ? Binning::Floor : Binning::Round);
  qd::Evaluator evaluate = [scenario, orientation](const Vector& genome) {
    hexapod::EpisodeResult e = hexapod::evaluate(*scenario, genome);
    qd::EvaluationResult r;
    r.reward = e.reward;
    r.alive = e.alive;
    r.descriptor = orientation ? e.orientation : e.duty_cycle;
    return r;
  };
  std::string description = "hexapod " + scenario->name() + " descriptor=" + args.descriptor;
  // The reward is the distance walked along x in 10 s; no gait walks 10 m backwards.
  return MapElitesTask{description, grid, static_cast<int>(scenario->parameter_count()), evaluate, -10.0};
}

}  // namespace mlei::cli
