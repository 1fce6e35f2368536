// Bayesian model averaging over the priors (finite candidate sets): a candidate's EI averaged over
// the priors that know it, each weighted by its (pooled) likelihood, i.e. the EI under the model
// average of the priors' GPs; the policy run there is the one of the prior with the largest
// weighted EI. MLEI takes the maximum over the priors where this takes the mean.
#include "mlei/core/error.hpp"
#include "mlei/selection/registry.hpp"

namespace mlei::selection {
namespace {

class Average : public Strategy {
 public:
  std::string name() const override { return "average"; }
  void check(int, const acquisition::AcquisitionSpec& acquisition, bool) const override {
    require(acquisition.kind != acquisition::AcquisitionKind::kUcb,
            "BO: model averaging averages EI; it cannot be used with UCB");
  }
  bool needs_candidates() const override { return true; }
  // The reward expected when every prior is as likely: the candidate of the best mean value.
  search::SearchResult first_trial(const Problem& problem, const search::CandidateMask& offered, Rng) const override {
    return mean_value_first_trial(problem, every_prior(std::vector<double>(problem.num_priors, 0.0)), offered);
  }
  search::SearchResult select(const Problem& problem, const Step& step, Vector&) const override {
    return problem.candidates->maximize_average(step.models, every_prior(step.log_weights), problem.acquisition,
                                                *step.offered, problem.threads, *problem.policy_groups);
  }
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<Average>(*this); }
};

}  // namespace

StrategyInfo average_strategy() {
  return {"average",
          "EI averaged over the priors by their likelihoods (model averaging; finite candidates)",
          {},
          [](const Params&) { return std::make_unique<Average>(); }};
}

}  // namespace mlei::selection
