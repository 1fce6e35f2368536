#include "mlei/tasks/test_functions.hpp"

#include <cmath>
#include <numbers>

#include "mlei/core/error.hpp"

namespace mlei::tasks {
namespace {

constexpr double kPi = std::numbers::pi;

double branin(const Vector& x) {
  const double b = 5.1 / (4 * kPi * kPi), c = 5 / kPi, t = 1 / (8 * kPi);
  const double q = x[1] - b * x[0] * x[0] + c * x[0] - 6;
  return q * q + 10 * (1 - t) * std::cos(x[0]) + 10;
}

double six_hump_camel(const Vector& x) {
  const double a = x[0] * x[0], b = x[1] * x[1];
  return (4 - 2.1 * a + a * a / 3) * a + x[0] * x[1] + (-4 + 4 * b) * b;
}

double goldstein_price(const Vector& x) {
  const double u = x[0], v = x[1];
  const double s = u + v + 1, d = 2 * u - 3 * v;
  const double first = 1 + s * s * (19 - 14 * u + 3 * u * u - 14 * v + 6 * u * v + 3 * v * v);
  const double second = 30 + d * d * (18 - 32 * u + 12 * u * u + 48 * v - 36 * u * v + 27 * v * v);
  return first * second;
}

// Hartmann: -sum_i alpha_i exp(-sum_j A_ij (x_j - P_ij)^2).
template <int D>
double hartmann(const Vector& x, const double (&a)[4][D], const double (&p)[4][D]) {
  static constexpr double alpha[4] = {1.0, 1.2, 3.0, 3.2};
  double f = 0;
  for (int i = 0; i < 4; ++i) {
    double inner = 0;
    for (int j = 0; j < D; ++j) inner += a[i][j] * (x[j] - 1e-4 * p[i][j]) * (x[j] - 1e-4 * p[i][j]);
    f -= alpha[i] * std::exp(-inner);
  }
  return f;
}

double hartmann3(const Vector& x) {
  static constexpr double a[4][3] = {{3, 10, 30}, {0.1, 10, 35}, {3, 10, 30}, {0.1, 10, 35}};
  static constexpr double p[4][3] = {{3689, 1170, 2673}, {4699, 4387, 7470}, {1091, 8732, 5547}, {381, 5743, 8828}};
  return hartmann<3>(x, a, p);
}

double hartmann6(const Vector& x) {
  static constexpr double a[4][6] = {
      {10, 3, 17, 3.5, 1.7, 8}, {0.05, 10, 17, 0.1, 8, 14}, {3, 3.5, 1.7, 10, 17, 8}, {17, 8, 0.05, 10, 0.1, 14}};
  static constexpr double p[4][6] = {{1312, 1696, 5569, 124, 8283, 5886},
                                     {2329, 4135, 8307, 3736, 1004, 9991},
                                     {2348, 1451, 3522, 2883, 3047, 6650},
                                     {4047, 8828, 8732, 5743, 1091, 381}};
  return hartmann<6>(x, a, p);
}

double ackley(const Vector& x) {
  const double n = static_cast<double>(x.size());
  const double mean_square = x.squaredNorm() / n;
  const double mean_cos = (2 * kPi * x.array()).cos().sum() / n;
  return -20 * std::exp(-0.2 * std::sqrt(mean_square)) - std::exp(mean_cos) + 20 + std::numbers::e;
}

double levy(const Vector& x) {
  const Eigen::ArrayXd w = 1 + (x.array() - 1) / 4;
  const Eigen::Index d = w.size();
  const auto square = [](double v) { return v * v; };
  double f = square(std::sin(kPi * w[0]));
  for (Eigen::Index i = 0; i + 1 < d; ++i) f += square(w[i] - 1) * (1 + 10 * square(std::sin(kPi * w[i] + 1)));
  return f + square(w[d - 1] - 1) * (1 + square(std::sin(2 * kPi * w[d - 1])));
}

double rosenbrock(const Vector& x) {
  double f = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    f += 100 * (x[i + 1] - x[i] * x[i]) * (x[i + 1] - x[i] * x[i]) + (x[i] - 1) * (x[i] - 1);
  return f;
}

Box cube(int d, double lower, double upper) { return Box(Vector::Constant(d, lower), Vector::Constant(d, upper)); }

}  // namespace

TestFunction::TestFunction(std::string name, Kind kind, Box domain, double noise_std)
    : name_(std::move(name)), kind_(kind), domain_(std::move(domain)), noise_std_(noise_std) {}

double TestFunction::minimum() const {
  switch (kind_) {
    case Kind::kBranin:
      return 10 / (8 * kPi);  // at x_1 = pi, where the square vanishes and cos = -1
    case Kind::kSixHumpCamel:
      return -1.0316284534898774;
    case Kind::kGoldsteinPrice:
      return 3;
    case Kind::kHartmann3:
      return -3.862779787332656;  // often quoted as -3.86278
    case Kind::kHartmann6:
      return -3.3223680114155147;
    case Kind::kAckley:
    case Kind::kLevy:
    case Kind::kRosenbrock:
      return 0;
  }
  return 0;
}

std::vector<Vector> TestFunction::minimizers() const {
  const int d = dim();
  switch (kind_) {
    case Kind::kBranin:
      return {Vector{{-kPi, 12.275}}, Vector{{kPi, 2.275}}, Vector{{3 * kPi, 2.475}}};
    case Kind::kSixHumpCamel:
      return {Vector{{0.0898420131003180, -0.7126564030207400}}, Vector{{-0.0898420131003180, 0.7126564030207400}}};
    case Kind::kGoldsteinPrice:
      return {Vector{{0, -1}}};
    case Kind::kHartmann3:  // refined from the quoted (0.114614, 0.555649, 0.852547)
      return {Vector{{0.11458888144, 0.55564888717, 0.852546977245}}};
    case Kind::kHartmann6:
      return {Vector{{0.20168952, 0.15001069, 0.47687398, 0.27533243, 0.31165162, 0.65730054}}};
    case Kind::kAckley:
      return {Vector::Zero(d)};
    case Kind::kLevy:
    case Kind::kRosenbrock:
      return {Vector::Ones(d)};
  }
  return {};
}

double TestFunction::operator()(const Vector& x) const {
  require(x.size() == dim(), name_ + ": the point has " + std::to_string(x.size()) + " coordinates, the function " +
                                 std::to_string(dim()));
  require(x.allFinite(), name_ + ": a coordinate of the point is not finite");
  switch (kind_) {
    case Kind::kBranin:
      return branin(x);
    case Kind::kSixHumpCamel:
      return six_hump_camel(x);
    case Kind::kGoldsteinPrice:
      return goldstein_price(x);
    case Kind::kHartmann3:
      return hartmann3(x);
    case Kind::kHartmann6:
      return hartmann6(x);
    case Kind::kAckley:
      return ackley(x);
    case Kind::kLevy:
      return levy(x);
    case Kind::kRosenbrock:
      return rosenbrock(x);
  }
  return 0;
}

const std::vector<TestFunction>& test_functions() {
  using K = TestFunction::Kind;
  static const std::vector<TestFunction> suite = {
      {"branin", K::kBranin, Box(Vector{{-5, 0}}, Vector{{10, 15}}), 0.1},
      {"six-hump-camel", K::kSixHumpCamel, Box(Vector{{-3, -2}}, Vector{{3, 2}}), 0.01},
      {"goldstein-price", K::kGoldsteinPrice, cube(2, -2, 2), 1.0},
      {"hartmann3", K::kHartmann3, cube(3, 0, 1), 0.01},
      {"hartmann6", K::kHartmann6, cube(6, 0, 1), 0.01},
      {"ackley5", K::kAckley, cube(5, -32.768, 32.768), 0.1},
      {"ackley5-offcentre", K::kAckley, cube(5, -5, 10), 0.1},
      {"rosenbrock4", K::kRosenbrock, cube(4, -5, 10), 1.0},
      {"ackley10", K::kAckley, cube(10, -32.768, 32.768), 0.1},
      {"ackley10-offcentre", K::kAckley, cube(10, -5, 10), 0.1},
      {"levy10", K::kLevy, cube(10, -10, 10), 0.1},
      {"rosenbrock10", K::kRosenbrock, cube(10, -5, 10), 10.0},
  };
  return suite;
}

const TestFunction& test_function(const std::string& name) {
  std::string known;
  for (const TestFunction& f : test_functions()) {
    if (f.name() == name) return f;
    known += (known.empty() ? "" : ", ") + f.name();
  }
  throw InputError("unknown test function '" + name + "' (known: " + known + ")");
}

}  // namespace mlei::tasks
