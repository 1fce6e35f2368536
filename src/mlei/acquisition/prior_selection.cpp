#include "mlei/acquisition/prior_selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "mlei/core/error.hpp"

namespace mlei::acquisition {

PriorSelection parse_prior_selection(const std::string& name) {
  if (name == "mlei") return PriorSelection::kMlei;
  if (name == "fixed") return PriorSelection::kFixed;
  if (name == "random") return PriorSelection::kRandom;
  if (name == "average") return PriorSelection::kAverage;
  if (name == "combine") return PriorSelection::kCombine;
  if (name == "sample") return PriorSelection::kSample;
  throw InputError("unknown prior selection '" + name + "' (expected mlei, fixed, random, average, combine or sample)");
}

std::string to_string(PriorSelection s) {
  switch (s) {
    case PriorSelection::kMlei: return "mlei";
    case PriorSelection::kFixed: return "fixed";
    case PriorSelection::kRandom: return "random";
    case PriorSelection::kAverage: return "average";
    case PriorSelection::kCombine: return "combine";
    case PriorSelection::kSample: return "sample";
  }
  return "?";
}

GroupPooling parse_group_pooling(const std::string& name) {
  if (name == "sum") return GroupPooling::kSum;
  if (name == "mean") return GroupPooling::kMean;
  throw InputError("unknown group pooling '" + name + "' (expected sum or mean)");
}

std::string to_string(GroupPooling pooling) { return pooling == GroupPooling::kSum ? "sum" : "mean"; }

std::vector<double> pool_log_likelihoods(const std::vector<double>& log_likelihoods, const std::vector<int>& groups,
                                         GroupPooling pooling) {
  if (groups.empty()) return log_likelihoods;
  require(groups.size() == log_likelihoods.size(), "prior selection: one group per prior is needed");
  std::map<int, double> sums;
  std::map<int, int> counts;
  for (std::size_t p = 0; p < groups.size(); ++p) sums[groups[p]] += log_likelihoods[p], ++counts[groups[p]];
  std::vector<double> pooled(groups.size());
  for (std::size_t p = 0; p < groups.size(); ++p)
    pooled[p] = pooling == GroupPooling::kSum ? sums[groups[p]] : sums[groups[p]] / counts[groups[p]];
  return pooled;
}

namespace {

// The priors of one group, drawn with probability proportional to the mean likelihood of its
// priors (log-sum-exp throughout, so that likelihoods of e^-700 still compare).
PriorChoice sample_group(const std::vector<double>& log_likelihoods, const std::vector<int>& groups, Rng& rng) {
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
  PriorChoice choice;
  for (int p : chosen->second) {
    choice.priors.push_back(p);
    choice.log_weights.push_back(log_likelihoods[static_cast<std::size_t>(p)]);
  }
  return choice;
}

}  // namespace

PriorChoice choose_priors(PriorSelection selection, const std::vector<double>& log_likelihoods, int fixed_prior,
                          Rng& rng, const std::vector<int>& groups) {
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
    case PriorSelection::kSample:
      choice = sample_group(log_likelihoods, groups, rng);
      break;
  }
  return choice;
}

}  // namespace mlei::acquisition
