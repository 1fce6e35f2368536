#pragma once
// What the optimiser proposes (Suggestion) and the record of a run: one TraceEntry per
// observation, in order, holding the suggestion it answered.
#include <vector>

#include "mlei/core/types.hpp"

namespace mlei::bo {

struct Suggestion {
  Vector x;                ///< the point to evaluate, in the space's own units
  int prior = -1;          ///< the prior whose acquisition chose x; -1 for a random initial trial
  long candidate = -1;     ///< index in the candidate set (finite searches), else -1
  double acquisition = 0;  ///< log EI (or UCB) of x under that prior; the prior's value for a prior-best first trial
  double score = 0;        ///< acquisition + the prior's log weight (MLEI: w x its log-likelihood, or its group's)
  std::vector<double> log_likelihoods;  ///< every prior's log-likelihood (empty for random trials)
  /// With a gap prior (Options::gap) of several values: every prior's posterior mean gap, in the
  /// models' unit (Optimizer::reward_unit()); empty otherwise and for random and first trials.
  std::vector<double> gap_stds;
  bool random = false;
  bool repeat = false;  ///< every new pair was exhausted: an evaluated one was proposed again
  double seconds = 0;   ///< wall time of ask()
};

/// An observation, with the suggestion it answered (its fields stay at their defaults for a point
/// told without being asked for, except x).
struct TraceEntry : Suggestion {
  int iteration = 0;  ///< 1-based episode number
  double reward = 0;
  double best_reward = 0;  ///< best so far, this one included
};

using Trace = std::vector<TraceEntry>;

}  // namespace mlei::bo
