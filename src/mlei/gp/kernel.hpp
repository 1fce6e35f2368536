#pragma once
// Stationary ARD covariance functions with their hyper-parameters held in log space:
//   theta = [log l_1, ..., log l_D, log sigma_f]
// Squared exponential (the paper's): k(a, b) = sf^2 exp(-r^2 / 2)
// Matern 5/2:                        k(a, b) = sf^2 (1 + sqrt5 r + 5 r^2 / 3) exp(-sqrt5 r)
// with r^2 = sum_d (a_d - b_d)^2 / l_d^2.
#include <string>

#include "mlei/core/types.hpp"

namespace mlei::gp {

enum class KernelType { kSquaredExponentialArd, kMatern52Ard };

/// "se" / "matern52" (throws InputError on anything else), and back.
KernelType parse_kernel_type(const std::string& name);
std::string to_string(KernelType type);

class Kernel {
 public:
  /// Length scales 1 and signal standard deviation 1 (the paper's initial values).
  Kernel(KernelType type, int dim);

  KernelType type() const { return type_; }
  int dim() const { return dim_; }
  int num_params() const { return dim_ + 1; }

  const Vector& log_params() const { return log_params_; }
  /// Throws InputError on a wrong size or a non-finite value.
  void set_log_params(const Vector& log_params);
  Vector length_scales() const { return log_params_.head(dim_).array().exp(); }
  double signal_variance() const { return std::exp(2 * log_params_[dim_]); }

  double operator()(const Vector& a, const Vector& b) const;

  /// Covariance between the columns of A (d x n) and of B (d x m): an n x m matrix.
  Matrix cross(const Matrix& A, const Matrix& B) const;
  /// The same as cross(A, B)^T with B given as rows (Bt: m x d, column-major): each coordinate of
  /// B is then a contiguous vector, so the computation vectorises along the m points. This is the
  /// hot loop of the exhaustive search.
  void cross_rows(const Eigen::Ref<const Matrix>& Bt, const Matrix& A, Matrix& out) const;
  /// Covariance matrix of the columns of X (without noise).
  Matrix gram(const Matrix& X) const { return cross(X, X); }

 private:
  KernelType type_;
  int dim_;
  Vector log_params_;
};

/// Correlations below this are exactly 0: they change no posterior in double precision, and
/// letting them underflow would fill the matrices with subnormal numbers (kernel.cpp).
constexpr double kNegligibleCorrelation = 1e-95;
/// Sets the values below kNegligibleCorrelation to exactly 0, in place.
void drop_negligible_correlations(Eigen::Ref<Eigen::ArrayXd> values);

/// The correlation k / sf^2 of each scaled squared distance r^2 in values, in place, and, when
/// derivative is given, -2 dk/d(r^2) / sf^2 (the factor of each length scale's gradient).
/// Correlations below 1e-95 are exactly 0, and no subnormal number is ever produced (kernel.cpp).
void correlations_inplace(KernelType type, Eigen::Ref<Eigen::ArrayXd> values, Eigen::ArrayXd* derivative = nullptr);

/// (x_i,d - x_j,d)^2 for all pairs of columns of X, as an (n*n) x D matrix (column-major pairs).
Matrix squared_differences(const Matrix& X);

}  // namespace mlei::gp
