#pragma once
// The prior combination (finite candidate sets, EI): no choice among the priors, but one GP whose
// mean is sum_p w_p P_p(x) + c, with w_p ~ N(1/P, s_w^2) and c ~ N(0, s_c^2) integrated out
// (Rasmussen & Williams 2.7, gp::GaussianProcess::with_basis). A prior's value at a candidate it
// does not know is its imputation (Prior::value_at), whose variance enters as sum_p E[w_p^2] v_p.
// s_w is dimensionless (1/P apart from the prior mean weight lets one prior carry the whole mean);
// s_c is in the models' unit. The policy run at a candidate is the one of the offering prior the
// data weigh most, with that prior's policy spread on top of the mixture's variance.
#include <memory>
#include <optional>

#include "mlei/gp/gaussian_process.hpp"
#include "mlei/selection/strategy.hpp"

namespace mlei::selection {

class Combine : public Strategy {
 public:
  explicit Combine(const Params& options);
  std::string name() const override { return "combine"; }
  void check(int num_priors, const acquisition::AcquisitionSpec& acquisition, bool gap_exact) const override;
  bool needs_candidates() const override { return true; }
  void prepare(const Problem& problem) override;
  void fit(const Problem& problem) override;
  void observe(const Problem& problem, const Observation& observation) override;
  search::SearchResult first_trial(const Problem& problem, const search::CandidateMask& offered,
                                   Rng rng) const override;
  search::SearchResult select(const Problem& problem, const Step& step, Vector& u) const override;
  std::unique_ptr<Strategy> clone() const override { return std::make_unique<Combine>(*this); }

  /// The mixture's GP: its prior values are the mixture's mean, its features every prior's value and 1.
  const gp::GaussianProcess& model() const { return *model_; }
  /// The mixture's weights now: their prior mean plus what the data moved (P + 1 values, the offset
  /// last).
  Vector weights() const;

 private:
  /// E[w_p^2] per prior, the factor of prior p's value's variance in the mixture's.
  Vector second_moments() const;

  double weight_std_, offset_std_;
  std::optional<gp::GaussianProcess> model_;
  Vector prior_weights_;  // P + 1: the weights' prior mean
  // Per candidate, set once and shared by the clones: the features (every prior's value, imputed
  // where the prior does not know it, then 1), the mixture's prior mean, the imputations' variance.
  std::shared_ptr<const Matrix> features_;
  std::shared_ptr<const Vector> mean_, variance_;
};

}  // namespace mlei::selection
