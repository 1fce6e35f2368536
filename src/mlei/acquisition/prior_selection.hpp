#pragma once
// How a BO iteration chooses among its priors (paper section III and IV-A):
//  - MLEI: every prior, weighted by its likelihood: maximise log EI_p(x) + log p(data | P_p)
//    over x and p (eq. 10-11);
//  - a fixed prior: EI under one prior (EI with the zero / constant / flat-ground prior);
//  - a random prior: EI under a prior drawn uniformly at each iteration;
//  - model averaging (finite candidate sets): the EI of a candidate averaged over the priors that
//    know it, each weighted by its (pooled) likelihood, i.e. the EI under the Bayesian model
//    average of the priors' GPs; the policy run there is the one of the prior with the largest
//    weighted EI. MLEI takes the max over the priors where this takes the mean;
//  - posterior sampling: a prior group (a situation's maps, likelihood_groups; each prior alone
//    without groups) drawn with the probability its likelihood gives it under a uniform prior
//    over the groups, then MLEI among its priors. It separates which situation to try from how
//    much a map promises: MLEI's maximum over every prior otherwise runs the most optimistic
//    maps until their own failures lower their likelihood;
//  - prior combination (finite candidate sets): no choice at all, but one GP whose mean is a
//    weighted sum of every prior plus an offset, the weights integrated out (bo::Optimizer's
//    combined model, gp::GaussianProcess::with_basis); the policy run at a candidate is the one of
//    the prior the data weigh most.
#include <string>
#include <vector>

#include "mlei/core/random.hpp"

namespace mlei::acquisition {

enum class PriorSelection { kMlei, kFixed, kRandom, kAverage, kCombine, kSample };

/// "mlei" / "fixed" / "random" / "average" / "combine" / "sample"; throws InputError on anything else.
PriorSelection parse_prior_selection(const std::string& name);
std::string to_string(PriorSelection s);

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

/// `log_likelihoods` has one entry per prior. Fixed uses `fixed_prior`; Random and Sample draw
/// from rng. Sample draws a group of `groups` (one per prior; empty: each prior its own) with
/// probability proportional to the mean of its priors' likelihoods, and returns its priors.
PriorChoice choose_priors(PriorSelection selection, const std::vector<double>& log_likelihoods, int fixed_prior,
                          Rng& rng, const std::vector<int>& groups = {});

}  // namespace mlei::acquisition
