#pragma once
// How far each prior is trusted: the hyper-prior of a prior's gap and its integration.
//
// A prior made in a simulator (a map, a simulated prediction told with a trial) predicts each
// policy's reward on the robot up to an error of that policy's own: y = P(x) + f(x) + e with
// e ~ N(0, delta^2) (gp::GaussianProcess's gap variance), f the smooth residual the GP models.
// delta is the gap between the simulator and the system; nobody knows it before the robot runs.
// The optimiser puts a discrete hyper-prior on it, a few values delta_k with probabilities pi_k,
// shares delta within a likelihood group (the maps of one situation are one simulator, so one
// gap), and integrates it out:
//   p(y | group)             = sum_k pi_k p(y | group, delta_k)              (the marginal likelihood)
//   p(delta_k | y, group)    = pi_k p(y | group, delta_k) / p(y | group)     (what the trials learned)
//   EI of a prior at x       = sum_k p(delta_k | y, group) EI_k(x)           (EI is linear in the
//                                                                             predictive distribution)
// so MLEI's EI x likelihood of a prior is sum_k pi_k p(y | group, delta_k) EI_k(x). A prior whose
// predictions are exact keeps its mass on delta = 0 and is trusted fully; one that mispredicts moves
// its mass to larger gaps, which costs it less likelihood than an exact model would and makes its
// predictions count for less, without anybody setting a number for the robot at hand.
#include <vector>

namespace mlei::bo {

struct GapPrior {
  /// The gap standard deviations the hyper-prior puts mass on (>= 0, increasing), in the models'
  /// reward unit (bo::Options::reward_unit: with kPriorSpread, multiples of the priors' spread).
  std::vector<double> stds{0.0};
  /// Their prior probabilities, one per value (any positive scale; empty: uniform).
  std::vector<double> weights;
  /// Regression to the mean (gp::PriorShrinkage): under gap value delta each prior's values are
  /// shrunk toward their mean by V / (V + delta^2), V the variance of its values over the
  /// candidates, and the gap is V delta^2 / (V + delta^2). Off (false): a value is the prior's mean
  /// whatever the gap, as in the model above. Needs a finite candidate set.
  bool shrink = false;

  /// The paper's model: every prior exact up to its GP (the single value 0).
  static GapPrior exact() { return GapPrior{}; }
  /// mlei's default (docs/trust.md): 0, 0.25, 0.5, 1 and 2 prior spreads, uniform.
  static GapPrior learned();

  bool is_exact() const { return stds.size() == 1 && stds.front() == 0; }
  int size() const { return static_cast<int>(stds.size()); }
  /// log pi_k, normalised to sum to one.
  std::vector<double> log_weights() const;
  /// Throws InputError naming what is wrong (empty, negative, not increasing, a weight count
  /// that differs, a weight <= 0 or not finite).
  void validate() const;
  bool operator==(const GapPrior&) const = default;
};

/// One group's gap after the trials.
struct GapPosterior {
  double log_marginal = 0;          ///< log sum_k pi_k p(y | delta_k)
  std::vector<double> log_weights;  ///< log p(delta_k | y), normalised
  double mean_std = 0;              ///< the posterior mean of delta
};

/// Integrates delta out of `log_likelihoods` (one per value of the prior: log p(y | delta_k)).
/// Exact for the discrete hyper-prior; finite however small the likelihoods (log-sum-exp). With a
/// single value the marginal is that log-likelihood, bit for bit.
GapPosterior integrate_gap(const GapPrior& prior, const std::vector<double>& log_likelihoods);

}  // namespace mlei::bo
