#include "mlei/experiments/simulated_predictions.hpp"

#include <limits>

#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/episode.hpp"

namespace mlei::experiments {

std::vector<double> simulate_in_each(const std::vector<const tasks::hexapod::Scenario*>& simulators,
                                     const Vector& genome) {
  std::vector<double> out;
  for (const tasks::hexapod::Scenario* simulator : simulators) {
    const tasks::hexapod::EpisodeResult r = tasks::hexapod::evaluate(*simulator, genome);
    out.push_back(r.simulation_failed() ? std::numeric_limits<double>::quiet_NaN() : r.reward);
  }
  return out;
}

std::vector<double> map_major_predictions(const std::vector<double>& per_situation, std::size_t maps) {
  std::vector<double> out;
  for (std::size_t m = 0; m < maps; ++m) out.insert(out.end(), per_situation.begin(), per_situation.end());
  return out;
}

std::vector<double> situation_major_predictions(const std::vector<double>& per_situation,
                                                const std::vector<std::size_t>& counts) {
  require(counts.size() == per_situation.size(), "simulated predictions: one count per situation is needed");
  std::vector<double> out;
  for (std::size_t s = 0; s < counts.size(); ++s) out.insert(out.end(), counts[s], per_situation[s]);
  return out;
}

}  // namespace mlei::experiments
