#include "mlei/gp/fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/core/interrupt.hpp"
#include "mlei/gp/marginal_likelihood.hpp"

namespace mlei::gp {

namespace {

// iRprop- ascent on f(theta, &gradient) over the parameters marked free; keeps and returns the best
// parameters seen.
template <class Objective>
FitSummary rprop(const Objective& f, Vector& theta, const Vector& lo, const Vector& hi,
                 const Eigen::Array<bool, Eigen::Dynamic, 1>& free, const FitOptions& o) {
  const Eigen::Index p = theta.size();
  Vector grad(p), prev_grad = Vector::Zero(p), delta = Vector::Constant(p, o.delta0);
  FitSummary summary;
  auto evaluate = [&] {
    double v = f(theta, &grad);
    grad = free.select(grad, 0.0);
    return v;
  };
  double value = evaluate();
  summary.initial_log_likelihood = value;
  Vector best_theta = theta;
  double best = value;
  constexpr int kWindow = 10;
  std::vector<double> best_history;  // relative_tolerance: [k] is the best before iteration k
  int it = 0;
  for (; it < o.iterations; ++it) {
    check_stop();  // an iteration of a large GP takes a few milliseconds: Ctrl-C is seen at once
    if (grad.cwiseAbs().maxCoeff() < o.gradient_tolerance) break;
    if (o.relative_tolerance > 0) {
      best_history.push_back(best);
      if (it >= kWindow) {
        const double gained = best - best_history[static_cast<std::size_t>(it - kWindow)];
        if (std::isfinite(best) && gained < o.relative_tolerance * std::max(1.0, std::abs(best))) break;
      }
    }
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
    value = evaluate();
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

// The objective of a set of GPs holding the same points: one MarginalLikelihood over all their
// residuals when they share their extra covariance (one factorisation per evaluation), else the sum
// of one per GP.
class SharedObjective {
 public:
  SharedObjective(const std::vector<GaussianProcess*>& gps, bool fit_noise) {
    const GaussianProcess& first = *gps.front();
    const bool same_extras = std::all_of(gps.begin(), gps.end(), [&](const GaussianProcess* g) {
      return g->extra_covariance() == first.extra_covariance();
    });
    if (same_extras) {
      Matrix R(first.size(), static_cast<Eigen::Index>(gps.size()));
      for (std::size_t j = 0; j < gps.size(); ++j) R.col(static_cast<Eigen::Index>(j)) = gps[j]->residuals();
      parts_.emplace_back(first.kernel().type(), first.points(), R, first.noise_variance(), fit_noise,
                          first.extra_covariance());
    } else {
      for (const GaussianProcess* g : gps)
        parts_.emplace_back(g->kernel().type(), g->points(), g->residuals(), g->noise_variance(), fit_noise,
                            g->extra_covariance());
    }
  }
  const std::vector<MarginalLikelihood>& parts() const { return parts_; }
  double operator()(const Vector& theta, Vector* gradient) const {
    if (parts_.size() == 1) return parts_.front().evaluate(theta, gradient);
    double value = 0;
    Vector g;
    if (gradient) gradient->setZero(theta.size());
    for (const MarginalLikelihood& f : parts_) {
      value += f.evaluate(theta, gradient ? &g : nullptr);
      if (gradient) *gradient += g;
    }
    return value;
  }

 private:
  std::vector<MarginalLikelihood> parts_;
};

FitSummary fit(const std::vector<GaussianProcess*>& gps, const FitOptions& o) {
  GaussianProcess& first = *gps.front();
  const int d = first.dim();
  const int n = first.size();
  for (const GaussianProcess* g : gps)
    require(g->size() == n && g->dim() == d, "shared fit: the GPs must hold the same points");
  const SharedObjective likelihood(gps, o.fit_noise);
  // With a Gamma(a, b) hyper-prior on each length scale l = e^theta: + (a - 1) theta - b e^theta.
  const auto objective = [&](const Vector& theta, Vector* gradient) {
    double value = likelihood(theta, gradient);
    if (o.length_scale_prior_shape > 0 && std::isfinite(value)) {
      const double a = o.length_scale_prior_shape, b = o.length_scale_prior_rate;
      for (int i = 0; i < d; ++i) {
        value += (a - 1) * theta[i] - b * std::exp(theta[i]);
        if (gradient) (*gradient)[i] += (a - 1) - b * std::exp(theta[i]);
      }
    }
    return value;
  };
  const int params = likelihood.parts().front().num_params();
  Vector lo = Vector::Constant(params, o.log_min), hi = Vector::Constant(params, o.log_max);
  Eigen::Array<bool, Eigen::Dynamic, 1> free = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(params, true);
  free[d] = o.fit_signal_variance;
  if (o.fit_noise) {
    lo[d + 1] = o.log_noise_min;
    hi[d + 1] = o.log_noise_max;
  }
  auto start_at = [&](const Vector& kernel_log_params) {
    Vector theta(params);
    theta.head(d + 1) = kernel_log_params;
    if (o.fit_noise) theta[d + 1] = std::log(std::max(first.noise_variance(), std::exp(o.log_noise_min)));
    // A fixed sigma_f is not clamped: it stays what the caller set.
    Vector clamped = theta.cwiseMax(lo).cwiseMin(hi);
    clamped[d] = o.fit_signal_variance ? clamped[d] : theta[d];
    return clamped;
  };
  Vector initial = initial_log_params(d, o);
  if (!o.fit_signal_variance) initial[d] = first.kernel().log_params()[d];
  std::vector<Vector> starts{o.warm_start ? first.kernel().log_params() : initial};
  if (o.warm_start && o.restart_from_initial) starts.push_back(initial);

  FitSummary summary;
  Vector best_theta;
  for (std::size_t s = 0; s < starts.size(); ++s) {
    Vector theta = start_at(starts[s]);
    const FitSummary run = rprop(objective, theta, lo, hi, free, o);
    if (s == 0) summary.initial_log_likelihood = run.initial_log_likelihood;
    if (s == 0 || run.final_log_likelihood > summary.final_log_likelihood) {
      summary.final_log_likelihood = run.final_log_likelihood;
      summary.iterations = run.iterations;
      best_theta = theta;
    }
  }
  const double noise = likelihood.parts().front().noise_variance(best_theta);
  for (GaussianProcess* gp : gps) gp->set_hyperparameters(best_theta.head(d + 1), noise);
  return summary;
}

}  // namespace

Vector initial_log_params(int dim, const FitOptions& o) {
  require(o.initial_length_scale > 0 && std::isfinite(o.initial_length_scale) && o.initial_signal_std > 0 &&
              std::isfinite(o.initial_signal_std),
          "GP fit: initial_length_scale and initial_signal_std must be positive");
  Vector theta(dim + 1);
  theta.head(dim).setConstant(std::log(o.initial_length_scale));
  theta[dim] = std::log(o.initial_signal_std);
  return theta;
}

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
