#include "mlei/selection/combine.hpp"

#include <cmath>
#include <limits>

#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/selection/registry.hpp"

namespace mlei::selection {

Combine::Combine(const Params& options)
    : weight_std_(options.at("combination_weight_std").get<double>()),
      offset_std_(options.at("combination_offset_std").get<double>()) {
  require(std::isfinite(weight_std_) && weight_std_ >= 0 && std::isfinite(offset_std_) && offset_std_ >= 0,
          "BO: combination_weight_std and combination_offset_std must be finite and >= 0");
}

void Combine::check(int, const acquisition::AcquisitionSpec& acquisition, bool gap_exact) const {
  require(acquisition.kind != acquisition::AcquisitionKind::kUcb,
          "BO: the prior combination is searched by EI; it cannot be used with UCB");
  require(gap_exact, "BO: the prior combination has no per-prior gap; use gap = exact with selection 'combine'");
}

void Combine::prepare(const Problem& problem) {
  const Matrix& values = problem.candidates->prior_values();
  const search::CandidateMask& known = problem.candidates->known();
  const Eigen::Index N = values.rows(), P = values.cols();
  const auto& priors = *problem.priors;
  Matrix features(N, P + 1);
  features.leftCols(P) = values;
  features.col(P).setOnes();
  // The mixture needs every prior at every candidate: where a prior does not know one (a map's
  // empty cell), its imputation and that imputation's variance.
  Matrix imputation_variance = Matrix::Zero(N, P);
  const double unit = problem.unit;
  parallel_for(priors.size(), problem.threads, [&](std::size_t p) {
    const auto j = static_cast<Eigen::Index>(p);
    for (Eigen::Index i = 0; i < N; ++i) {
      if (known(i, j)) continue;
      const prior::PriorValue v = priors[p]->value_at(problem.candidate_points->col(i));
      require(std::isfinite(v.value) && std::isfinite(v.variance) && v.variance >= 0,
              "BO: prior '" + priors[p]->name() + "' is not finite at candidate " + std::to_string(i));
      features(i, j) = v.value / unit;
      imputation_variance(i, j) = v.variance / (unit * unit);
    }
  });
  prior_weights_ = Vector::Constant(P + 1, 1.0 / static_cast<double>(P));
  prior_weights_[P] = 0;
  mean_ = std::make_shared<const Vector>(features * prior_weights_);
  variance_ = std::make_shared<const Vector>(imputation_variance * second_moments());
  features_ = std::make_shared<const Matrix>(std::move(features));
  Vector basis = Vector::Constant(P + 1, weight_std_ * weight_std_);
  basis[P] = offset_std_ * offset_std_;
  const int dim = static_cast<int>(problem.candidate_points->rows());
  model_.emplace(
      gp::GaussianProcess::with_basis(gp::Kernel(problem.kernel, dim), problem.noise_variance, std::move(basis)));
  model_->set_hyperparameters(gp::initial_log_params(dim, problem.fit), problem.noise_variance);
}

// Var(w_p P_p) from an uncertain P_p, with w_p independent of it, is E[w_p^2] v_p.
Vector Combine::second_moments() const {
  const Eigen::Index P = prior_weights_.size() - 1;
  return (prior_weights_.head(P).array().square() + weight_std_ * weight_std_).matrix();
}

Vector Combine::weights() const { return prior_weights_ + model_->basis_weight_shift(); }

void Combine::fit(const Problem& problem) { gp::fit_hyperparameters(*model_, problem.fit); }

void Combine::observe(const Problem& problem, const Observation& o) {
  // The mixture models a candidate, not one policy: the policy run differs from it by the spread of
  // policies within a candidate (the running prior's, or their mean for an unasked point), unless
  // every prior's value of that very policy was told.
  const std::vector<double>& spread = *problem.policy_spread;
  double spread2 = 0;
  if (!o.all_predicted && !spread.empty()) {
    if (o.asked_prior >= 0)
      spread2 = std::pow(spread[static_cast<std::size_t>(o.asked_prior)], 2);
    else
      for (double s : spread) spread2 += s * s / static_cast<double>(spread.size());
  }
  Vector features(o.values.size() + 1);
  features << o.values, 1.0;
  model_->add(o.u, o.reward, features.dot(prior_weights_),
              second_moments().dot(o.variances) + spread2 / (problem.unit * problem.unit), features);
}

search::SearchResult Combine::first_trial(const Problem& problem, const search::CandidateMask& offered, Rng) const {
  // The mixture's mean (the priors' average), run with the policy of the most optimistic prior.
  const Matrix& values = problem.candidates->prior_values();
  search::SearchResult r;
  double best = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < values.rows(); ++i) {
    int runner = -1;
    for (int p = 0; p < problem.num_priors; ++p)
      if (offered(i, p) && (runner < 0 || values(i, p) > values(i, runner))) runner = p;
    if (runner >= 0 && (r.candidate < 0 || (*mean_)[i] > best)) {
      best = (*mean_)[i];
      r.prior = runner;
      r.candidate = static_cast<long>(i);
    }
  }
  r.acquisition = r.score = best;
  return r;
}

search::SearchResult Combine::select(const Problem& problem, const Step& step, Vector&) const {
  const std::vector<double>& spread = *problem.policy_spread;
  Vector policy_variance = Vector::Zero(problem.num_priors);
  for (std::size_t p = 0; p < spread.size(); ++p)
    policy_variance[static_cast<Eigen::Index>(p)] = std::pow(spread[p] / problem.unit, 2);
  return problem.candidates->maximize_combined(*model_, *mean_, *features_, *variance_,
                                               weights().head(problem.num_priors), policy_variance, problem.acquisition,
                                               *step.offered, problem.threads);
}

StrategyInfo combine_strategy() {
  return {"combine",
          "EI under one GP whose mean is a weighted sum of the priors, the weights integrated out (finite "
          "candidates)",
          {{"combination_weight_std", 0.5,
            "selection=combine: sd s_w of each prior's weight w_p ~ N(1/P, s_w^2), integrated out"},
           {"combination_offset_std", 0.5,
            "selection=combine: sd of the mixture's offset c ~ N(0, s_c^2), in reward_unit"}},
          [](const Params& p) { return std::make_unique<Combine>(p); }};
}

}  // namespace mlei::selection
