#include "mlei/gp/fit.hpp"

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/gp/marginal_likelihood.hpp"

namespace mlei::gp {

namespace {

// iRprop- ascent on f; keeps and returns the best parameters seen.
FitSummary rprop(const MarginalLikelihood& f, Vector& theta, const Vector& lo, const Vector& hi,
                 const FitOptions& o) {
  const Eigen::Index p = theta.size();
  Vector grad(p), prev_grad = Vector::Zero(p), delta = Vector::Constant(p, o.delta0);
  FitSummary summary;
  double value = f.evaluate(theta, &grad);
  summary.initial_log_likelihood = value;
  Vector best_theta = theta;
  double best = value;
  int it = 0;
  for (; it < o.iterations; ++it) {
    if (grad.cwiseAbs().maxCoeff() < o.gradient_tolerance) break;
    for (Eigen::Index i = 0; i < p; ++i) {
      double s = grad[i] * prev_grad[i];
      if (s > 0) {
        delta[i] = std::min(delta[i] * o.eta_plus, o.delta_max);
      } else if (s < 0) {
        delta[i] = std::max(delta[i] * o.eta_minus, o.delta_min);
        grad[i] = 0;
      }
      theta[i] = std::clamp(theta[i] + (grad[i] > 0 ? 1.0 : grad[i] < 0 ? -1.0 : 0.0) * delta[i], lo[i], hi[i]);
    }
    prev_grad = grad;
    value = f.evaluate(theta, &grad);
    if (value > best) {
      best = value;
      best_theta = theta;
    }
  }
  theta = best_theta;
  summary.final_log_likelihood = best;
  summary.iterations = it;
  return summary;
}

FitSummary fit(const std::vector<GaussianProcess*>& gps, const FitOptions& o) {
  GaussianProcess& first = *gps.front();
  const int d = first.dim();
  const int n = first.size();
  Matrix R(n, static_cast<Eigen::Index>(gps.size()));
  for (std::size_t j = 0; j < gps.size(); ++j) {
    require(gps[j]->size() == n && gps[j]->dim() == d, "shared fit: the GPs must hold the same points");
    R.col(static_cast<Eigen::Index>(j)) = gps[j]->residuals();
  }
  MarginalLikelihood f(first.kernel().type(), first.points(), R, first.noise_variance(), o.fit_noise);
  Vector theta(f.num_params());
  theta.head(d + 1) = o.warm_start ? first.kernel().log_params() : Vector::Zero(d + 1);
  Vector lo = Vector::Constant(theta.size(), o.log_min), hi = Vector::Constant(theta.size(), o.log_max);
  if (o.fit_noise) {
    theta[d + 1] = std::log(std::max(first.noise_variance(), std::exp(o.log_noise_min)));
    lo[d + 1] = o.log_noise_min;
    hi[d + 1] = o.log_noise_max;
  }
  theta = theta.cwiseMax(lo).cwiseMin(hi);
  FitSummary summary = rprop(f, theta, lo, hi, o);
  double noise = f.noise_variance(theta);
  for (GaussianProcess* gp : gps) gp->set_hyperparameters(theta.head(d + 1), noise);
  return summary;
}

}  // namespace

FitSummary fit_hyperparameters(GaussianProcess& gp, const FitOptions& options) {
  if (gp.size() == 0) return {};
  return fit({&gp}, options);
}

FitSummary fit_shared_hyperparameters(std::vector<GaussianProcess*> gps, const FitOptions& options) {
  require(!gps.empty(), "shared fit: no GP given");
  if (gps.front()->size() == 0) return {};
  return fit(gps, options);
}

}  // namespace mlei::gp
