#include "mlei/gp/marginal_likelihood.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "mlei/core/error.hpp"

namespace mlei::gp {

namespace {
constexpr double kLog2Pi = 1.83787706640934548356065947281;
}

MarginalLikelihood::MarginalLikelihood(KernelType type, Matrix X, Matrix residuals, double noise_variance,
                                       bool fit_noise, Matrix extra_covariance)
    : kernel_(type, static_cast<int>(X.rows())),
      X_(std::move(X)),
      R_(std::move(residuals)),
      sq_diff_(squared_differences(X_)),
      extra_(std::move(extra_covariance)),
      noise_(noise_variance),
      fit_noise_(fit_noise) {
  if (extra_.size() == 0) extra_ = Matrix::Zero(X_.cols(), X_.cols());
  require(extra_.rows() == X_.cols() && extra_.cols() == X_.cols(),
          "marginal likelihood: the extra covariance must be n x n for n observations");
}

double MarginalLikelihood::noise_variance(const Vector& theta) const {
  return fit_noise_ ? std::exp(theta[theta.size() - 1]) : noise_;
}

double MarginalLikelihood::evaluate(const Vector& theta, Vector* gradient) const {
  const Eigen::Index n = X_.cols(), d = X_.rows(), P = R_.cols();
  Workspace& w = work_;
  const Eigen::ArrayXd inv_l2 = (-2.0 * theta.head(d)).array().exp();
  const double sf2 = std::exp(2.0 * theta[d]);
  const double noise = noise_variance(theta);
  // Correlations of every pair from the cached squared differences: one exp per pair.
  w.corr = (sq_diff_ * inv_l2.matrix()).array();
  correlations_inplace(kernel_.type(), w.corr, &w.dcorr);
  w.K = sf2 * Eigen::Map<const Matrix>(w.corr.data(), n, n) + extra_;
  w.K.diagonal().array() += noise;
  w.llt.compute(w.K);
  if (w.llt.info() != Eigen::Success) {
    if (gradient) gradient->setZero(num_params());
    return -std::numeric_limits<double>::infinity();
  }
  w.alpha = w.llt.solve(R_);  // n x P
  double log_det_half = w.llt.matrixLLT().diagonal().array().log().sum();
  double value = -0.5 * (R_.array() * w.alpha.array()).sum() - P * (log_det_half + 0.5 * n * kLog2Pi);
  if (gradient) {
    // d log p / d theta = 0.5 tr(W dK/dtheta), W = alpha alpha^T - P K^-1.
    w.W.setIdentity(n, n);
    w.llt.solveInPlace(w.W);
    w.W *= -static_cast<double>(P);
    w.W.noalias() += w.alpha * w.alpha.transpose();
    Eigen::Map<const Eigen::ArrayXd> wv(w.W.data(), n * n);
    gradient->resize(num_params());
    gradient->head(d) = 0.5 * sf2 * (sq_diff_.transpose() * (wv * w.dcorr).matrix()).array() * inv_l2;
    (*gradient)[d] = sf2 * (wv * w.corr).sum();  // dK/dlog sf = 2 K (off the noise)
    if (fit_noise_) (*gradient)[d + 1] = 0.5 * noise * w.W.trace();
  }
  return value;
}

}  // namespace mlei::gp
