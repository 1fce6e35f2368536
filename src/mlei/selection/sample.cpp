// Posterior sampling: a prior group (likelihood_groups, e.g. a situation's maps; each prior alone
// without groups) drawn with the probability its likelihood gives it under a uniform prior over
// the groups, then MLEI among its priors. It separates which situation to try from how much a map
// promises: MLEI's maximum over every prior otherwise runs the most optimistic maps until their own
// failures lower their likelihood.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "mlei/core/error.hpp"
#include "mlei/selection/registry.hpp"

namespace mlei::selection {
namespace {

// The priors of one group, drawn with probability proportional to the mean likelihood of its
// priors (log-sum-exp throughout, so that likelihoods of e^-700 still compare).
acquisition::PriorChoice sample_group(const std::vector<double>& log_likelihoods, const std::vector<int>& groups,
                                      Rng& rng) {
  require(groups.empty() || groups.size() == log_likelihoods.size(), "prior selection: one group per prior is needed");
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  for (double l : log_likelihoods)
    require(!std::isnan(l) && l != -kNone, "prior selection: a log-likelihood is NaN or +infinite");
  std::map<int, std::vector<int>> members;
  for (std::size_t p = 0; p < log_likelihoods.size(); ++p)
    members[groups.empty() ? static_cast<int>(p) : groups[p]].push_back(static_cast<int>(p));
  std::vector<double> log_mass;  // per group, in the order of the group ids: log of the mean likelihood
  for (const auto& [group, priors] : members) {
    double top = kNone;
    for (int p : priors) top = std::max(top, log_likelihoods[static_cast<std::size_t>(p)]);
    double sum = 0;
    if (top > kNone)
      for (int p : priors) sum += std::exp(log_likelihoods[static_cast<std::size_t>(p)] - top);
    log_mass.push_back(top > kNone ? top + std::log(sum / static_cast<double>(priors.size())) : kNone);
  }
  const double top = *std::max_element(log_mass.begin(), log_mass.end());
  std::vector<double> mass;  // relative to the likeliest group; every group impossible: all alike
  for (double l : log_mass) mass.push_back(top > kNone ? std::exp(l - top) : 1.0);
  double u = rng.uniform() * std::accumulate(mass.begin(), mass.end(), 0.0);
  auto chosen = members.begin();
  for (std::size_t g = 0; g + 1 < mass.size() && u >= mass[g]; ++g, ++chosen) u -= mass[g];
  acquisition::PriorChoice choice;
  for (int p : chosen->second) {
    choice.priors.push_back(p);
    choice.log_weights.push_back(log_likelihoods[static_cast<std::size_t>(p)]);
  }
  return choice;
}

class Sample : public ChoiceStrategy {
 public:
  std::string name() const override { return "sample"; }
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<Sample>(*this); }

  acquisition::PriorChoice choose(const Problem& problem, const std::vector<double>& log_weights,
                                  Rng& rng) const override {
    return sample_group(log_weights, *problem.likelihood_groups, rng);
  }
};

}  // namespace

StrategyInfo sample_strategy() {
  return {"sample",
          "a likelihood group drawn by its likelihood at each trial, then MLEI among its priors",
          {},
          [](const Params&) { return std::make_unique<Sample>(); }};
}

}  // namespace mlei::selection
