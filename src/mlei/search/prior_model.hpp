#pragma once
// A prior's model as the inner optimisers see it: one GP, or a mixture of GPs that hold the same
// data under different hyper-parameters (bo::GapPrior's gap values), each with its posterior
// weight. The mixture's EI is sum_k w_k EI_k(x), EI being linear in the predictive distribution,
// so its log is log-sum-exp_k(log w_k + log EI_k(x)); with one GP of weight 1 it is that GP's log EI.
#include <vector>

#include "mlei/gp/gaussian_process.hpp"

namespace mlei::search {

struct PriorModel {
  std::vector<const gp::GaussianProcess*> components;
  std::vector<double> log_weights;  ///< one per component, normalised (log 1 = 0 for a single GP)

  /// The first component: every component holds the same observations (points, rewards).
  const gp::GaussianProcess& data() const { return *components.front(); }
};

/// One single-GP model per GP.
std::vector<PriorModel> single_models(const std::vector<const gp::GaussianProcess*>& gps);

}  // namespace mlei::search
