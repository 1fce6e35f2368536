#pragma once
// The tasks `mlei map-elites` can illuminate, behind one shape: a grid, a genome size and an
// evaluation callable. A new task plugs in here and nowhere else.
#include <string>

#include "mlei/core/cell_layout.hpp"
#include "mlei/qd/evaluation.hpp"

namespace mlei::cli {

struct MapElitesTaskArgs {
  std::string task = "arm";
  int arm_dofs = 5;
  int arm_bins = 50;
  std::string env = "flat";
  std::string damage = "none";
  std::string ctrl = "54";
  std::string descriptor = "body-orientation";
  int projection_dims = 100;  ///< sphere / rastrigin: solution dimension
  int projection_bins = 100;  ///< sphere / rastrigin: bins per measure
};

struct MapElitesTask {
  /// Identifies the task and its settings in checkpoints (a resume for another is refused).
  std::string description;
  CellLayout grid;
  int genome_size = 0;
  qd::Evaluator evaluate;  ///< thread-safe
  double qd_offset = 0;    ///< a lower bound of the reward, for the QD-score
};

/// Throws InputError naming the option for an unknown task or bad settings.
MapElitesTask make_map_elites_task(const MapElitesTaskArgs& args);
/// The hexapod (map_elites_hexapod.cpp, or a stub that explains how to get it when mlei is built
/// without the simulator).
MapElitesTask make_hexapod_task(const MapElitesTaskArgs& args);

}  // namespace mlei::cli
