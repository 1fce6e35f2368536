#include "mlei/bo/gap_prior.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mlei/core/error.hpp"
#include "mlei/core/log_sum_exp.hpp"

namespace mlei::bo {

GapPrior GapPrior::learned() { return GapPrior{{0.0, 0.25, 0.5, 1.0, 2.0}, {}}; }

void GapPrior::validate() const {
  require(!stds.empty(), "BO: the gap prior needs at least one value (0: every prior exact)");
  for (std::size_t k = 0; k < stds.size(); ++k) {
    require(std::isfinite(stds[k]) && stds[k] >= 0,
            "BO: gap value " + std::to_string(stds[k]) + " must be finite and >= 0");
    if (k > 0)
      require(stds[k] > stds[k - 1], "BO: the gap values must be increasing (" + std::to_string(stds[k - 1]) +
                                         " then " + std::to_string(stds[k]) + ")");
  }
  require(weights.empty() || weights.size() == stds.size(), "BO: the gap prior has " + std::to_string(weights.size()) +
                                                                " weights for " + std::to_string(stds.size()) +
                                                                " values");
  for (double w : weights)
    require(std::isfinite(w) && w > 0, "BO: gap weight " + std::to_string(w) + " must be finite and > 0");
}

std::vector<double> GapPrior::log_weights() const {
  const std::size_t K = stds.size();
  if (weights.empty()) return std::vector<double>(K, K == 1 ? 0.0 : -std::log(static_cast<double>(K)));
  double total = 0;
  for (double w : weights) total += w;
  std::vector<double> out;
  for (double w : weights) out.push_back(std::log(w / total));
  return out;
}

GapPosterior integrate_gap(const GapPrior& prior, const std::vector<double>& log_likelihoods) {
  require(log_likelihoods.size() == prior.stds.size(), "BO: one log-likelihood per gap value is needed");
  const std::vector<double> log_pi = prior.log_weights();
  std::vector<double> joint(log_pi.size());
  for (std::size_t k = 0; k < joint.size(); ++k) joint[k] = log_pi[k] + log_likelihoods[k];
  GapPosterior post;
  post.log_marginal = log_sum_exp(joint);
  for (std::size_t k = 0; k < joint.size(); ++k) {
    // Every value impossible (-inf everywhere): the posterior stays the prior.
    const double w = std::isfinite(post.log_marginal) ? joint[k] - post.log_marginal : log_pi[k];
    post.log_weights.push_back(w);
    post.mean_std += std::exp(w) * prior.stds[k];
  }
  return post;
}

}  // namespace mlei::bo
