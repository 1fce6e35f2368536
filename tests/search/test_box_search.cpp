#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/interrupt.hpp"
#include "mlei/prior/prior.hpp"
#include "mlei/search/box_search.hpp"

using namespace mlei;
using namespace mlei::search;

TEST(BoxSearch, FindsTheEiMaximumOfA1dGpAndRespectsBounds) {
  // GP on [0, 1] with observations; compare with a fine grid scan of EI.
  auto prior = std::make_shared<prior::FunctionPrior>("slope", [](const Vector& x) { return 0.3 * x[0]; });
  gp::Kernel k(gp::KernelType::kSquaredExponentialArd, 1);
  k.set_log_params((Vector(2) << std::log(0.15), 0.0).finished());
  gp::GaussianProcess gp(k, 1e-5);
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
    best_grid =
        std::max(best_grid, acquisition::log_expected_improvement(p.mean, std::sqrt(p.variance), gp.best_reward()));
  }
  BoxSearchResult r = maximize_box(single_models({&gp}), {prior}, space, {{0}, {0}}, {}, {}, 7, 1);
  EXPECT_GE(r.u[0], 0.0);
  EXPECT_LE(r.u[0], 1.0);
  EXPECT_NEAR(r.best.acquisition, best_grid, 1e-4 * std::abs(best_grid));
  EXPECT_EQ(r.best.prior, 0);
}

// A prior's model as a mixture over gap values (bo::GapPrior): the box search maximises
// log sum_k w_k EI_k, found to a fine grid's accuracy in 1-D, by both strategies; UCB refuses a
// mixture.
TEST(BoxSearch, MixtureOverGapValuesIsLogSumOfWeightedEi) {
  auto prior = std::make_shared<prior::FunctionPrior>("slope", [](const Vector& x) { return 0.3 * x[0]; });
  gp::Kernel k(gp::KernelType::kSquaredExponentialArd, 1);
  k.set_log_params((Vector(2) << std::log(0.15), 0.0).finished());
  const Box space(Vector::Constant(1, -2.0), Vector::Constant(1, 2.0));
  const std::vector<double> gaps{0.0, 0.4, 1.0};
  std::vector<gp::GaussianProcess> gps;
  for (double g : gaps) gps.emplace_back(k, 1e-5, gp::PriorScaling{}, g * g);
  for (double u : {0.1, 0.35, 0.6, 0.9}) {
    const Vector uu = Vector::Constant(1, u);
    for (auto& g : gps) g.add(uu, std::sin(3 * space.from_unit(uu)[0]), (*prior)(space.from_unit(uu)));
  }
  PriorModel model;
  for (const auto& g : gps) model.components.push_back(&g);
  model.log_weights = {std::log(0.2), std::log(0.5), std::log(0.3)};
  const auto mixture = [&](double u) {
    const Vector uu = Vector::Constant(1, u);
    double sum = 0;
    for (std::size_t c = 0; c < gps.size(); ++c) {
      const gp::Prediction p = gps[c].predict(uu, (*prior)(space.from_unit(uu)));
      sum += std::exp(model.log_weights[c]) *
             acquisition::expected_improvement(p.mean, std::sqrt(p.variance), gps[c].best_reward());
    }
    return std::log(sum);
  };
  double best_grid = -INFINITY;
  for (int i = 0; i <= 20000; ++i) best_grid = std::max(best_grid, mixture(i / 20000.0));
  const BoxSearchResult r = maximize_box({model}, {prior}, space, {{0}, {-0.7}}, {}, {}, 7, 1);
  EXPECT_NEAR(r.best.acquisition, mixture(r.u[0]), 1e-9 * std::abs(best_grid));
  EXPECT_NEAR(r.best.acquisition, best_grid, 1e-4 * std::abs(best_grid));
  EXPECT_NEAR(r.best.score, r.best.acquisition - 0.7, 1e-12);
  BoxSearchOptions random;
  random.strategy = BoxStrategy::kRandomCandidates;
  for (int threads : {1, 2}) {
    const BoxSearchResult q = maximize_box({model}, {prior}, space, {{0}, {0}}, {}, random, 3, threads);
    EXPECT_NEAR(q.best.acquisition, mixture(q.u[0]), 1e-9 * std::abs(best_grid));
    EXPECT_LE(q.best.acquisition, best_grid + 1e-9 * std::abs(best_grid));
  }
  acquisition::AcquisitionSpec ucb;
  ucb.kind = acquisition::AcquisitionKind::kUcb;
  EXPECT_THROW(maximize_box({model}, {prior}, space, {{0}, {0}}, ucb, {}, 7, 1), InputError);
  PriorModel bad = model;
  bad.log_weights.pop_back();
  EXPECT_THROW(maximize_box({bad}, {prior}, space, {{0}, {0}}, {}, {}, 7, 1), InputError);
}

TEST(BoxSearch, PicksThePriorWithTheBestWeightedScore) {
  gp::Kernel k(gp::KernelType::kSquaredExponentialArd, 2);
  auto zero = std::make_shared<prior::ZeroPrior>();
  gp::GaussianProcess a(k, 1e-5), b(k, 1e-5);
  Vector x = Vector::Constant(2, 0.5);
  a.add(x, 1.0, 0.0);
  b.add(x, 1.0, 0.0);
  Box space = Box::unit(2);
  // Same models: the weight alone decides.
  BoxSearchResult r = maximize_box(single_models({&a, &b}), {zero, zero}, space, {{0, 1}, {-5.0, -1.0}}, {}, {}, 1, 2);
  EXPECT_EQ(r.best.prior, 1);
  BoxSearchResult again = maximize_box(single_models({&a, &b}), {zero, zero}, space, {{0, 1}, {-5.0, -1.0}}, {}, {}, 1, 1);
  EXPECT_EQ(again.u, r.u);
}

// The random strategy: the best of a fresh uniform set (and of points around the best
// observation), the same for a seed whatever the threads, never the exact maximiser's sliver.
TEST(BoxSearch, RandomCandidatesAreSeededAndScoreTheirBest) {
  auto prior = std::make_shared<prior::ZeroPrior>();
  gp::Kernel k(gp::KernelType::kSquaredExponentialArd, 3);
  k.set_log_params((Vector(4) << -1.5, -1.5, -1.5, 0.0).finished());
  gp::GaussianProcess gp(k, 1e-5);
  const Vector best = Vector::Constant(3, 0.3);
  gp.add(best, 1.0, 0.0);
  gp.add(Vector::Constant(3, 0.8), -1.0, 0.0);
  BoxSearchOptions o;
  o.strategy = BoxStrategy::kRandomCandidates;
  o.random_candidates = 300;
  const Box space = Box::unit(3);
  const BoxSearchResult a = maximize_box(single_models({&gp}), {prior}, space, {{0}, {0}}, {}, o, 11, 1);
  const BoxSearchResult b = maximize_box(single_models({&gp}), {prior}, space, {{0}, {0}}, {}, o, 11, 2);
  EXPECT_EQ(a.u, b.u);
  EXPECT_NE(maximize_box(single_models({&gp}), {prior}, space, {{0}, {0}}, {}, o, 12, 1).u, a.u);
  EXPECT_TRUE((a.u.array() >= 0).all() && (a.u.array() <= 1).all());
  const gp::Prediction p = gp.predict(a.u, 0.0);
  EXPECT_NEAR(a.best.acquisition, acquisition::log_expected_improvement(p.mean, std::sqrt(p.variance), 1.0), 1e-12);
  // It cannot beat the exact search, and the exact one finds more than a few random points.
  const BoxSearchResult exact = maximize_box(single_models({&gp}), {prior}, space, {{0}, {0}}, {}, {}, 11, 1);
  EXPECT_GE(exact.best.acquisition, a.best.acquisition - 1e-12);
  // Local candidates sit around the best observation: with a prior that is poor everywhere
  // else, EI is highest next to it, and one uniform point cannot compete with 200 local ones.
  auto bowl = std::make_shared<prior::FunctionPrior>(
      "bowl", [best](const Vector& u) { return -10 * (u - best).squaredNorm(); });
  gp::GaussianProcess g2(k, 1e-5);
  g2.add(best, 0.0, 0.0);
  o.random_candidates = 1;
  o.local_candidates = 200;
  o.local_scale = 0.01;
  const BoxSearchResult local = maximize_box(single_models({&g2}), {bowl}, space, {{0}, {0}}, {}, o, 11, 1);
  EXPECT_LT((local.u - best).cwiseAbs().maxCoeff(), 0.06);
  EXPECT_EQ(parse_box_strategy("random"), BoxStrategy::kRandomCandidates);
  EXPECT_EQ(to_string(parse_box_strategy("direct-bobyqa")), "direct-bobyqa");
  EXPECT_THROW(parse_box_strategy("cmaes"), InputError);
  o.local_scale = 0;
  EXPECT_THROW(maximize_box(single_models({&gp}), {prior}, space, {{0}, {0}}, {}, o, 11, 1), InputError);
}

namespace {

// A prior of the library's interface that does not check its own values, and counts its calls.
class CountingPrior final : public prior::Prior {
 public:
  explicit CountingPrior(std::function<double(const Vector&)> f) : f_(std::move(f)) {}
  double operator()(const Vector& x) const override { return f_(x); }
  Vector evaluate(const Matrix& X) const override {
    ++calls;
    points += X.cols();
    return prior::Prior::evaluate(X);
  }
  std::string name() const override { return "counting"; }
  mutable std::atomic<int> calls{0};
  mutable std::atomic<long> points{0};

 private:
  std::function<double(const Vector&)> f_;
};

struct TwoDProblem {
  gp::GaussianProcess gp{gp::Kernel(gp::KernelType::kSquaredExponentialArd, 2), 1e-5};
  Box space = Box::unit(2);
  explicit TwoDProblem(const prior::Prior& p) {
    for (const auto& [a, b] : {std::pair{0.1, 0.2}, {0.5, 0.3}, {0.25, 0.8}}) {
      Vector u(2);
      u << a, b;
      gp.add(u, -(u.array() - 0.4).square().sum(), p(u));
    }
  }
};

}  // namespace

// What used to vanish inside NLopt: a prior's exception, its NaN, a stop request. Each comes out
// of the search, from either strategy and any thread count.
TEST(BoxSearch, APriorsExceptionNanAndAStopComeOut) {
  struct Lost : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  for (const BoxStrategy strategy : {BoxStrategy::kDirectBobyqa, BoxStrategy::kRandomCandidates})
    for (int threads : {1, 2}) {
      BoxSearchOptions o;
      o.strategy = strategy;
      o.random_candidates = 300;
      std::atomic<int> seen{0};
      auto failing = std::make_shared<CountingPrior>([&](const Vector& x) {
        if (++seen == 250) throw Lost("simulator lost");
        return -x.squaredNorm();
      });
      auto plain = std::make_shared<CountingPrior>([](const Vector& x) { return -x.squaredNorm(); });
      TwoDProblem p(*plain);
      seen = 0;
      EXPECT_THROW(maximize_box(single_models({&p.gp, &p.gp}), {plain, failing}, p.space, {{0, 1}, {0, 0}}, {}, o, 3, threads), Lost)
          << to_string(strategy) << ", " << threads << " threads";
      // A NaN: refused, naming the prior and the point.
      auto holey = std::make_shared<CountingPrior>([](const Vector& x) { return x[0] > 0.7 ? NAN : -x.squaredNorm(); });
      try {
        maximize_box(single_models({&p.gp, &p.gp}), {plain, holey}, p.space, {{0, 1}, {0, 0}}, {}, o, 3, threads);
        ADD_FAILURE() << "a NaN was taken for a value";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("prior 'counting' gave nan at x = (0."), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(") in the box search"), std::string::npos) << e.what();
      }
      // A stop request (core/interrupt.hpp) is seen before the next batch (the random search has
      // only one).
      if (strategy == BoxStrategy::kRandomCandidates) continue;
      std::atomic<bool> stop{false};
      auto stopping = std::make_shared<CountingPrior>([&](const Vector& x) {
        stop = true;
        return -x.squaredNorm();
      });
      StopScope scope(&stop);
      EXPECT_THROW(maximize_box(single_models({&p.gp}), {stopping}, p.space, {{0}, {0}}, {}, o, 3, threads), Interrupted);
      EXPECT_EQ(stopping->calls, 1);
    }
}

// The prior sees the search's points in batches, and the result is that of the one-point-at-a-time
// search: the same with a prior whose evaluate() is overridden as with one that is not.
TEST(BoxSearch, ThePriorIsEvaluatedInBatches) {
  auto counting = std::make_shared<CountingPrior>([](const Vector& x) { return -(x.array() - 0.6).square().sum(); });
  auto function =
      std::make_shared<prior::FunctionPrior>("f", [](const Vector& x) { return -(x.array() - 0.6).square().sum(); });
  TwoDProblem p(*function);
  const BoxSearchResult batched = maximize_box(single_models({&p.gp}), {counting}, p.space, {{0}, {0}}, {}, {}, 9, 1);
  const BoxSearchResult plain = maximize_box(single_models({&p.gp}), {function}, p.space, {{0}, {0}}, {}, {}, 9, 1);
  EXPECT_EQ(batched.u, plain.u);
  EXPECT_EQ(batched.best.acquisition, plain.best.acquisition);
  // 1000 DIRECT evaluations and 6 BOBYQA searches of up to 200: NLopt called a prior per point.
  EXPECT_GT(counting->points, 1000);
  EXPECT_LT(counting->calls, counting->points / 4) << counting->calls << " calls for " << counting->points << " points";
}

// The box search's optimiser takes any batched objective: a shifted quadratic's maximum is found,
// a region of -infinity is avoided, and the run depends only on the seed.
TEST(BoxSearch, AnyObjectiveIsMaximisedInTheUnitCube) {
  const Vector centre = (Vector(3) << 0.3, 0.71, 0.55).finished();
  int batches = 0;
  const BatchObjective f = [&](const Matrix& U) {
    ++batches;
    Vector v(U.cols());
    for (Eigen::Index i = 0; i < U.cols(); ++i)
      v[i] = U(0, i) > 0.9 ? -INFINITY : 2.0 - (U.col(i) - centre).squaredNorm();
    return v;
  };
  Rng rng(4), again(4);
  const BoxOptimum best = maximize_in_unit_cube(3, f, BoxSearchOptions{}, {Vector::Constant(3, 0.95)}, rng);
  EXPECT_LT((best.u - centre).norm(), 1e-4);
  EXPECT_NEAR(best.value, 2.0, 1e-8);
  EXPECT_GT(batches, 1);  // DIRECT's iterations and the refinements come in batches
  const BoxOptimum same = maximize_in_unit_cube(3, f, BoxSearchOptions{}, {Vector::Constant(3, 0.95)}, again);
  EXPECT_EQ(same.u, best.u);
  // Bad input is refused.
  Rng r(1);
  EXPECT_THROW(maximize_in_unit_cube(0, f, {}, {}, r), InputError);
  EXPECT_THROW(maximize_in_unit_cube(3, f, {}, {Vector::Constant(2, 0.5)}, r), InputError);
  BoxSearchOptions none;
  none.global_evaluations = 0;
  EXPECT_THROW(maximize_in_unit_cube(3, f, none, {}, r), InputError);
}
