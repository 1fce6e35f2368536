// MLEI (paper eq. 10-11): every prior, weighted by its likelihood; the step maximises
// log EI_p(x) + log p(data | P_p) over the points x and the priors p.
#include "mlei/core/error.hpp"
#include "mlei/selection/registry.hpp"

namespace mlei::selection {
namespace {

class Mlei : public ChoiceStrategy {
 public:
  explicit Mlei(const Params& p) : policy_mixture_(p.at("policy_mixture").get<bool>()) {}
  std::string name() const override { return "mlei"; }
  void check(int, const acquisition::AcquisitionSpec& acquisition, bool) const override {
    require(acquisition.kind != acquisition::AcquisitionKind::kUcb,
            "BO: MLEI multiplies EI by the likelihood; it cannot be used with UCB");
  }
  search::SearchResult select(const Problem& problem, const Step& step, Vector& u) const override {
    // Over policy groups, a group of priors predicting the same policies is one prior: their
    // mixture by likelihood (acquisition::GroupPooling does not enter).
    if (problem.finite() && !problem.policy_groups->empty() && policy_mixture_)
      return problem.candidates->maximize_average(step.models, every_prior(step.log_weights), problem.acquisition,
                                                  *step.offered, problem.threads, *problem.policy_groups, false);
    return ChoiceStrategy::select(problem, step, u);
  }
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<Mlei>(*this); }

  acquisition::PriorChoice choose(const Problem&, const std::vector<double>& log_weights, Rng&) const override {
    return every_prior(log_weights);
  }

 private:
  bool policy_mixture_;
};

}  // namespace

StrategyInfo mlei_strategy() {
  return {"mlei",
          "EI x likelihood over every prior (the paper's MLEI)",
          {{"policy_mixture", true,
            "MLEI with policy_groups: a group is one prior, the mixture of its members by likelihood (false: each "
            "member on its own)"}},
          [](const Params& p) { return std::make_unique<Mlei>(p); }};
}

}  // namespace mlei::selection
