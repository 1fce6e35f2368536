#include "mlei/gp/gaussian_process.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "mlei/core/error.hpp"
#include "mlei/gp/marginal_likelihood.hpp"

namespace mlei::gp {

namespace {
constexpr double kLog2Pi = 1.83787706640934548356065947281;
}

double cholesky_with_jitter(const Matrix& K, Matrix& L) {
  const Eigen::Index n = K.rows();
  double scale = n > 0 ? K.diagonal().mean() : 1.0;
  if (!(scale > 0) || !std::isfinite(scale)) scale = 1.0;
  double jitter = 0;
  for (int attempt = 0; attempt < 10; ++attempt) {
    Eigen::LLT<Matrix> llt(K + jitter * Matrix::Identity(n, n));
    if (llt.info() == Eigen::Success && llt.matrixL().toDenseMatrix().diagonal().minCoeff() > 0) {
      L = llt.matrixL();
      return jitter;
    }
    jitter = jitter == 0 ? 1e-10 * scale : jitter * 10;
  }
  throw NumericalError("GP: kernel matrix is not positive definite even with jitter " + std::to_string(jitter / 10));
}

GaussianProcess::GaussianProcess(Kernel kernel, double noise_variance, PriorScaling scaling, double gap_variance)
    : kernel_(std::move(kernel)), noise_(noise_variance), scaling_(scaling), gap_(gap_variance), X_(kernel_.dim(), 0) {
  require(std::isfinite(noise_variance) && noise_variance >= 0, "GP: noise variance must be finite and >= 0");
  require(std::isfinite(gap_variance) && gap_variance >= 0, "GP: the prior's gap variance must be finite and >= 0");
  require(std::isfinite(scaling.scale_std) && scaling.scale_std >= 0 && std::isfinite(scaling.offset_std) &&
              scaling.offset_std >= 0,
          "GP: the prior scaling's standard deviations must be finite and >= 0");
  if (scaling_.active()) {
    basis_var_.resize(2);
    basis_var_ << scaling_.scale_std * scaling_.scale_std, scaling_.offset_std * scaling_.offset_std;
  }
  H_.resize(0, basis_var_.size());
}

GaussianProcess GaussianProcess::with_basis(Kernel kernel, double noise_variance, Vector basis_variances) {
  require(basis_variances.allFinite() && (basis_variances.array() >= 0).all(),
          "GP: the basis weights' variances must be finite and >= 0");
  GaussianProcess gp(std::move(kernel), noise_variance);
  gp.explicit_basis_ = true;
  gp.basis_var_ = std::move(basis_variances);
  gp.H_.resize(0, gp.basis_var_.size());
  return gp;
}

Matrix GaussianProcess::scaling_features(const Eigen::Ref<const Vector>& prior_values) const {
  if (explicit_basis_) throw InputError("GP: this GP has explicit basis functions; give each point's features");
  Matrix F(prior_values.size(), basis_var_.size());
  if (basis_var_.size() == 2) {
    F.col(0) = prior_values;
    F.col(1).setOnes();
  }
  return F;
}

Matrix GaussianProcess::basis_cross(const Eigen::Ref<const Matrix>& features) const {
  return (H_ * basis_var_.asDiagonal()) * features.transpose();
}

Vector GaussianProcess::basis_weight_shift() const {
  if (size() == 0) return Vector::Zero(basis_var_.size());
  return basis_var_.asDiagonal() * (H_.transpose() * alpha_);
}

Matrix GaussianProcess::extra_covariance() const {
  Matrix C = basis_cross(H_);
  C.diagonal() += extra_;
  C.diagonal().array() += gap_;
  return C;
}

void GaussianProcess::shrink_to_mean(double center, double truth_variance) {
  require(size() == 0, "GP: the prior's values are shrunk toward their mean before the first observation");
  require(!explicit_basis_, "GP: a GP with explicit basis functions cannot shrink its prior's values");
  require(std::isfinite(center), "GP: the centre the prior's values shrink to must be finite");
  require(std::isfinite(truth_variance) && truth_variance > 0,
          "GP: the variance of the truths the prior predicts must be finite and > 0");
  const double s = truth_variance / (truth_variance + gap_);
  shrinkage_ = {center, s};
  gap_ *= s;
}

Eigen::Ref<const Vector> GaussianProcess::shrunk(const Eigen::Ref<const Vector>& prior_values) const {
  if (!shrinkage_.active()) return prior_values;
  thread_local Vector out;
  out = shrinkage_.center + shrinkage_.factor * (prior_values.array() - shrinkage_.center);
  return out;
}

void GaussianProcess::add(const Vector& u, double reward, double prior_value, double prior_variance) {
  require(std::isfinite(prior_value), "GP: the prior's value is not finite");
  const double value = shrinkage_.apply(prior_value);
  const double variance = shrinkage_.factor * shrinkage_.factor * prior_variance;
  add_point(u, reward, value, variance, scaling_features(Vector::Constant(1, value)).row(0));
}

void GaussianProcess::add(const Vector& u, double reward, double prior_value, double prior_variance,
                          const Vector& features) {
  require(explicit_basis_, "GP: features are given only to a GP with explicit basis functions (with_basis)");
  require(features.size() == basis_var_.size(), "GP: the point has " + std::to_string(features.size()) +
                                                    " features, the basis " + std::to_string(basis_var_.size()));
  require(features.allFinite(), "GP: the point has a non-finite feature");
  add_point(u, reward, prior_value, prior_variance, features);
}

void GaussianProcess::add_point(const Vector& u, double reward, double prior_value, double prior_variance,
                                const Vector& features) {
  require(u.size() == dim(),
          "GP: point has " + std::to_string(u.size()) + " dimensions, expected " + std::to_string(dim()));
  require(u.allFinite(), "GP: point has a non-finite coordinate");
  require(std::isfinite(reward), "GP: reward is not finite (" + std::to_string(reward) + ")");
  require(std::isfinite(prior_value), "GP: the prior's value is not finite");
  require(std::isfinite(prior_variance) && prior_variance >= 0, "GP: the prior's variance is negative or not finite");
  // The data change only once the factorisation has succeeded, so a failure leaves the GP as it was.
  const Eigen::Index n = size();
  auto grown = [n](const Vector& v, double last) {
    Vector out(n + 1);
    out.head(n) = v;
    out[n] = last;
    return out;
  };
  Matrix X(X_.rows(), n + 1);
  X.leftCols(n) = X_;
  X.col(n) = u;
  Vector y = grown(y_, reward), r = grown(r_, reward - prior_value), p = grown(p_, prior_value),
         extra = grown(extra_, prior_variance);
  Matrix H(n + 1, H_.cols());
  H.topRows(n) = H_;
  H.row(n) = features.transpose();

  // Incremental Cholesky: [L 0; l^T d] with l = L^-1 k, d = sqrt(k(x,x) + noise - l.l).
  Matrix L;
  double jitter = jitter_;
  bool extended = false;
  if (jitter_ == 0) {
    Vector k = kernel_.cross(X_, u).col(0) + basis_cross(features.transpose()).col(0);
    double kxx =
        kernel_.signal_variance() + features.dot(basis_var_.cwiseProduct(features)) + noise_ + prior_variance + gap_;
    Vector l = n > 0 ? Vector(L_.triangularView<Eigen::Lower>().solve(k)) : Vector();
    double d2 = kxx - l.squaredNorm();
    // A new point (nearly) equal to an old one makes d2 ~ 0: refactorise with jitter instead.
    if (d2 > 1e-12 * kxx) {
      L.setZero(n + 1, n + 1);
      L.topLeftCorner(n, n) = L_;
      L.block(n, 0, 1, n) = l.transpose();
      L(n, n) = std::sqrt(d2);
      extended = true;
    }
  }
  auto swap_data = [&] {
    X_.swap(X);
    y_.swap(y);
    r_.swap(r);
    p_.swap(p);
    extra_.swap(extra);
    H_.swap(H);
  };
  swap_data();
  if (!extended) {
    try {
      jitter = cholesky_with_jitter(noisy_gram(), L);
    } catch (...) {
      swap_data();  // back to the old data
      throw;
    }
  }
  L_.swap(L);
  jitter_ = jitter;
  solve_alpha();
}

void GaussianProcess::set_hyperparameters(const Vector& kernel_log_params, double noise_variance) {
  require(std::isfinite(noise_variance) && noise_variance >= 0, "GP: noise variance must be finite and >= 0");
  kernel_.set_log_params(kernel_log_params);
  noise_ = noise_variance;
  refactorize();
}

void GaussianProcess::refactorize() {
  if (size() == 0) {
    L_.resize(0, 0);
    alpha_.resize(0);
    factors_.resize(0, 1);
    jitter_ = 0;
    return;
  }
  jitter_ = cholesky_with_jitter(noisy_gram(), L_);
  solve_alpha();
}

Matrix GaussianProcess::noisy_gram() const {
  Matrix K = kernel_.gram(X_) + extra_covariance();
  K.diagonal().array() += noise_;
  return K;
}

void GaussianProcess::solve_alpha() {
  alpha_ = L_.triangularView<Eigen::Lower>().solve(r_);
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(alpha_);
  const Eigen::Index n = size();
  factors_.resize(n, n + 1);
  factors_.leftCols(n) = L_.triangularView<Eigen::Lower>().solve(Matrix::Identity(n, n)).transpose();
  factors_.col(n) = alpha_;
}

Prediction GaussianProcess::predict(const Vector& u, double prior_value) const {
  Eigen::ArrayXd mean, variance;
  predict_rows(u.transpose(), Eigen::Map<const Vector>(&prior_value, 1), mean, variance);
  return {mean[0], variance[0]};
}

void GaussianProcess::predict(const Matrix& U, const Vector& prior_values, Vector& mean, Vector& variance) const {
  Eigen::ArrayXd m, v;
  predict_rows(U.transpose(), prior_values, m, v);
  mean = m.matrix();
  variance = v.matrix();
}

void GaussianProcess::predict_rows(const Eigen::Ref<const Matrix>& Pt, const Eigen::Ref<const Vector>& prior_values,
                                   Eigen::ArrayXd& mean, Eigen::ArrayXd& variance) const {
  // Without scaling the features are m x 0: no allocation worth the name in the hot loop.
  const Eigen::Ref<const Vector> values = shrunk(prior_values);
  predict_impl(Pt, values, scaling_features(values), mean, variance);
}

void GaussianProcess::predict_rows(const Eigen::Ref<const Matrix>& Pt, const Eigen::Ref<const Vector>& prior_values,
                                   const Eigen::Ref<const Matrix>& features, Eigen::ArrayXd& mean,
                                   Eigen::ArrayXd& variance) const {
  if (features.rows() != Pt.rows() || features.cols() != basis_var_.size())
    throw InputError("GP: the features must be one row of " + std::to_string(basis_var_.size()) +
                     " values per prediction point");
  predict_impl(Pt, prior_values, features, mean, variance);
}

void GaussianProcess::predict_impl(const Eigen::Ref<const Matrix>& Pt, const Eigen::Ref<const Vector>& prior_values,
                                   const Eigen::Ref<const Matrix>& features, Eigen::ArrayXd& mean,
                                   Eigen::ArrayXd& variance) const {
  // Checked without building the messages: this runs for every block of a search and every point
  // an NLopt search evaluates.
  if (Pt.cols() != dim())
    throw InputError("GP: prediction points have " + std::to_string(Pt.cols()) + " dimensions, expected " +
                     std::to_string(dim()));
  if (prior_values.size() != Pt.rows()) throw InputError("GP: one prior value per prediction point is needed");
  // Scratch per thread: the searches call this for every block of candidates of every prior.
  thread_local Matrix K;
  if (size() > 0) kernel_.cross_rows(Pt, X_, K);  // m x n
  posterior(K, prior_values, features, mean, variance);
}

void GaussianProcess::predict_from_cross(Matrix& K, const Eigen::Ref<const Vector>& prior_values, Eigen::ArrayXd& mean,
                                         Eigen::ArrayXd& variance) const {
  if (K.rows() != prior_values.size() || K.cols() != size())
    throw InputError("GP: the cross-covariance must be one row per prediction point and one column per observation");
  const Eigen::Ref<const Vector> values = shrunk(prior_values);
  posterior(K, values, scaling_features(values), mean, variance);
}

void GaussianProcess::posterior(Matrix& K, const Eigen::Ref<const Vector>& prior_values,
                                const Eigen::Ref<const Matrix>& features, Eigen::ArrayXd& mean,
                                Eigen::ArrayXd& variance) const {
  const Eigen::Index n = size();
  const bool basis = basis_var_.size() > 0;
  mean = prior_values.array();
  variance = Eigen::ArrayXd::Constant(prior_values.size(), kernel_.signal_variance() + gap_);
  if (basis) variance += (features.array().square().matrix() * basis_var_).array();
  if (n == 0) return;
  thread_local Matrix M;
  if (basis) K.noalias() += (features * basis_var_.asDiagonal()) * H_.transpose();  // + F B H^T
  M.noalias() = K * factors_;                                                       // m x (n + 1)
  mean += M.col(n).array();
  Eigen::ArrayXd explained = M.col(0).array().square();
  for (Eigen::Index i = 1; i < n; ++i) explained += M.col(i).array().square();
  variance = (variance - explained).max(0.0);
}

double GaussianProcess::log_likelihood() const {
  if (size() == 0) return 0.0;
  return -0.5 * r_.dot(alpha_) - L_.diagonal().array().log().sum() - 0.5 * size() * kLog2Pi;
}

Vector GaussianProcess::log_likelihood_gradient() const {
  const int p = kernel_.num_params();
  if (size() == 0) return Vector::Zero(p + 1);
  // The fitting objective with the noise as a free parameter has exactly this gradient.
  MarginalLikelihood f(kernel_.type(), X_, r_, noise_, /*fit_noise=*/true, extra_covariance());
  Vector theta(p + 1), grad;
  theta << kernel_.log_params(), std::log(noise_);
  f.evaluate(theta, &grad);
  return grad;
}

double GaussianProcess::best_reward() const {
  return size() == 0 ? -std::numeric_limits<double>::infinity() : y_.maxCoeff();
}

}  // namespace mlei::gp
