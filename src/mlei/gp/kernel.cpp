#include "mlei/gp/kernel.hpp"

#include <cmath>

#include "mlei/core/enum_names.hpp"
#include "mlei/core/error.hpp"

namespace mlei::gp {

namespace {
constexpr double kSqrt5 = 2.23606797749978969640917366873;
// Both kernels are exp(-t) times a polynomial of t. Correlations below kNegligibleCorrelation are
// set to exactly 0: at that size they change no posterior in double precision, while letting exp
// underflow fills the Gram and cross-covariance matrices with subnormal numbers (and their
// products with more), each costing a microcode assist in every vector instruction that touches
// it on Intel CPUs (measured: a 2x slower MLEI step and a 2x slower fit on an AVX-512 Xeon). The
// exponent is clamped first so that exp itself never underflows (exp(-230) = 1.3e-100, and the
// Matern's polynomial factor at t = 230 is below 2e4, so a clamped value always lies under the
// negligible correlation).
constexpr double kMaxExponent = 230.0;
}  // namespace

constexpr NameTable<KernelType, 4> kKernels{{{KernelType::kSquaredExponentialArd, "se"},
                                             {KernelType::kSquaredExponentialArd, "squared-exponential"},
                                             {KernelType::kMatern52Ard, "matern52"},
                                             {KernelType::kMatern52Ard, "matern-5/2"}}};

KernelType parse_kernel_type(const std::string& name) { return parse_name(kKernels, name, "kernel"); }
std::string to_string(KernelType type) { return name_of(kKernels, type); }

Kernel::Kernel(KernelType type, int dim) : type_(type), dim_(dim), log_params_(Vector::Zero(dim + 1)) {
  require(dim > 0, "kernel: dimension must be at least 1");
}

void Kernel::set_log_params(const Vector& p) {
  require(p.size() == num_params(), "kernel: expected " + std::to_string(num_params()) +
                                        " hyper-parameters, got " + std::to_string(p.size()));
  require(p.allFinite(), "kernel: hyper-parameters must be finite");
  log_params_ = p;
}

void drop_negligible_correlations(Eigen::Ref<Eigen::ArrayXd> values) {
  // A plain loop rather than Eigen's select, which Eigen 3.4 does not vectorise.
  double* v = values.data();
  for (Eigen::Index i = 0; i < values.size(); ++i) v[i] = v[i] < kNegligibleCorrelation ? 0.0 : v[i];
}

void correlations_inplace(KernelType type, Eigen::Ref<Eigen::ArrayXd> values, Eigen::ArrayXd* derivative) {
  if (type == KernelType::kSquaredExponentialArd) {
    values = (-0.5 * values).max(-kMaxExponent).exp();
  } else {
    const Eigen::ArrayXd t = (kSqrt5 * values.sqrt()).min(kMaxExponent);
    const Eigen::ArrayXd e = (-t).exp();
    values = (1 + t + t.square() / 3.0) * e;
    if (derivative) *derivative = (5.0 / 3.0) * (1 + t) * e;
  }
  drop_negligible_correlations(values);
  if (!derivative) return;
  if (type == KernelType::kSquaredExponentialArd) {
    *derivative = values;
  } else {
    const double* v = values.data();
    double* dv = derivative->data();
    for (Eigen::Index i = 0; i < values.size(); ++i) dv[i] = v[i] == 0.0 ? 0.0 : dv[i];
  }
}

double Kernel::operator()(const Vector& a, const Vector& b) const {
  Eigen::ArrayXd r2 = Eigen::ArrayXd::Constant(1, ((a - b).array() / length_scales().array()).square().sum());
  correlations_inplace(type_, r2);
  return signal_variance() * r2[0];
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
  correlations_inplace(type_, Eigen::Map<Eigen::ArrayXd>(r2.data(), r2.size()));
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
    correlations_inplace(type_, r2);
    out.col(i) = (sf2 * r2).matrix();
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
