#pragma once
// The record of a BO run: one entry per observation, in order.
#include <vector>

#include "mlei/core/types.hpp"

namespace mlei::bo {

struct TraceEntry {
  int iteration = 0;  ///< 1-based episode number
  Vector x;
  double reward = 0;
  double best_reward = 0;  ///< best so far, this one included
  int prior = -1;          ///< prior that chose x; -1 for random trials or points not asked for
  long candidate = -1;
  double acquisition = 0;
  double score = 0;
  std::vector<double> log_likelihoods;
  bool random = false;
  bool repeat = false;  ///< an evaluated (prior, candidate) pair proposed again (all new ones exhausted)
  double ask_seconds = 0;
};

using Trace = std::vector<TraceEntry>;

}  // namespace mlei::bo
