#include "mlei/acquisition/prior_selection.hpp"

#include <map>

#include "mlei/core/error.hpp"

namespace mlei::acquisition {

PriorSelection parse_prior_selection(const std::string& name) {
  if (name == "mlei") return PriorSelection::kMlei;
  if (name == "fixed") return PriorSelection::kFixed;
  if (name == "random") return PriorSelection::kRandom;
  if (name == "average") return PriorSelection::kAverage;
  if (name == "combine") return PriorSelection::kCombine;
  throw InputError("unknown prior selection '" + name + "' (expected mlei, fixed, random, average or combine)");
}

std::string to_string(PriorSelection s) {
  switch (s) {
    case PriorSelection::kMlei: return "mlei";
    case PriorSelection::kFixed: return "fixed";
    case PriorSelection::kRandom: return "random";
    case PriorSelection::kAverage: return "average";
    case PriorSelection::kCombine: return "combine";
  }
  return "?";
}

std::vector<double> pool_log_likelihoods(const std::vector<double>& log_likelihoods, const std::vector<int>& groups) {
  if (groups.empty()) return log_likelihoods;
  require(groups.size() == log_likelihoods.size(), "prior selection: one group per prior is needed");
  std::map<int, double> sums;
  for (std::size_t p = 0; p < groups.size(); ++p) sums[groups[p]] += log_likelihoods[p];
  std::vector<double> pooled(groups.size());
  for (std::size_t p = 0; p < groups.size(); ++p) pooled[p] = sums[groups[p]];
  return pooled;
}

PriorChoice choose_priors(PriorSelection selection, const std::vector<double>& log_likelihoods, int fixed_prior,
                          Rng& rng) {
  const int m = static_cast<int>(log_likelihoods.size());
  require(m > 0, "prior selection: no prior given");
  PriorChoice choice;
  switch (selection) {
    case PriorSelection::kMlei:
    case PriorSelection::kAverage:
    case PriorSelection::kCombine:  // every prior is in the mixture
      for (int p = 0; p < m; ++p) {
        choice.priors.push_back(p);
        choice.log_weights.push_back(log_likelihoods[p]);
      }
      break;
    case PriorSelection::kFixed:
      require(fixed_prior >= 0 && fixed_prior < m, "prior selection: fixed prior " + std::to_string(fixed_prior) +
                                                       " is not one of the " + std::to_string(m) + " priors");
      choice.priors = {fixed_prior};
      choice.log_weights = {0.0};
      break;
    case PriorSelection::kRandom:
      choice.priors = {static_cast<int>(rng.index(static_cast<std::size_t>(m)))};
      choice.log_weights = {0.0};
      break;
  }
  return choice;
}

}  // namespace mlei::acquisition
