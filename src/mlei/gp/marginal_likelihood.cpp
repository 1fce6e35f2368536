#include "mlei/gp/marginal_likelihood.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace mlei::gp {

namespace {
constexpr double kLog2Pi = 1.83787706640934548356065947281;
}

MarginalLikelihood::MarginalLikelihood(KernelType type, Matrix X, Matrix residuals, double noise_variance,
                                       bool fit_noise)
    : kernel_(type, static_cast<int>(X.rows())), X_(std::move(X)), R_(std::move(residuals)),
      sq_diff_(squared_differences(X_)), noise_(noise_variance), fit_noise_(fit_noise) {}

double MarginalLikelihood::noise_variance(const Vector& theta) const {
  return fit_noise_ ? std::exp(theta[theta.size() - 1]) : noise_;
}

double MarginalLikelihood::evaluate(const Vector& theta, Vector* gradient) const {
  const Eigen::Index n = X_.cols(), d = X_.rows(), P = R_.cols();
  Kernel kernel = kernel_;
  kernel.set_log_params(theta.head(d + 1));
  double noise = noise_variance(theta);
  Matrix K = kernel.gram(X_);
  K.diagonal().array() += noise;
  Eigen::LLT<Matrix> llt(K);
  if (llt.info() != Eigen::Success) {
    if (gradient) gradient->setZero(num_params());
    return -std::numeric_limits<double>::infinity();
  }
  Matrix alpha = llt.solve(R_);  // n x P
  double log_det_half = Eigen::Matrix<double, Eigen::Dynamic, 1>(llt.matrixLLT().diagonal()).array().log().sum();
  double value = -0.5 * (R_.array() * alpha.array()).sum() - P * (log_det_half + 0.5 * n * kLog2Pi);
  if (gradient) {
    Matrix W = alpha * alpha.transpose() - P * llt.solve(Matrix::Identity(n, n));
    gradient->resize(num_params());
    gradient->head(d + 1) = kernel.contract_gradient(sq_diff_, W);
    if (fit_noise_) (*gradient)[d + 1] = 0.5 * noise * W.trace();
  }
  return value;
}

}  // namespace mlei::gp
