#pragma once
// The log marginal likelihood of GP hyper-parameters and its gradient, for fitting. Several
// residual vectors (one per prior) can share one kernel: the objective is then the sum of their
// log-likelihoods, which is how shared hyper-parameters are fitted.
#include <Eigen/Cholesky>

#include "mlei/core/types.hpp"
#include "mlei/gp/kernel.hpp"

namespace mlei::gp {

class MarginalLikelihood {
 public:
  /// X: d x n points; residuals: n x P (one column per prior). If fit_noise, the last parameter
  /// is log(noise variance); otherwise the noise variance is fixed to `noise_variance`.
  /// extra_covariance (n x n, or empty for zeros) is added to the kernel matrix on top of the
  /// noise, and never fitted: the prior's uncertainty (GaussianProcess::extra_covariance).
  MarginalLikelihood(KernelType type, Matrix X, Matrix residuals, double noise_variance, bool fit_noise,
                     Matrix extra_covariance = Matrix());

  /// D + 1 kernel log-params, plus one if the noise is fitted.
  int num_params() const { return static_cast<int>(X_.rows()) + 1 + (fit_noise_ ? 1 : 0); }
  /// Sum over residual columns of log p(r | X, theta); fills *gradient if given. Returns -inf if
  /// the kernel matrix is numerically singular at theta. Not thread-safe (it reuses buffers).
  double evaluate(const Vector& theta, Vector* gradient) const;
  double noise_variance(const Vector& theta) const;

 private:
  // Buffers reused across evaluations (fitting calls evaluate() hundreds of times): one object
  // is used by one thread at a time. Copies and moves start with fresh buffers: they hold no
  // state, and Eigen's LLT reads its uninitialised status when copied before any compute().
  struct Workspace {
    Workspace() = default;
    Workspace(const Workspace&) {}
    Workspace& operator=(const Workspace&) { return *this; }
    Eigen::ArrayXd corr, dcorr;
    Matrix K, alpha, W;
    Eigen::LLT<Matrix> llt;
  };
  Kernel kernel_;
  Matrix X_, R_, sq_diff_;
  Matrix extra_;
  mutable Workspace work_;
  double noise_;
  bool fit_noise_;
};

}  // namespace mlei::gp
