#include "mlei/gp/kernel.hpp"

#include <cmath>

#include "mlei/core/error.hpp"

namespace mlei::gp {

namespace {
constexpr double kSqrt5 = 2.23606797749978969640917366873;
}

KernelType parse_kernel_type(const std::string& name) {
  if (name == "se" || name == "squared-exponential") return KernelType::SquaredExponentialArd;
  if (name == "matern52" || name == "matern-5/2") return KernelType::Matern52Ard;
  throw InputError("unknown kernel '" + name + "' (expected se or matern52)");
}

std::string to_string(KernelType type) {
  return type == KernelType::SquaredExponentialArd ? "se" : "matern52";
}

Kernel::Kernel(KernelType type, int dim) : type_(type), dim_(dim), log_params_(Vector::Zero(dim + 1)) {
  require(dim > 0, "kernel: dimension must be at least 1");
}

void Kernel::set_log_params(const Vector& p) {
  require(p.size() == num_params(), "kernel: expected " + std::to_string(num_params()) +
                                        " hyper-parameters, got " + std::to_string(p.size()));
  require(p.allFinite(), "kernel: hyper-parameters must be finite");
  log_params_ = p;
}

double Kernel::correlation(double r2) const {
  if (type_ == KernelType::SquaredExponentialArd) return std::exp(-0.5 * r2);
  double r = std::sqrt(r2);
  return (1 + kSqrt5 * r + 5.0 / 3.0 * r2) * std::exp(-kSqrt5 * r);
}

void Kernel::correlation_inplace(Eigen::Ref<Eigen::ArrayXXd> r2) const {
  if (type_ == KernelType::SquaredExponentialArd) {
    r2 = (-0.5 * r2).exp();
  } else {
    Eigen::ArrayXXd r = r2.sqrt();
    r2 = (1 + kSqrt5 * r + (5.0 / 3.0) * r2) * (-kSqrt5 * r).exp();
  }
}

double Kernel::operator()(const Vector& a, const Vector& b) const {
  double r2 = ((a - b).array() / length_scales().array()).square().sum();
  return signal_variance() * correlation(r2);
}

Matrix Kernel::cross(const Matrix& A, const Matrix& B) const {
  require(A.rows() == dim_ && B.rows() == dim_, "kernel: points have the wrong dimension");
  Eigen::ArrayXd inv_l = (-log_params_.head(dim_)).array().exp();
  Matrix As = inv_l.matrix().asDiagonal() * A;
  Matrix Bs = inv_l.matrix().asDiagonal() * B;
  // r^2 = |a|^2 + |b|^2 - 2 a.b, clamped at 0 against rounding.
  Eigen::ArrayXXd r2 = (-2.0 * (As.transpose() * Bs)).array();
  r2.colwise() += As.colwise().squaredNorm().transpose().array();
  r2.rowwise() += Bs.colwise().squaredNorm().array();
  r2 = r2.max(0.0);
  correlation_inplace(r2);
  return signal_variance() * r2.matrix();
}

void Kernel::cross_rows(const Eigen::Ref<const Matrix>& Bt, const Matrix& A, Matrix& out) const {
  require(A.rows() == dim_ && Bt.cols() == dim_, "kernel: points have the wrong dimension");
  const Eigen::Index m = Bt.rows(), n = A.cols();
  Eigen::ArrayXd inv_l2 = (-2.0 * log_params_.head(dim_)).array().exp();
  const double sf2 = signal_variance();
  out.resize(m, n);
  Eigen::ArrayXd r2(m);
  for (Eigen::Index i = 0; i < n; ++i) {
    r2 = inv_l2[0] * (Bt.col(0).array() - A(0, i)).square();
    for (int d = 1; d < dim_; ++d) r2 += inv_l2[d] * (Bt.col(d).array() - A(d, i)).square();
    if (type_ == KernelType::SquaredExponentialArd) {
      out.col(i) = (sf2 * (-0.5 * r2).exp()).matrix();
    } else {
      Eigen::ArrayXd r = r2.sqrt();
      out.col(i) = (sf2 * (1 + kSqrt5 * r + (5.0 / 3.0) * r2) * (-kSqrt5 * r).exp()).matrix();
    }
  }
}

Matrix squared_differences(const Matrix& X) {
  const Eigen::Index n = X.cols(), d = X.rows();
  Matrix out(n * n, d);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) out.row(j * n + i) = (X.col(i) - X.col(j)).array().square().transpose();
  return out;
}

}  // namespace mlei::gp
