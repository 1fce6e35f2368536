#include "mlei/acquisition/expected_improvement.hpp"

#include <cmath>
#include <limits>

// libcerf's scaled complementary error function erfcx(x) = exp(x^2) erfc(x). Declared here
// rather than through <cerf.h>, whose C99 complex declarations are not valid C++.
extern "C" double erfcx(double x);

namespace mlei::acquisition {

namespace {
constexpr double kInvSqrt2 = 0.70710678118654752440084436210;
constexpr double kInvSqrt2Pi = 0.39894228040143267793994605993;
constexpr double kLogSqrt2Pi = 0.91893853320467274178032973640;
constexpr double kSqrtPiOver2 = 1.25331413731550025120788264241;

double normal_cdf(double z) { return 0.5 * std::erfc(-z * kInvSqrt2); }

// 1 - x R(x) for x > 0, R the Mills ratio Phi(-x) / phi(x), by Laplace's continued fraction
// R(x) = 1 / (x + 1 / (x + 2 / (x + 3 / ...))): writing R = 1 / (x + c), 1 - x R = c / (x + c)
// has no cancellation. Converges fast for large x only.
double one_minus_x_mills_cf(double x) {
  double t = 0;
  for (int k = 40; k >= 2; --k) t = k / (x + t);
  double c = 1.0 / (x + t);
  return c / (x + c);
}
}  // namespace

double ei_h(double z) { return z * normal_cdf(z) + kInvSqrt2Pi * std::exp(-0.5 * z * z); }

double log_ei_h(double z) {
  if (z > -1.0) return std::log(ei_h(z));
  const double x = -z;
  const double log_phi = -0.5 * z * z - kLogSqrt2Pi;
  // h(z) = phi(z) (1 - x R(x)); x R(x) via erfcx loses ~log10(x^2) digits to cancellation, so
  // switch to the continued fraction where that loss would matter.
  if (x < 100.0) return log_phi + std::log1p(-x * kSqrtPiOver2 * erfcx(x * kInvSqrt2));
  return log_phi + std::log(one_minus_x_mills_cf(x));
}

double expected_improvement(double mu, double sigma, double best, double xi) {
  double gain = mu - xi - best;
  if (!(sigma > 0)) return std::max(gain, 0.0);
  return sigma * ei_h(gain / sigma);
}

double log_expected_improvement(double mu, double sigma, double best, double xi) {
  double gain = mu - xi - best;
  if (!(sigma > 0)) return gain > 0 ? std::log(gain) : -std::numeric_limits<double>::infinity();
  return std::log(sigma) + log_ei_h(gain / sigma);
}

double log_expected_improvement_bound(double mu, double sigma, double best, double xi) {
  Eigen::ArrayXd m = Eigen::ArrayXd::Constant(1, mu), s = Eigen::ArrayXd::Constant(1, sigma);
  return log_expected_improvement_bound(m, s, best, xi)[0];
}

Eigen::ArrayXd log_expected_improvement_bound(const Eigen::ArrayXd& mu, const Eigen::ArrayXd& sigma, double best,
                                              double xi) {
  // One log per element (log1p is not vectorised by Eigen; log(1 + z^2) is exact enough for a bound).
  // Both branches are computed whole, then chosen in plain loops that only pick loaded values:
  // those the compiler vectorises, while Eigen 3.4's select and a loop with the arithmetic inside
  // the choice (a division it may not hoist out of the branch) run one element at a time, which
  // cost more than the log itself in bench_bo's worst case.
  const Eigen::ArrayXd gain = mu - (xi + best);
  const Eigen::ArrayXd z2 = (gain / sigma).square();
  const Eigen::ArrayXd above = gain + kInvSqrt2Pi * sigma, below = sigma / (1.0 + z2);
  const Eigen::ArrayXd tail = 0.5 * z2 + kLogSqrt2Pi;
  const Eigen::Index n = mu.size();
  Eigen::ArrayXd bound(n);
  for (Eigen::Index i = 0; i < n; ++i) bound[i] = gain[i] >= 0.0 ? above[i] : below[i];
  bound = bound.log();
  for (Eigen::Index i = 0; i < n; ++i) bound[i] -= gain[i] >= 0.0 ? 0.0 : tail[i];
  return bound;
}

}  // namespace mlei::acquisition
