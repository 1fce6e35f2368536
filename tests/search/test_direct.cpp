// The batched DIRECT-L against NLopt's GN_DIRECT_L: the same points in the same order, bit for bit,
// on smooth functions, on plateaus (many equal values: the ties), on the clamped values the box
// search gives NLopt where EI underflows, for budgets of 1 to 20000.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <nlopt.hpp>
#include <vector>

#include "mlei/search/direct.hpp"

using namespace mlei;

namespace {

using Function = std::function<double(const Vector&)>;

struct Sequence {
  std::vector<Vector> points;
  std::vector<double> values;
};

// NLopt maximising g, as the box search calls it; the values it minimises are -g.
Sequence nlopt_run(int dim, const Function& g, int budget) {
  Sequence run;
  struct Data {
    const Function* g;
    Sequence* run;
  } data{&g, &run};
  nlopt::opt opt(nlopt::GN_DIRECT_L, static_cast<unsigned>(dim));
  opt.set_lower_bounds(std::vector<double>(static_cast<std::size_t>(dim), 0.0));
  opt.set_upper_bounds(std::vector<double>(static_cast<std::size_t>(dim), 1.0));
  opt.set_max_objective(
      [](unsigned n, const double* x, double*, void* p) {
        auto* d = static_cast<Data*>(p);
        const Vector u = Eigen::Map<const Vector>(x, n);
        const double v = (*d->g)(u);
        d->run->points.push_back(u);
        d->run->values.push_back(-v);
        return v;
      },
      &data);
  opt.set_maxeval(budget);
  opt.set_xtol_rel(1e-8);
  std::vector<double> x(static_cast<std::size_t>(dim), 0.5);
  double f = 0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
  }
  return run;
}

struct Batched {
  Sequence run;
  int calls = 0;
  long points = 0;  // evaluated by f, in all batches (some maybe unused)
};

Batched direct_run(int dim, const Function& g, int budget) {
  Batched b;
  search::DirectOptions o;
  o.max_evaluations = budget;
  o.x_tolerance = 1e-8;
  const auto evaluations = search::direct_l(dim, o, [&](const Matrix& U) {
    ++b.calls;
    b.points += U.cols();
    Vector f(U.cols());
    for (Eigen::Index i = 0; i < U.cols(); ++i) f[i] = -g(U.col(i));
    return f;
  });
  for (const auto& e : evaluations) {
    b.run.points.push_back(e.point);
    b.run.values.push_back(e.value);
  }
  return b;
}

void expect_same(const Sequence& nlopt, const Sequence& ours, const std::string& what) {
  ASSERT_EQ(ours.points.size(), nlopt.points.size()) << what;
  for (std::size_t i = 0; i < nlopt.points.size(); ++i) {
    ASSERT_EQ(ours.points[i], nlopt.points[i]) << what << ": evaluation " << i;  // exact equality
    ASSERT_EQ(ours.values[i], nlopt.values[i]) << what << ": evaluation " << i;
  }
}

double smooth(const Vector& x) {
  double v = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    v -= (x[i] - 0.17 - 0.11 * static_cast<double>(i)) * (x[i] - 0.17 - 0.11 * static_cast<double>(i)) +
         0.05 * std::sin(13 * x[i] + static_cast<double>(i));
  return v;
}
// Zero on a ball, negative outside: whole regions of equal values.
double plateau(const Vector& x) { return -std::max(0.0, (x.array() - 0.62).matrix().norm() - 0.3); }
// What the box search gives NLopt where EI underflows: one very low value over most of the cube.
double clamped(const Vector& x) {
  const double r2 = (x.array() - 0.8).matrix().squaredNorm();
  return r2 < 0.05 ? -r2 : -1e300;
}
// Quantised: ties between sides of one rectangle too.
double steps(const Vector& x) {
  double v = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) v += std::floor(4 * x[i]) * (i % 2 ? 1 : -1);
  return v;
}

}  // namespace

TEST(Direct, EvaluatesWhatNloptsDirectLEvaluatesInItsOrder) {
  const std::vector<std::pair<const char*, Function>> functions = {
      {"smooth", smooth}, {"plateau", plateau}, {"clamped", clamped}, {"steps", steps}};
  for (const auto& [name, g] : functions)
    for (int dim : {1, 2, 3, 5, 6})
      for (int budget : {1, 2, 3, 7, 100, 1000}) {
        const std::string what =
            std::string(name) + ", " + std::to_string(dim) + "-D, budget " + std::to_string(budget);
        expect_same(nlopt_run(dim, g, budget), direct_run(dim, g, budget).run, what);
      }
}

// Long runs: sizes down to 3^-12 and below, where the float-rounded sizes and the hull's
// shortcuts matter. (The x tolerance never stops DIRECT-L in practice: the largest rectangle is
// divided in every iteration, and it must be below the tolerance too.)
TEST(Direct, LongRunsStayWithNlopt) {
  const Function bowl = [](const Vector& x) { return -(x.array() - 0.123456).square().sum(); };
  for (int dim : {1, 2, 4})
    expect_same(nlopt_run(dim, bowl, 20000), direct_run(dim, bowl, 20000).run, "bowl " + std::to_string(dim) + "-D");
}

// The point of it: f is called with many points at a time, and hardly any of them go unused.
TEST(Direct, CallsItsFunctionWithBatches) {
  for (int dim : {2, 5}) {
    const Batched b = direct_run(dim, smooth, 1000);
    ASSERT_EQ(b.run.points.size(), 1000u);
    EXPECT_LT(b.calls, 1000 / 8) << dim << "-D";  // NLopt: 1000 calls of one point
    EXPECT_LE(b.points, 1050) << dim << "-D";
  }
}

TEST(Direct, AnExceptionOfTheFunctionComesOutUnchanged) {
  struct Mine {};
  int calls = 0;
  EXPECT_THROW(search::direct_l(3, {}, [&](const Matrix& U) -> Vector {
                 if (++calls == 4) throw Mine{};
                 return Vector::Zero(U.cols());
               }),
               Mine);
}
