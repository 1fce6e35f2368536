#pragma once
// What the prior-selection rules (selection/) share below the search: the priors a step searches
// with their log weights, and how a group's log-likelihoods make the group's.
#include <string>
#include <vector>

namespace mlei::acquisition {

/// The priors an iteration optimises over, each with the log weight added to its log EI.
struct PriorChoice {
  std::vector<int> priors;
  std::vector<double> log_weights;
};

/// How the log-likelihoods of a group's priors make the group's.
enum class GroupPooling {
  /// Their sum: the product of the likelihoods, the evidence for the group's situation when each of
  /// its priors is an independent witness of it (maps told only their own values).
  kSum,
  /// Their mean: the group is one model seen through its priors. When every prior of a group is
  /// told the same predictions (a situation's simulated distance for each gait), its priors' GPs
  /// hold the same data, and the sum would count that evidence once per prior.
  kMean,
};
/// "sum" / "mean"; throws InputError on anything else.
GroupPooling parse_group_pooling(const std::string& name);
std::string to_string(GroupPooling pooling);

/// Each prior's log-likelihood replaced by its group's (groups[p]; empty: returned unchanged), the
/// sum or the mean over the group's priors: a map whose gait failed then counts against the maps of
/// the same situation that were not tried yet.
std::vector<double> pool_log_likelihoods(const std::vector<double>& log_likelihoods, const std::vector<int>& groups,
                                         GroupPooling pooling = GroupPooling::kSum);

}  // namespace mlei::acquisition
