#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/search/box_search.hpp"

using namespace mlei;
using namespace mlei::search;

TEST(BoxSearch, FindsTheEiMaximumOfA1dGpAndRespectsBounds) {
  // GP on [0, 1] with observations; compare with a fine grid scan of EI.
  auto prior = std::make_shared<prior::FunctionPrior>("slope", [](const Vector& x) { return 0.3 * x[0]; });
  gp::Kernel k(gp::KernelType::SquaredExponentialArd, 1);
  k.set_log_params((Vector(2) << std::log(0.15), 0.0).finished());
  gp::GaussianProcess gp(k, prior, 1e-5);
  Box space(Vector::Constant(1, -2.0), Vector::Constant(1, 2.0));
  for (double u : {0.1, 0.35, 0.6, 0.9}) {
    Vector uu = Vector::Constant(1, u);
    double x = space.from_unit(uu)[0];
    gp.add(uu, std::sin(3 * x), (*prior)(space.from_unit(uu)));
  }
  double best_grid = -INFINITY;
  for (int i = 0; i <= 100000; ++i) {
    Vector u = Vector::Constant(1, i / 100000.0);
    gp::Prediction p = gp.predict(u, (*prior)(space.from_unit(u)));
    best_grid = std::max(best_grid, acquisition::log_expected_improvement(p.mean, std::sqrt(p.variance), gp.best_reward()));
  }
  BoxSearchResult r = maximize_box({&gp}, space, {{0}, {0}}, {}, {}, 7, 1);
  EXPECT_GE(r.u[0], 0.0);
  EXPECT_LE(r.u[0], 1.0);
  EXPECT_NEAR(r.best.acquisition, best_grid, 1e-4 * std::abs(best_grid));
  EXPECT_EQ(r.best.prior, 0);
}

TEST(BoxSearch, PicksThePriorWithTheBestWeightedScore) {
  gp::Kernel k(gp::KernelType::SquaredExponentialArd, 2);
  auto zero = std::make_shared<prior::ZeroPrior>();
  gp::GaussianProcess a(k, zero, 1e-5), b(k, zero, 1e-5);
  Vector x = Vector::Constant(2, 0.5);
  a.add(x, 1.0, 0.0);
  b.add(x, 1.0, 0.0);
  Box space = Box::unit(2);
  // Same models: the weight alone decides.
  BoxSearchResult r = maximize_box({&a, &b}, space, {{0, 1}, {-5.0, -1.0}}, {}, {}, 1, 2);
  EXPECT_EQ(r.best.prior, 1);
  BoxSearchResult again = maximize_box({&a, &b}, space, {{0, 1}, {-5.0, -1.0}}, {}, {}, 1, 1);
  EXPECT_EQ(again.u, r.u);
}
