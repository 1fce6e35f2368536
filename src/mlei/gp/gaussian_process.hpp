#pragma once
// A Gaussian process whose mean function is a prior (paper eq. 1-6): it models the residuals
// r = y - P(x) with a zero-mean GP, so
//   mu(x)      = P(x) + k^T K^-1 r
//   sigma^2(x) = k(x, x) - k^T K^-1 k,     K = gram(X) + sigma_n^2 I + diag(v).
// v_i is an extra variance of observation i, for a prior whose value there is uncertain (a map's
// value imputed at a cell it does not fill): the residual there is then trusted less, in the
// posterior and in the likelihood. It is 0 for a prior that knows its value.
//
// Prior scaling (optional, Rasmussen & Williams section 2.7, explicit basis functions): the prior
// enters as a P(x) + b + g(x) with a ~ N(1, s_a^2) and b ~ N(0, s_b^2) integrated out, i.e. the
// same mean P(x) with the covariance k(x, x') + s_a^2 P(x) P(x') + s_b^2. A prior that is right up
// to its scale and offset (a map of flat ground, 1.5 m too optimistic on stairs but ranking the
// gaits well) then stays likely, and one failure lowers the whole prior, not just one cell.
//
// Explicit basis functions in general (GaussianProcess::with_basis): the caller gives each point
// its features h(x) (q values) and, as its prior value, the mean's h(x)^T b; the weights
// beta ~ N(b, diag(basis variances)) are integrated out, which adds h(x)^T B h(x') to the
// covariance (R&W eq. 2.39-2.41 with a Gaussian prior on beta). The prior scaling is the case
// h = [P, 1], B = diag(s_a^2, s_b^2); a mixture of priors (selection/combine.hpp) has
// h = [P_1, ..., P_K, 1].
//
// The prior's gap (optional): each value the prior gives, at an observation or at a candidate, is
// taken as a prediction of that one policy's reward with an independent error e ~ N(0, g) on top
// of the smooth residual, y = P(x) + f(x) + e. A simulator's prediction for a robot is off by
// such an error per policy (the reality gap scrambles the gaits' ranking, it is not a smooth
// function of the descriptor). It adds g to the kernel matrix's diagonal, and to every predicted
// variance: a candidate is a new policy whose error nothing observed has told. g = 0 (the default)
// is the paper's model; bo::Optimizer integrates g out over a hyper-prior (bo::GapPrior).
//
// Inputs are points of the unit cube (the bo layer maps the search space there). The GP does not
// hold the prior: the caller (bo::Optimizer, which owns the priors) gives the prior's value, and
// its uncertainty, with each observation and prediction point, in whatever coordinates the prior
// takes and from whatever table it keeps (a finite candidate set looks them up once).
#include <vector>

#include "mlei/core/types.hpp"
#include "mlei/gp/kernel.hpp"

namespace mlei::gp {

struct Prediction {
  double mean;
  double variance;  ///< of the latent f plus the prior's gap (without observation noise), >= 0
};

/// The prior's uncertain scale and offset (see above); zero (the default) is the paper's exact
/// prior mean.
struct PriorScaling {
  double scale_std = 0;   ///< s_a
  double offset_std = 0;  ///< s_b
  bool active() const { return scale_std > 0 || offset_std > 0; }
  /// The added covariance s_a^2 p p' + s_b^2 of two points whose prior values are p and p'.
  double covariance(double p, double q) const { return scale_std * scale_std * p * q + offset_std * offset_std; }
  bool operator==(const PriorScaling&) const = default;
};

/// Regression to the mean (optional, GaussianProcess::shrink_to_mean): the prior's values are taken
/// as predictions P = T + e of truths spread across the policies as T ~ N(center, V), e ~ N(0, g)
/// the gap. Given its prediction a policy's truth is then N(center + s (P - center), s g) with
/// s = V / (V + g): the GP's prior mean is the shrunk value and its gap s g. Why: a search takes
/// the highest of many predictions, and across a gap the highest is the most optimistic (the
/// winner's curse); shrunk by the gap they rank the policies by what they can be expected to give.
struct PriorShrinkage {
  double center = 0;
  double factor = 1;  ///< s; 1: the values as they are
  bool active() const { return factor != 1; }
  double apply(double value) const { return center + factor * (value - center); }
  bool operator==(const PriorShrinkage&) const = default;
};

class GaussianProcess {
 public:
  /// `noise_variance` is sigma_n^2 added to the diagonal. The paper's value 1e-5 is what its
  /// code (Limbo) adds to the diagonal.
  /// `gap_variance` is g, the variance of the prior's error at one policy (above; 0: none).
  GaussianProcess(Kernel kernel, double noise_variance = 1e-5, PriorScaling scaling = {}, double gap_variance = 0.0);
  /// A GP with explicit basis functions (see above): one variance >= 0 per feature; every add()
  /// and prediction then gives its points' features.
  static GaussianProcess with_basis(Kernel kernel, double noise_variance, Vector basis_variances);

  int dim() const { return kernel_.dim(); }
  int size() const { return static_cast<int>(y_.size()); }
  const Kernel& kernel() const { return kernel_; }
  double noise_variance() const { return noise_; }
  const PriorScaling& prior_scaling() const { return scaling_; }
  double gap_variance() const { return gap_; }
  /// Whether the caller gives the features (with_basis) rather than the prior scaling deriving them.
  bool explicit_basis() const { return explicit_basis_; }

  /// Adds an observation: u is the point in the unit cube, prior_value the prior's prediction
  /// there and prior_variance its uncertainty (0 when the prior knows it). The Cholesky factor is
  /// extended in O(n^2). Throws InputError on a wrong dimension, a non-finite value or a negative
  /// variance, NumericalError if the kernel matrix cannot be factorised; the GP is unchanged then.
  void add(const Vector& u, double reward, double prior_value, double prior_variance = 0.0);
  /// The same with the point's features (q values; for a GP made with_basis).
  void add(const Vector& u, double reward, double prior_value, double prior_variance, const Vector& features);
  /// Takes the prior's values as noisy predictions of truths ~ N(center, truth_variance) (see
  /// PriorShrinkage above): every value given from now on is shrunk by s = truth_variance /
  /// (truth_variance + gap variance) toward center, its uncertainty by s^2, and the gap variance
  /// becomes s x gap. Only before the first observation and not for a GP made with_basis; a GP
  /// without a gap keeps its values (s = 1). Throws InputError otherwise or on a truth variance
  /// that is not finite and > 0.
  void shrink_to_mean(double center, double truth_variance);
  const PriorShrinkage& prior_shrinkage() const { return shrinkage_; }

  /// Replaces the hyper-parameters (kernel log-params, and the noise variance) and refactorises.
  void set_hyperparameters(const Vector& kernel_log_params, double noise_variance);

  Prediction predict(const Vector& u, double prior_value) const;
  /// Means and variances at the columns of U (d x m), prior values given per column.
  void predict(const Matrix& U, const Vector& prior_values, Vector& mean, Vector& variance) const;
  /// The batched posterior every prediction goes through: means and variances at m points given
  /// as rows (Pt: m x d, column-major, so that each coordinate is a contiguous vector and the
  /// kernel vectorises along the points), with the prior's values there. The hot loop of the
  /// exhaustive candidate search.
  void predict_rows(const Eigen::Ref<const Matrix>& Pt, const Eigen::Ref<const Vector>& prior_values,
                    Eigen::ArrayXd& mean, Eigen::ArrayXd& variance) const;
  /// The same with the points' features (m x q), for a GP made with_basis.
  void predict_rows(const Eigen::Ref<const Matrix>& Pt, const Eigen::Ref<const Vector>& prior_values,
                    const Eigen::Ref<const Matrix>& features, Eigen::ArrayXd& mean, Eigen::ArrayXd& variance) const;

  /// The same from the cross-covariance K (m x n) of the points with the observations, computed
  /// by the caller (e.g. GridCrossCovariance for points on a grid); K is overwritten. Not for a GP
  /// made with_basis.
  void predict_from_cross(Matrix& K, const Eigen::Ref<const Vector>& prior_values, Eigen::ArrayXd& mean,
                          Eigen::ArrayXd& variance) const;

  /// log p(y | X, P) (eq. 6 in log form). 0 for an empty GP.
  double log_likelihood() const;
  /// Gradient of log_likelihood() with respect to the kernel's log-params and, last, the log
  /// noise variance.
  Vector log_likelihood_gradient() const;

  const Matrix& points() const { return X_; }
  const Vector& rewards() const { return y_; }
  const Vector& residuals() const { return r_; }
  /// The prior's values at the observations (rewards - residuals).
  const Vector& prior_values() const { return p_; }
  /// The extra variance of each observation (the prior's uncertainty there; zeros normally).
  const Vector& extra_variances() const { return extra_; }
  /// What the kernel matrix has beyond gram + noise: diag(extra variances + the gap variance) + the
  /// basis functions' H B H^T (the prior scaling's s_a^2 p p^T + s_b^2), fixed while the
  /// hyper-parameters are fitted.
  Matrix extra_covariance() const;
  /// The posterior mean of the basis weights minus their prior mean, B H^T K^-1 r (q values; R&W
  /// eq. 2.41 written with the full covariance K): how far the data moved each weight.
  Vector basis_weight_shift() const;
  /// Cholesky factor L of K (+ jitter), lower triangular, and alpha = K^-1 r.
  const Matrix& cholesky() const { return L_; }
  const Vector& alpha() const { return alpha_; }
  /// Jitter added to the diagonal on top of the noise by the last factorisation (0 normally).
  double jitter() const { return jitter_; }
  /// Best observed reward (the M_t of EI); -inf for an empty GP.
  double best_reward() const;

 private:
  void add_point(const Vector& u, double reward, double prior_value, double prior_variance, const Vector& features);
  void predict_impl(const Eigen::Ref<const Matrix>& Pt, const Eigen::Ref<const Vector>& prior_values,
                    const Eigen::Ref<const Matrix>& features, Eigen::ArrayXd& mean, Eigen::ArrayXd& variance) const;
  /// Means and variances from the cross-covariance K (m x n; the basis term is added to it).
  void posterior(Matrix& K, const Eigen::Ref<const Vector>& prior_values, const Eigen::Ref<const Matrix>& features,
                 Eigen::ArrayXd& mean, Eigen::ArrayXd& variance) const;
  /// The values the GP uses for the prior's values given (shrunk toward the mean, or as they are).
  Eigen::Ref<const Vector> shrunk(const Eigen::Ref<const Vector>& prior_values) const;
  /// The prior scaling's features [p, 1] of points of prior values p (m x 2, or m x 0 when off).
  Matrix scaling_features(const Eigen::Ref<const Vector>& prior_values) const;
  /// H B F^T: the basis functions' covariance between the observations and points of features F.
  Matrix basis_cross(const Eigen::Ref<const Matrix>& features) const;
  void refactorize();
  void solve_alpha();
  Matrix noisy_gram() const;

  Kernel kernel_;
  double noise_;
  PriorScaling scaling_;
  double gap_ = 0;
  PriorShrinkage shrinkage_;
  bool explicit_basis_ = false;
  Vector basis_var_;  // q
  double jitter_ = 0;
  Matrix X_;  // d x n
  Vector y_, r_, p_, extra_, alpha_;
  Matrix H_;  // n x q features
  Matrix L_;
  // [L^-T, alpha] (n x (n + 1)), kept with the factorisation: for the cross-covariances C (m x n)
  // of m points, the last column of C [L^-T, alpha] is k^T K^-1 r (the means' correction) and the
  // squared norms of the rows of the others are k^T K^-1 k (the variances' reduction).
  Matrix factors_;
};

/// Cholesky factor of K with a bounded jitter escalation: if K is not positive definite,
/// jitter = 1e-10 * scale, then x10 up to 1e-2 * scale (scale = mean of the diagonal) is added.
/// Returns the jitter used; throws NumericalError if even the largest fails.
double cholesky_with_jitter(const Matrix& K, Matrix& L);

}  // namespace mlei::gp
