#pragma once
// The simulated evidence of the hexapod experiments, in one place: what each prior situation's
// simulator predicts for the gait a trial ran, laid out as the BO's priors are, to be told with the
// trial (bo::Optimizer::tell's predictions, a session's "predictions"). `mlei hexapod adapt` and
// `mlei hexapod reality-gap` both tell these.
#include <cstddef>
#include <vector>

#include "mlei/core/types.hpp"
#include "mlei/tasks/hexapod/scenario.hpp"

namespace mlei::experiments {

/// The gait's reward in each simulator, in the maps' convention (the distance walked, -1 when the
/// robot turned over); NaN where the simulation failed (no prediction).
std::vector<double> simulate_in_each(const std::vector<const tasks::hexapod::Scenario*>& simulators,
                                     const Vector& genome);

/// One value per prior when the priors are map-major: prior m S + s is map m as situation s
/// predicts it (S = per_situation.size()), for `maps` maps.
std::vector<double> map_major_predictions(const std::vector<double>& per_situation, std::size_t maps);

/// One value per prior when the priors are situation-major: `counts[s]` priors of situation s, in turn.
std::vector<double> situation_major_predictions(const std::vector<double>& per_situation,
                                                const std::vector<std::size_t>& counts);

}  // namespace mlei::experiments
