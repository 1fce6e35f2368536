#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"
#include "mlei/gp/fit.hpp"
#include "mlei/gp/marginal_likelihood.hpp"

using namespace mlei;
using namespace mlei::gp;

namespace {
GaussianProcess make_gp(KernelType type, int dim, int n, std::uint64_t seed, double noise = 1e-3) {
  GaussianProcess gp(Kernel(type, dim), noise);
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    Vector x = rng.uniform(Vector::Zero(dim), Vector::Ones(dim));
    gp.add(x, std::sin(4 * x[0]) + 0.5 * x.sum(), 0.3);
  }
  return gp;
}
}  // namespace

class LikelihoodGradient : public ::testing::TestWithParam<KernelType> {};

TEST_P(LikelihoodGradient, MatchesCentralFiniteDifferences) {
  GaussianProcess gp = make_gp(GetParam(), 3, 9, 11);
  Vector theta(4);
  theta << -0.4, 0.3, -1.0, 0.2;
  gp.set_hyperparameters(theta, 2e-3);
  Vector grad = gp.log_likelihood_gradient();  // kernel params, then log noise
  const double h = 1e-6;
  for (int i = 0; i < 5; ++i) {
    Vector tp = theta, tm = theta;
    double np = 2e-3, nm = 2e-3;
    if (i < 4) {
      tp[i] += h;
      tm[i] -= h;
    } else {
      np *= std::exp(h);
      nm *= std::exp(-h);
    }
    GaussianProcess a = gp, b = gp;
    a.set_hyperparameters(tp, np);
    b.set_hyperparameters(tm, nm);
    double fd = (a.log_likelihood() - b.log_likelihood()) / (2 * h);
    EXPECT_NEAR(grad[i], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "parameter " << i;
  }
  // The fitting objective gives the same value and gradient.
  MarginalLikelihood f(GetParam(), gp.points(), gp.residuals(), 2e-3, true);
  Vector full(5), g;
  full << theta, std::log(2e-3);
  EXPECT_NEAR(f.evaluate(full, &g), gp.log_likelihood(), 1e-10);
  EXPECT_LT((g - grad).norm(), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Kernels, LikelihoodGradient,
                         ::testing::Values(KernelType::kSquaredExponentialArd, KernelType::kMatern52Ard),
                         [](const ::testing::TestParamInfo<KernelType>& info) { return to_string(info.param); });

TEST(Fit, RpropIncreasesTheLikelihood) {
  for (KernelType t : {KernelType::kSquaredExponentialArd, KernelType::kMatern52Ard}) {
    GaussianProcess gp = make_gp(t, 2, 15, 5);
    double before = gp.log_likelihood();
    FitSummary s = fit_hyperparameters(gp);
    EXPECT_NEAR(s.initial_log_likelihood, before, 1e-9);
    EXPECT_GT(s.final_log_likelihood, before + 1.0);
    EXPECT_NEAR(gp.log_likelihood(), s.final_log_likelihood, 1e-8);
    EXPECT_LE(s.iterations, 300);
  }
}

TEST(Fit, FittingTheNoiseFindsTheNoiseLevel) {
  // Data with noise of variance 0.04 around a smooth function: the fitted noise is of that order.
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 1), 1e-5);
  Rng rng(3);
  for (int i = 0; i < 80; ++i) {
    Vector x = Vector::Constant(1, rng.uniform());
    gp.add(x, std::sin(6 * x[0]) + 0.2 * rng.normal(), 0.0);
  }
  FitOptions o;
  o.fit_noise = true;
  fit_hyperparameters(gp, o);
  EXPECT_GT(gp.noise_variance(), 0.01);
  EXPECT_LT(gp.noise_variance(), 0.1);
}

TEST(Fit, SharedHyperparametersMaximiseTheSum) {
  GaussianProcess a = make_gp(KernelType::kSquaredExponentialArd, 2, 10, 8);
  GaussianProcess b(a.kernel(), a.noise_variance());
  for (int i = 0; i < a.size(); ++i) b.add(a.points().col(i), a.rewards()[i], 0.0);
  double before = a.log_likelihood() + b.log_likelihood();
  fit_shared_hyperparameters({&a, &b});
  EXPECT_EQ(a.kernel().log_params(), b.kernel().log_params());
  EXPECT_GT(a.log_likelihood() + b.log_likelihood(), before);
}

TEST(Fit, EmptyAndSingleObservationGps) {
  GaussianProcess empty(Kernel(KernelType::kSquaredExponentialArd, 2), 1e-5);
  EXPECT_EQ(fit_hyperparameters(empty).iterations, 0);
  GaussianProcess one = make_gp(KernelType::kSquaredExponentialArd, 2, 1, 1);
  fit_hyperparameters(one);
  EXPECT_TRUE(std::isfinite(one.log_likelihood()));
  EXPECT_TRUE(one.kernel().log_params().allFinite());
}

TEST(Fit, LikelihoodGradientWithPriorVariancesMatchesFiniteDifferences) {
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 2), 1e-3);
  Rng rng(21);
  for (int i = 0; i < 8; ++i) {
    Vector x = rng.uniform(Vector::Zero(2), Vector::Ones(2));
    gp.add(x, std::cos(3 * x[0]) - x[1], 0.0, i % 3 == 0 ? 0.2 : 0.0);
  }
  Vector theta(3);
  theta << -0.7, 0.1, 0.3;
  gp.set_hyperparameters(theta, 1e-3);
  const Vector grad = gp.log_likelihood_gradient();
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    Vector tp = theta, tm = theta;
    tp[i] += h;
    tm[i] -= h;
    GaussianProcess a = gp, b = gp;
    a.set_hyperparameters(tp, 1e-3);
    b.set_hyperparameters(tm, 1e-3);
    EXPECT_NEAR(grad[i], (a.log_likelihood() - b.log_likelihood()) / (2 * h), 1e-5) << i;
  }
}

// The paper's code fits the length scales only: sigma_f stays at 1.
TEST(Fit, FixedSignalVarianceStaysWhereItIs) {
  GaussianProcess gp = make_gp(KernelType::kSquaredExponentialArd, 2, 12, 4);
  FitOptions o;
  o.fit_signal_variance = false;
  const FitSummary s = fit_hyperparameters(gp, o);
  EXPECT_EQ(gp.kernel().log_params()[2], 0.0);
  EXPECT_GT(s.final_log_likelihood, s.initial_log_likelihood);
  // Fitting it too finds a likelier model.
  GaussianProcess free = make_gp(KernelType::kSquaredExponentialArd, 2, 12, 4);
  EXPECT_GT(fit_hyperparameters(free).final_log_likelihood, s.final_log_likelihood);
  EXPECT_NE(free.kernel().log_params()[2], 0.0);
}

TEST(Fit, InitialValuesAndWarmStarts) {
  FitOptions o;
  o.initial_length_scale = 0.2;
  o.initial_signal_std = 2.0;
  const Vector init = initial_log_params(3, o);
  EXPECT_NEAR(init[0], std::log(0.2), 1e-15);
  EXPECT_NEAR(init[2], std::log(0.2), 1e-15);
  EXPECT_NEAR(init[3], std::log(2.0), 1e-15);
  o.initial_length_scale = 0;
  EXPECT_THROW(initial_log_params(3, o), InputError);
  // A cold start with no iteration lands on the initial values; a warm one stays where it was.
  GaussianProcess gp = make_gp(KernelType::kSquaredExponentialArd, 2, 6, 9);
  Vector theta(3);
  theta << 0.4, -0.2, 0.1;
  gp.set_hyperparameters(theta, gp.noise_variance());
  FitOptions none;
  none.iterations = 0;
  none.warm_start = true;
  fit_hyperparameters(gp, none);
  EXPECT_EQ(gp.kernel().log_params(), theta);
  none.warm_start = false;
  fit_hyperparameters(gp, none);
  EXPECT_EQ(gp.kernel().log_params(), Vector::Zero(3));
}

// With restart_from_initial, the fit runs RPROP from the warm start and from the initial values,
// and keeps the likelier of the two results.
TEST(Fit, RestartFromInitialValuesKeepsTheLikelierOfBothStarts) {
  GaussianProcess gp = make_gp(KernelType::kSquaredExponentialArd, 2, 10, 12);
  Vector far(3);
  far << 5.0, -5.0, 0.0;  // a poor start: one length scale huge, the other tiny
  gp.set_hyperparameters(far, gp.noise_variance());
  FitOptions o;
  o.iterations = 20;  // short runs, so that the two starts end apart
  o.fit_signal_variance = false;
  o.warm_start = true;
  GaussianProcess warm = gp, cold = gp, both = gp;
  const double w = fit_hyperparameters(warm, o).final_log_likelihood;
  FitOptions cold_options = o;
  cold_options.warm_start = false;
  const double c = fit_hyperparameters(cold, cold_options).final_log_likelihood;
  o.restart_from_initial = true;
  const FitSummary b = fit_hyperparameters(both, o);
  EXPECT_NE(w, c);
  EXPECT_EQ(b.final_log_likelihood, std::max(w, c));
  EXPECT_EQ(both.kernel().log_params(), (w > c ? warm : cold).kernel().log_params());
  EXPECT_NEAR(both.log_likelihood(), std::max(w, c), 1e-9);
}

// Shared hyper-parameters over GPs with different prior variances: the objective is the sum of
// their separate likelihoods.
TEST(Fit, SharedFitWithDifferentPriorVariances) {
  GaussianProcess a(Kernel(KernelType::kSquaredExponentialArd, 1), 1e-4);
  GaussianProcess b = a;
  for (int i = 0; i < 7; ++i) {
    const Vector x = Vector::Constant(1, 0.15 * i);
    a.add(x, std::sin(4 * x[0]), 0.0);
    b.add(x, std::sin(4 * x[0]), 0.1, i == 3 ? 0.5 : 0.0);
  }
  FitOptions o;
  o.iterations = 0;
  fit_shared_hyperparameters({&a, &b}, o);
  MarginalLikelihood fa(KernelType::kSquaredExponentialArd, a.points(), a.residuals(), 1e-4, false);
  MarginalLikelihood fb(KernelType::kSquaredExponentialArd, b.points(), b.residuals(), 1e-4, false,
                        b.extra_covariance());
  const Vector theta = Vector::Zero(2);
  EXPECT_NEAR(a.log_likelihood() + b.log_likelihood(), fa.evaluate(theta, nullptr) + fb.evaluate(theta, nullptr),
              1e-10);
  const double before = a.log_likelihood() + b.log_likelihood();
  fit_shared_hyperparameters({&a, &b});
  EXPECT_EQ(a.kernel().log_params(), b.kernel().log_params());
  EXPECT_GT(a.log_likelihood() + b.log_likelihood(), before);
}

TEST(Fit, ALengthScaleHyperPriorAddsItsLogDensityAndPullsTowardsItsMode) {
  // The objective is log p(r | theta) + sum_i (a - 1) log l_i - b l_i: at the initial l = 1 with no
  // iteration, exactly -b per dimension above the likelihood.
  GaussianProcess plain = make_gp(KernelType::kSquaredExponentialArd, 3, 12, 21);
  GaussianProcess with_prior = plain;
  FitOptions o;
  o.iterations = 0;
  const FitSummary ml = fit_hyperparameters(plain, o);
  o.length_scale_prior_shape = 3;
  o.length_scale_prior_rate = 6;
  const FitSummary map = fit_hyperparameters(with_prior, o);
  EXPECT_NEAR(map.initial_log_likelihood - ml.initial_log_likelihood, -3 * 6.0, 1e-9);
  // A prior sharply peaked at l = 0.1 (Gamma(1001, 10000): mode 0.1, sd about 0.003) puts every
  // fitted length scale near it, whatever the data; without it the fit goes elsewhere.
  GaussianProcess free_fit = make_gp(KernelType::kSquaredExponentialArd, 3, 12, 21);
  GaussianProcess held = free_fit;
  fit_hyperparameters(free_fit);
  FitOptions peaked;
  peaked.length_scale_prior_shape = 1001;
  peaked.length_scale_prior_rate = 10000;
  fit_hyperparameters(held, peaked);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::exp(held.kernel().log_params()[i]), 0.1, 0.01) << i;
    EXPECT_GT(std::abs(std::exp(free_fit.kernel().log_params()[i]) - 0.1), 0.05) << i;
  }
}

TEST(Fit, ARelativeToleranceStopsOnceTheLikelihoodStopsGaining) {
  GaussianProcess full = make_gp(KernelType::kSquaredExponentialArd, 3, 40, 31);
  GaussianProcess early = full;
  const FitSummary all = fit_hyperparameters(full);
  FitOptions o;
  o.relative_tolerance = 1e-4;
  const FitSummary stopped = fit_hyperparameters(early, o);
  EXPECT_EQ(all.iterations, 300);  // the default never stops on the likelihood
  EXPECT_LT(stopped.iterations, all.iterations);
  EXPECT_GE(stopped.iterations, 10);
  // Within the tolerance's reach of the full fit: at most 1e-4 x |L| per 10 iterations it skipped.
  const double skipped_windows = (all.iterations - stopped.iterations) / 10.0 + 1;
  EXPECT_GE(stopped.final_log_likelihood,
            all.final_log_likelihood - skipped_windows * 1e-4 * std::abs(all.final_log_likelihood) - 1e-6);
  EXPECT_NEAR(early.log_likelihood(), stopped.final_log_likelihood, 1e-8);
}
