#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <memory>

#include "mlei/core/error.hpp"
#include "mlei/gp/gaussian_process.hpp"

using namespace mlei;
using namespace mlei::gp;

namespace {
Vector v1(double a) { return Vector::Constant(1, a); }
}  // namespace

// Two observations in 1-D, SE kernel (l = 1, sf = 1), noise s: the posterior by the explicit
// 2x2 inverse, independent of the Cholesky code.
TEST(GaussianProcess, PosteriorMatchesClosedFormWithTwoPoints) {
  const double s = 0.01, c = 0.5;
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 1), s);
  gp.add(v1(0.2), 1.0, c);
  gp.add(v1(0.7), -0.5, c);
  auto k = [](double a, double b) { return std::exp(-0.5 * (a - b) * (a - b)); };
  double k12 = k(0.2, 0.7), a = 1 + s, det = a * a - k12 * k12;
  // K^-1 = [a -k12; -k12 a] / det
  double r1 = 1.0 - c, r2 = -0.5 - c, xs = 0.4;
  double ks1 = k(xs, 0.2), ks2 = k(xs, 0.7);
  double w1 = (a * ks1 - k12 * ks2) / det, w2 = (-k12 * ks1 + a * ks2) / det;  // K^-1 k*
  Prediction p = gp.predict(v1(xs), c);
  EXPECT_NEAR(p.mean, c + w1 * r1 + w2 * r2, 1e-12);
  EXPECT_NEAR(p.variance, 1.0 - (w1 * ks1 + w2 * ks2), 1e-12);
  // Log-likelihood: -r^T K^-1 r / 2 - log|K| / 2 - log(2 pi).
  double quad = (a * r1 * r1 - 2 * k12 * r1 * r2 + a * r2 * r2) / det;
  EXPECT_NEAR(gp.log_likelihood(), -0.5 * quad - 0.5 * std::log(det) - std::log(2 * M_PI), 1e-12);
}

TEST(GaussianProcess, SingleObservation) {
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 2), 1e-5);
  Vector x = Vector::Constant(2, 0.5);
  gp.add(x, 3.0, 0.0);
  Prediction at = gp.predict(x, 0.0);
  EXPECT_NEAR(at.mean, 3.0 / (1 + 1e-5), 1e-9);
  EXPECT_NEAR(at.variance, 1 - 1 / (1 + 1e-5), 1e-9);
  EXPECT_NEAR(gp.log_likelihood(), -0.5 * 9 / (1 + 1e-5) - 0.5 * std::log(2 * M_PI * (1 + 1e-5)), 1e-9);
  // Far away the prior (0) and the prior variance come back.
  Prediction far = gp.predict(Vector::Constant(2, 50.0), 0.0);
  EXPECT_NEAR(far.mean, 0.0, 1e-12);
  EXPECT_NEAR(far.variance, 1.0, 1e-12);
}

TEST(GaussianProcess, PriorIsTheMeanWithoutData) {
  GaussianProcess gp(Kernel(KernelType::kMatern52Ard, 1), 1e-5);
  Prediction p = gp.predict(v1(0.3), -7);
  EXPECT_EQ(p.mean, -7);
  EXPECT_EQ(p.variance, 1);
  EXPECT_EQ(gp.log_likelihood(), 0);
}

TEST(GaussianProcess, IncrementalCholeskyEqualsFullFactorisation) {
  Matrix X = Matrix::Random(4, 12).array() * 0.5 + 0.5;
  GaussianProcess inc(Kernel(KernelType::kSquaredExponentialArd, 4), 1e-4);
  for (int i = 0; i < 12; ++i) inc.add(X.col(i), std::sin(3 * X(0, i)) + X(1, i), 0.0);
  GaussianProcess full = inc;
  full.set_hyperparameters(full.kernel().log_params(), full.noise_variance());  // refactorises
  EXPECT_LT((inc.cholesky() - full.cholesky()).norm(), 1e-10);
  EXPECT_NEAR(inc.log_likelihood(), full.log_likelihood(), 1e-9);
}

TEST(GaussianProcess, BatchedPredictionMatchesSingle) {
  GaussianProcess gp(Kernel(KernelType::kMatern52Ard, 3), 1e-5);
  Matrix X = Matrix::Random(3, 6);
  for (int i = 0; i < 6; ++i) gp.add(X.col(i), X(0, i) * X(1, i), 0.1 * i);
  Matrix U = Matrix::Random(3, 20);
  Vector pv = Vector::LinSpaced(20, -1, 1), mean, var;
  gp.predict(U, pv, mean, var);
  for (int j = 0; j < 20; ++j) {
    Prediction p = gp.predict(U.col(j), pv[j]);
    EXPECT_NEAR(mean[j], p.mean, 1e-12);
    EXPECT_NEAR(var[j], p.variance, 1e-12);
  }
}

TEST(GaussianProcess, DuplicatePointsStayFinite) {
  // Zero noise and the same point three times: K is singular, the jitter escalation copes.
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 2), 0.0);
  Vector x = Vector::Constant(2, 0.3);
  gp.add(x, 1.0, 0.0);
  gp.add(x, 1.2, 0.0);
  gp.add(x, 0.8, 0.0);
  EXPECT_GT(gp.jitter(), 0);
  EXPECT_TRUE(std::isfinite(gp.log_likelihood()));
  Prediction p = gp.predict(x, 0.0);
  EXPECT_NEAR(p.mean, 1.0, 1e-3);
  EXPECT_GE(p.variance, 0);
}

TEST(GaussianProcess, HugeAndTinyRewardsAndHighDimensions) {
  for (double scale : {1e-9, 1e9}) {
    GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 50), 1e-5);
    Matrix X = Matrix::Random(50, 8);
    for (int i = 0; i < 8; ++i) gp.add(X.col(i), scale * (i - 4), 0.0);
    Prediction p = gp.predict(X.col(2), 0.0);
    EXPECT_TRUE(std::isfinite(p.mean) && std::isfinite(p.variance));
    EXPECT_NEAR(p.mean / scale, -2.0, 0.01);
    EXPECT_TRUE(std::isfinite(gp.log_likelihood()));
  }
}

TEST(GaussianProcess, RefusesBadObservations) {
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 2), 1e-5);
  EXPECT_THROW(gp.add(Vector::Zero(3), 1.0, 0.0), InputError);
  EXPECT_THROW(gp.add(Vector::Zero(2), NAN, 0.0), InputError);
  EXPECT_THROW(gp.add(Vector::Zero(2), INFINITY, 0.0), InputError);
  EXPECT_THROW(gp.add(Vector::Zero(2), 1.0, NAN), InputError);
  EXPECT_EQ(gp.size(), 0);
}

// An observation whose prior value is uncertain (variance v) is an observation with noise s + v:
// the same closed form as above with a different diagonal term for that point.
TEST(GaussianProcess, PriorVarianceActsAsPerObservationNoise) {
  const double s = 0.01, c = 0.5, v = 0.3;
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 1), s);
  gp.add(v1(0.2), 1.0, c);
  gp.add(v1(0.7), -0.5, c, v);
  EXPECT_EQ(gp.extra_variances()[0], 0.0);
  EXPECT_EQ(gp.extra_variances()[1], v);
  auto k = [](double a, double b) { return std::exp(-0.5 * (a - b) * (a - b)); };
  const double k12 = k(0.2, 0.7), a1 = 1 + s, a2 = 1 + s + v, det = a1 * a2 - k12 * k12;
  const double r1 = 1.0 - c, r2 = -0.5 - c, xs = 0.4, ks1 = k(xs, 0.2), ks2 = k(xs, 0.7);
  // K^-1 = [a2 -k12; -k12 a1] / det
  const double w1 = (a2 * ks1 - k12 * ks2) / det, w2 = (-k12 * ks1 + a1 * ks2) / det;
  const Prediction p = gp.predict(v1(xs), c);
  EXPECT_NEAR(p.mean, c + w1 * r1 + w2 * r2, 1e-12);
  EXPECT_NEAR(p.variance, 1.0 - (w1 * ks1 + w2 * ks2), 1e-12);
  const double quad = (a2 * r1 * r1 - 2 * k12 * r1 * r2 + a1 * r2 * r2) / det;
  EXPECT_NEAR(gp.log_likelihood(), -0.5 * quad - 0.5 * std::log(det) - std::log(2 * M_PI), 1e-12);
  // Refactorising (new hyper-parameters) keeps the extra variance.
  GaussianProcess same = gp;
  same.set_hyperparameters(gp.kernel().log_params(), s);
  EXPECT_NEAR(same.log_likelihood(), gp.log_likelihood(), 1e-12);
  EXPECT_THROW(gp.add(v1(0.1), 1.0, c, -1.0), InputError);
  EXPECT_THROW(gp.add(v1(0.1), 1.0, c, NAN), InputError);
  EXPECT_EQ(gp.size(), 2);
}

// The prior scaling is the GP of Rasmussen & Williams 2.7 with the basis h(x) = [P(x), 1] and
// beta ~ N([1, 0], diag(s_a^2, s_b^2)): the same mean P, the covariance k + s_a^2 P P' + s_b^2.
// Checked against that covariance written out densely.
TEST(GaussianProcess, PriorScalingIsTheBasisFunctionGp) {
  const PriorScaling scaling{0.7, 0.4};
  const double noise = 1e-3;
  auto P = [](double x) { return 2.0 * x - 0.5; };
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 1), noise, scaling);
  const std::vector<double> xs{0.1, 0.45, 0.8}, ys{-0.9, 0.6, 0.2};
  for (std::size_t i = 0; i < xs.size(); ++i) gp.add(v1(xs[i]), ys[i], P(xs[i]));
  auto k = [&](double a, double b) { return std::exp(-0.5 * (a - b) * (a - b)) + 0.49 * P(a) * P(b) + 0.16; };
  Matrix K(3, 3);
  Vector r(3);
  for (int i = 0; i < 3; ++i) {
    r[i] = ys[i] - P(xs[i]);
    for (int j = 0; j < 3; ++j) K(i, j) = k(xs[i], xs[j]) + (i == j ? noise : 0.0);
  }
  const Matrix Kinv = K.inverse();
  const double x = 0.6;
  Vector ks(3);
  for (int i = 0; i < 3; ++i) ks[i] = k(xs[i], x);
  const Prediction p = gp.predict(v1(x), P(x));
  EXPECT_NEAR(p.mean, P(x) + ks.dot(Kinv * r), 1e-10);
  EXPECT_NEAR(p.variance, k(x, x) - ks.dot(Kinv * ks), 1e-10);
  const double ll = -0.5 * r.dot(Kinv * r) - 0.5 * std::log(K.determinant()) - 1.5 * std::log(2 * M_PI);
  EXPECT_NEAR(gp.log_likelihood(), ll, 1e-10);
  // Without data: the prior and its widened variance.
  GaussianProcess empty(Kernel(KernelType::kSquaredExponentialArd, 1), noise, scaling);
  EXPECT_NEAR(empty.predict(v1(0.3), 2.0).variance, 1 + 0.49 * 4 + 0.16, 1e-12);
  // A prior wrong by a constant offset is likelier with the offset integrated out.
  GaussianProcess exact(Kernel(KernelType::kSquaredExponentialArd, 1), noise);
  GaussianProcess offset(Kernel(KernelType::kSquaredExponentialArd, 1), noise, PriorScaling{0, 2.0});
  for (double xi : {0.0, 6.0, 12.0}) {  // far apart: independent under the kernel alone
    exact.add(v1(xi), -1.5, 0.0);
    offset.add(v1(xi), -1.5, 0.0);
  }
  EXPECT_GT(offset.log_likelihood(), exact.log_likelihood() + 1.0);
  // Far from every point: the learnt offset (-1.5 x 12 / 13 with s_b^2 = 4), not the prior's 0.
  EXPECT_NEAR(offset.predict(v1(30.0), 0.0).mean, -1.5 * 12 / 13, 1e-3);
  EXPECT_NEAR(exact.predict(v1(30.0), 0.0).mean, 0.0, 1e-12);
  EXPECT_THROW(GaussianProcess(Kernel(KernelType::kSquaredExponentialArd, 1), noise, PriorScaling{-1, 0}), InputError);
}

// Explicit basis functions: two priors mixed with weights beta ~ N(b, B) plus an offset, against
// Rasmussen & Williams eq. 2.41-2.42 written in their own form (the weights' posterior from
// B^-1 + H K_y^-1 H^T, K_y the kernel matrix without the basis), not the full-covariance form the
// GP computes.
TEST(GaussianProcess, ExplicitBasisMatchesRasmussenWilliams241) {
  const double noise = 1e-3;
  auto h = [](double x) {
    Vector f(3);
    f << 2.0 * x - 0.5, std::cos(3.0 * x), 1.0;
    return f;
  };
  Vector b(3), B(3);
  b << 0.5, 0.5, 0.0;
  B << 0.09, 0.36, 0.16;
  GaussianProcess gp = GaussianProcess::with_basis(Kernel(KernelType::kSquaredExponentialArd, 1), noise, B);
  EXPECT_TRUE(gp.explicit_basis());
  const std::vector<double> xs{0.1, 0.45, 0.8, 1.6}, ys{-0.9, 0.6, 0.2, 1.1};
  const int n = 4;
  for (int i = 0; i < n; ++i) gp.add(v1(xs[i]), ys[i], h(xs[i]).dot(b), 0.0, h(xs[i]));
  auto k = [](double a, double c) { return std::exp(-0.5 * (a - c) * (a - c)); };
  Matrix Ky(n, n), H(3, n);  // R&W's H: q x n
  Vector y(n);
  for (int i = 0; i < n; ++i) {
    y[i] = ys[i];
    H.col(i) = h(xs[i]);
    for (int j = 0; j < n; ++j) Ky(i, j) = k(xs[i], xs[j]) + (i == j ? noise : 0.0);
  }
  const Matrix Kyi = Ky.inverse();
  const Matrix Binv = B.cwiseInverse().asDiagonal();
  const Matrix A = (Binv + H * Kyi * H.transpose()).inverse();
  const Vector beta = A * (H * Kyi * y + Binv * b);  // eq. 2.41
  EXPECT_LT((gp.basis_weight_shift() - (beta - b)).norm(), 1e-9);
  const double x = 0.6;
  Vector ks(n);
  for (int i = 0; i < n; ++i) ks[i] = k(xs[i], x);
  Eigen::ArrayXd mean, variance;
  gp.predict_rows(Matrix::Constant(1, 1, x), Vector::Constant(1, h(x).dot(b)), h(x).transpose(), mean, variance);
  const Vector R = h(x) - H * Kyi * ks;  // eq. 2.42's R
  EXPECT_NEAR(mean[0], h(x).dot(beta) + ks.dot(Kyi * (y - H.transpose() * beta)), 1e-9);
  EXPECT_NEAR(variance[0], 1.0 - ks.dot(Kyi * ks) + R.dot(A * R), 1e-9);
  // The evidence: y ~ N(H^T b, K_y + H^T B H).
  const Matrix C = Ky + H.transpose() * B.asDiagonal() * H;
  const Vector r = y - H.transpose() * b;
  EXPECT_NEAR(gp.log_likelihood(),
              -0.5 * r.dot(C.inverse() * r) - 0.5 * std::log(C.determinant()) - 0.5 * n * std::log(2 * M_PI), 1e-9);
}

// Known weights (zero variances) are the plain GP whose prior is the weighted sum; [P, 1] with
// [s_a^2, s_b^2] is the prior scaling.
TEST(GaussianProcess, ExplicitBasisSpecialCases) {
  const double noise = 1e-3;
  const Kernel kernel(KernelType::kSquaredExponentialArd, 1);
  auto P1 = [](double x) { return 2.0 * x - 0.5; };
  auto P2 = [](double x) { return std::cos(3.0 * x); };
  GaussianProcess known = GaussianProcess::with_basis(kernel, noise, Vector::Zero(2));
  GaussianProcess mixed(kernel, noise);
  GaussianProcess scaled(kernel, noise, PriorScaling{0.7, 0.4});
  GaussianProcess as_basis = GaussianProcess::with_basis(kernel, noise, Vector{{0.49, 0.16}});
  for (double x : {0.1, 0.45, 0.8}) {
    const double y = std::sin(4 * x), m = 0.3 * P1(x) + 0.7 * P2(x);
    known.add(v1(x), y, m, 0.0, Vector{{P1(x), P2(x)}});
    mixed.add(v1(x), y, m);
    scaled.add(v1(x), y, P1(x));
    as_basis.add(v1(x), y, P1(x), 0.0, Vector{{P1(x), 1.0}});
  }
  Eigen::ArrayXd m1, v1_, m2, v2;
  const double x = 0.6, m = 0.3 * P1(x) + 0.7 * P2(x);
  known.predict_rows(Matrix::Constant(1, 1, x), Vector::Constant(1, m), Matrix{{P1(x), P2(x)}}, m1, v1_);
  const Prediction plain = mixed.predict(v1(x), m);
  EXPECT_NEAR(m1[0], plain.mean, 1e-12);
  EXPECT_NEAR(v1_[0], plain.variance, 1e-12);
  EXPECT_NEAR(known.log_likelihood(), mixed.log_likelihood(), 1e-12);
  EXPECT_LT(known.basis_weight_shift().norm(), 1e-15);
  as_basis.predict_rows(Matrix::Constant(1, 1, x), Vector::Constant(1, P1(x)), Matrix{{P1(x), 1.0}}, m2, v2);
  const Prediction s = scaled.predict(v1(x), P1(x));
  EXPECT_NEAR(m2[0], s.mean, 1e-12);
  EXPECT_NEAR(v2[0], s.variance, 1e-12);
  EXPECT_NEAR(as_basis.log_likelihood(), scaled.log_likelihood(), 1e-12);
  EXPECT_LT((as_basis.basis_weight_shift() - scaled.basis_weight_shift()).norm(), 1e-12);
  // Bad input: wrong feature count, features missing or given to a GP without explicit basis,
  // non-finite features, negative variances; nothing is added then.
  EXPECT_THROW(known.add(v1(0.2), 0.0, 0.0, 0.0, Vector{{1.0}}), InputError);
  EXPECT_THROW(known.add(v1(0.2), 0.0, 0.0), InputError);
  EXPECT_THROW(known.add(v1(0.2), 0.0, 0.0, 0.0, Vector{{NAN, 1.0}}), InputError);
  EXPECT_THROW(mixed.add(v1(0.2), 0.0, 0.0, 0.0, Vector{{1.0, 1.0}}), InputError);
  EXPECT_THROW(known.predict(v1(0.2), 0.0), InputError);
  EXPECT_THROW(known.predict_rows(Matrix::Constant(1, 1, x), Vector::Constant(1, m), Matrix{{P1(x)}}, m1, v1_),
               InputError);
  EXPECT_THROW(GaussianProcess::with_basis(kernel, noise, Vector{{-1.0}}), InputError);
  EXPECT_EQ(known.size(), 3);
  EXPECT_EQ(mixed.size(), 3);
}

// The prior's gap g: every observation's prior value is off by an error of its own, N(0, g), so g
// joins the noise on the diagonal, and a prediction (a new policy) carries g too. Closed form with
// two points, as above.
TEST(GaussianProcess, GapVarianceJoinsTheDiagonalAndEveryPrediction) {
  const double s = 0.01, g = 0.25, c = 0.5;
  GaussianProcess gp(Kernel(KernelType::kSquaredExponentialArd, 1), s, {}, g);
  EXPECT_EQ(gp.gap_variance(), g);
  gp.add(v1(0.2), 1.0, c);
  gp.add(v1(0.7), -0.5, c);
  auto k = [](double a, double b) { return std::exp(-0.5 * (a - b) * (a - b)); };
  const double k12 = k(0.2, 0.7), a = 1 + s + g, det = a * a - k12 * k12;
  const double r1 = 1.0 - c, r2 = -0.5 - c, xs = 0.4, ks1 = k(xs, 0.2), ks2 = k(xs, 0.7);
  const double w1 = (a * ks1 - k12 * ks2) / det, w2 = (-k12 * ks1 + a * ks2) / det;
  const Prediction p = gp.predict(v1(xs), c);
  EXPECT_NEAR(p.mean, c + w1 * r1 + w2 * r2, 1e-12);
  EXPECT_NEAR(p.variance, 1.0 + g - (w1 * ks1 + w2 * ks2), 1e-12);
  const double quad = (a * r1 * r1 - 2 * k12 * r1 * r2 + a * r2 * r2) / det;
  EXPECT_NEAR(gp.log_likelihood(), -0.5 * quad - 0.5 * std::log(det) - std::log(2 * M_PI), 1e-12);
  // The fit sees the same matrix: its diagonal holds g (extra_covariance, never fitted).
  EXPECT_NEAR(gp.extra_covariance()(0, 0), g, 1e-15);
  EXPECT_THROW(GaussianProcess(Kernel(KernelType::kSquaredExponentialArd, 1), s, {}, -1.0), InputError);
  EXPECT_THROW(GaussianProcess(Kernel(KernelType::kSquaredExponentialArd, 1), s, {}, NAN), InputError);
}

// Regression to the mean: with truths T ~ N(c, V) and values P = T + e, e ~ N(0, g), the truth
// given P is N(c + s (P - c), s g), s = V / (V + g) (the bivariate normal's conditional, written
// here from its moments). An empty shrunk GP predicts exactly that on top of its sigma_f^2; with
// data it is the plain GP given the shrunk values, their variances x s^2 and the gap s g.
TEST(GaussianProcess, ShrinkToMeanIsTheTruthsConditionalGivenThePrediction) {
  const double noise = 0.01, g = 0.36, c = 0.4, V = 0.64;
  const Kernel kernel(KernelType::kSquaredExponentialArd, 1);
  GaussianProcess shrunk(kernel, noise, {}, g);
  shrunk.shrink_to_mean(c, V);
  const double cov_tp = V, var_p = V + g;  // Cov(T, P) and Var(P)
  const double P = 1.9, s = cov_tp / var_p;
  EXPECT_NEAR(shrunk.prior_shrinkage().factor, s, 1e-15);
  EXPECT_NEAR(shrunk.gap_variance(), V - cov_tp * cov_tp / var_p, 1e-15);  // Var(T | P)
  const Prediction empty = shrunk.predict(v1(0.3), P);
  EXPECT_NEAR(empty.mean, c + cov_tp / var_p * (P - c), 1e-15);
  EXPECT_NEAR(empty.variance, 1.0 + V - cov_tp * cov_tp / var_p, 1e-15);

  GaussianProcess plain(kernel, noise, {}, s * g);
  const double p1 = 1.2, p2 = -0.3, v2 = 0.05;
  shrunk.add(v1(0.2), 1.0, p1);
  shrunk.add(v1(0.7), -0.5, p2, v2);
  plain.add(v1(0.2), 1.0, c + s * (p1 - c));
  plain.add(v1(0.7), -0.5, c + s * (p2 - c), s * s * v2);
  for (double x : {0.0, 0.45, 0.9}) {
    const Prediction a = shrunk.predict(v1(x), P), b = plain.predict(v1(x), c + s * (P - c));
    EXPECT_NEAR(a.mean, b.mean, 1e-13);
    EXPECT_NEAR(a.variance, b.variance, 1e-13);
  }
  EXPECT_NEAR(shrunk.log_likelihood(), plain.log_likelihood(), 1e-13);
  // The batched path the candidate search takes shrinks the same way.
  Eigen::ArrayXd m, var;
  shrunk.predict_rows(Matrix{{0.45}, {0.9}}, Vector{{P, p1}}, m, var);
  EXPECT_NEAR(m[0], shrunk.predict(v1(0.45), P).mean, 1e-13);
  EXPECT_NEAR(m[1], shrunk.predict(v1(0.9), p1).mean, 1e-13);
}

TEST(GaussianProcess, ShrinkToMeanKeepsAnExactPriorAndRefusesWhatItCannotShrink) {
  const Kernel kernel(KernelType::kSquaredExponentialArd, 1);
  GaussianProcess exact(kernel, 0.01);
  exact.shrink_to_mean(0.0, 1.0);
  EXPECT_FALSE(exact.prior_shrinkage().active());  // no gap: the values are the truths' means
  EXPECT_EQ(exact.predict(v1(0.5), 2.5).mean, 2.5);
  GaussianProcess gap(kernel, 0.01, {}, 0.5);
  EXPECT_THROW(gap.shrink_to_mean(0.0, 0.0), InputError);
  EXPECT_THROW(gap.shrink_to_mean(NAN, 1.0), InputError);
  gap.add(v1(0.2), 1.0, 0.5);
  EXPECT_THROW(gap.shrink_to_mean(0.0, 1.0), InputError);  // after an observation
  GaussianProcess basis = GaussianProcess::with_basis(kernel, 0.01, Vector{{1.0}});
  EXPECT_THROW(basis.shrink_to_mean(0.0, 1.0), InputError);
}
