// The gap prior (bo/gap_prior.hpp): the marginal likelihood over the gap against the densities
// computed here with dense algebra and against a numerical integral over a continuous hyper-prior,
// the learned gaps of an exact, a noisy and a wrong prior, determinism, and bad values refused.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <memory>

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/bo/gap_prior.hpp"
#include "mlei/bo/optimizer.hpp"
#include "mlei/bo/options_json.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"
#include "mlei/prior/map_prior.hpp"

using namespace mlei;
using namespace mlei::bo;

namespace {

// A prior over a 1-D line of `values.size()` cells, a value per cell.
prior::PriorPtr line_prior(const std::string& name, const Vector& values) {
  return std::make_shared<prior::MapPrior>(name, CellLayout::uniform(1, static_cast<int>(values.size())), values);
}

// The optimiser's fixed GP (no fit): SE with length scale ell and sigma_f over the unit line.
Options fixed_model(double ell, double sf, GapPrior gap) {
  Options o;
  o.initial_samples = 0;
  o.fit_hyperparameters = false;
  o.reward_unit = RewardUnit::kAbsolute;
  o.fit.initial_length_scale = ell;
  o.fit.initial_signal_std = sf;
  o.noise_variance = 1e-4;
  o.gap = std::move(gap);
  return o;
}

// log N(r; 0, sf^2 exp(-d^2 / 2 ell^2) + (noise + g) I), by LU: independent of the GP's Cholesky.
double log_density(const Vector& u, const Vector& r, double ell, double sf, double noise, double g) {
  const Eigen::Index n = u.size();
  Matrix K(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      K(i, j) = sf * sf * std::exp(-0.5 * std::pow((u[i] - u[j]) / ell, 2)) + (i == j ? noise + g : 0.0);
  const Eigen::FullPivLU<Matrix> lu(K);
  return -0.5 * r.dot(lu.solve(r)) - 0.5 * std::log(lu.determinant()) - 0.5 * n * std::log(2 * M_PI);
}

}  // namespace

TEST(GapPrior, WeightsAndBadValues) {
  EXPECT_TRUE(GapPrior::exact().is_exact());
  EXPECT_FALSE(GapPrior::learned().is_exact());
  EXPECT_NO_THROW(GapPrior::learned().validate());
  const GapPrior g{{0, 1, 2}, {1, 2, 1}};
  const std::vector<double> w = g.log_weights();
  EXPECT_NEAR(std::exp(w[0]), 0.25, 1e-15);
  EXPECT_NEAR(std::exp(w[1]), 0.5, 1e-15);
  EXPECT_NEAR(std::exp(GapPrior{{0, 1, 2, 3}, {}}.log_weights()[2]), 0.25, 1e-15);
  for (const GapPrior& bad :
       {GapPrior{{}, {}}, GapPrior{{-0.1, 1}, {}}, GapPrior{{0, 1, 1}, {}}, GapPrior{{0, 2, 1}, {}},
        GapPrior{{0, NAN}, {}}, GapPrior{{0, 1}, {1}}, GapPrior{{0, 1}, {1, 0}}, GapPrior{{0, 1}, {1, INFINITY}}})
    EXPECT_THROW(bad.validate(), InputError);
  // Through the options and their JSON: named by key.
  Options o;
  o.gap = GapPrior{{0, 2, 1}, {}};
  EXPECT_THROW(o.validate(1), InputError);
  // The JSON reader takes the values as given; validate() (where the priors are known) refuses them.
  EXPECT_THROW(options_from_json(nlohmann::json{{"gap_stds", {0.5, -1}}}).validate(1), InputError);
  EXPECT_THROW(options_from_json(nlohmann::json{{"gap_stds", "wide"}}), InputError);
  EXPECT_THROW(options_from_json(nlohmann::json{{"gap_weights", {1, "a"}}}), InputError);
  EXPECT_EQ(options_from_json(nlohmann::json{{"gap_stds", {0, 0.5}}, {"gap_weights", {3, 1}}}).gap,
            (GapPrior{{0, 0.5}, {3, 1}}));
  // The gap is integrated into EI: not with UCB, nor with the prior combination.
  Options ucb;
  ucb.gap = GapPrior::learned();
  ucb.acquisition.kind = acquisition::AcquisitionKind::kUcb;
  ucb.selection = "fixed";
  EXPECT_THROW(ucb.validate(1), InputError);
  Options combine;
  combine.gap = GapPrior::learned();
  combine.selection = "combine";
  EXPECT_THROW(combine.validate(1), InputError);
}

TEST(GapPrior, IntegrationIsTheWeightedSumAndOneValueIsTheLikelihoodItself) {
  const GapPrior g{{0, 0.5, 1}, {2, 1, 1}};
  const GapPosterior post = integrate_gap(g, {-3.0, -1.0, -2.0});
  const double m = 0.5 * std::exp(-3.0) + 0.25 * std::exp(-1.0) + 0.25 * std::exp(-2.0);
  EXPECT_NEAR(post.log_marginal, std::log(m), 1e-14);
  EXPECT_NEAR(std::exp(post.log_weights[1]), 0.25 * std::exp(-1.0) / m, 1e-14);
  EXPECT_NEAR(post.mean_std, (0.25 * std::exp(-1.0) * 0.5 + 0.25 * std::exp(-2.0)) / m, 1e-14);
  // Likelihoods far below what exp() can represent still compare.
  const GapPosterior tiny = integrate_gap(g, {-5000.0, -4000.0, -4001.0});
  EXPECT_NEAR(tiny.log_marginal, -4000.0 + std::log(0.25 + 0.25 * std::exp(-1.0)), 1e-9);
  EXPECT_EQ(integrate_gap(GapPrior::exact(), {-7.25}).log_marginal, -7.25);
  EXPECT_THROW(integrate_gap(g, {-1.0}), InputError);
}

// The optimiser's log-likelihoods are log sum_k pi_k N(r; 0, K + (noise + d_k^2) I), the densities
// computed here by LU, and for a group the product of its priors' densities inside the sum (one
// gap per group). With a hyper-prior on a fine grid they approach a numerical integral of the
// density over a continuous hyper-prior (a half-normal of scale 0.5, Simpson's rule).
TEST(GapPrior, MarginalLikelihoodEqualsTheDensitiesSummedOverTheGap) {
  const int cells = 8;
  Vector a(cells), b(cells);
  a << 0.1, 0.5, 0.9, 0.4, 0.2, 0.8, 0.3, 0.6;
  b << 0.6, 0.2, 0.1, 0.7, 0.5, 0.3, 0.9, 0.4;
  const Matrix centres = CellLayout::uniform(1, cells).cell_centers();
  const double ell = 0.3, sf = 0.4, noise = 1e-4;
  const GapPrior gap{{0, 0.2, 0.6}, {1, 2, 1}};
  Options o = fixed_model(ell, sf, gap);
  o.likelihood_groups = {0, 0};
  Optimizer opt(Box::unit(1), centres, {line_prior("a", a), line_prior("b", b)}, o);
  const std::vector<int> told{1, 4, 6};
  const std::vector<double> rewards{0.7, 0.1, 0.5};
  Vector u(3), ra(3), rb(3);
  for (int t = 0; t < 3; ++t) {
    opt.tell(centres.col(told[t]), rewards[t]);
    u[t] = centres(0, told[t]);
    ra[t] = rewards[t] - a[told[t]];
    rb[t] = rewards[t] - b[told[t]];
  }
  const Suggestion s = opt.ask();
  const std::vector<double> log_pi = gap.log_weights();
  std::vector<double> own_a, group;
  for (std::size_t k = 0; k < 3; ++k) {
    const double g = gap.stds[k] * gap.stds[k];
    own_a.push_back(log_pi[k] + log_density(u, ra, ell, sf, noise, g));
    group.push_back(log_pi[k] + log_density(u, ra, ell, sf, noise, g) + log_density(u, rb, ell, sf, noise, g));
  }
  auto lse = [](const std::vector<double>& v) {
    double top = *std::max_element(v.begin(), v.end()), sum = 0;
    for (double x : v) sum += std::exp(x - top);
    return top + std::log(sum);
  };
  EXPECT_NEAR(s.log_likelihoods[0], lse(own_a), 1e-9);
  // The group's marginal is the score's weight: the suggestion's score minus its log EI.
  EXPECT_NEAR(s.score - s.acquisition, lse(group), 1e-9);
  // The posterior mean gap of the group.
  double mean = 0, total = 0;
  for (std::size_t k = 0; k < 3; ++k) mean += std::exp(group[k]) * gap.stds[k], total += std::exp(group[k]);
  ASSERT_EQ(s.gap_stds.size(), 2u);
  EXPECT_NEAR(s.gap_stds[0], mean / total, 1e-9);
  EXPECT_EQ(s.gap_stds[0], s.gap_stds[1]);

  // A continuous hyper-prior: p(delta) = 2 phi(delta / 0.5) / 0.5 on [0, inf), as a fine grid
  // (trapezoid weights) in the optimiser and by Simpson's rule here, over [0, 4].
  const double scale = 0.5, top = 4.0;
  auto density = [&](double d) { return std::exp(-0.5 * d * d / (scale * scale)); };
  GapPrior fine;
  fine.stds.clear();
  const int grid = 401;
  for (int i = 0; i < grid; ++i) {
    const double d = top * i / (grid - 1);
    fine.stds.push_back(d);
    fine.weights.push_back(density(d) * (i == 0 || i == grid - 1 ? 0.5 : 1.0));
  }
  Options c = fixed_model(ell, sf, fine);
  Optimizer cont(Box::unit(1), centres, {line_prior("a", a)}, c);
  for (int t = 0; t < 3; ++t) cont.tell(centres.col(told[t]), rewards[t]);
  const double marginal = cont.ask().log_likelihoods[0];
  const int m = 2000;  // Simpson panels
  double num = 0, den = 0;
  for (int i = 0; i <= m; ++i) {
    const double d = top * i / m, w = (i == 0 || i == m) ? 1 : (i % 2 ? 4 : 2);
    num += w * density(d) * std::exp(log_density(u, ra, ell, sf, noise, d * d));
    den += w * density(d);
  }
  EXPECT_NEAR(marginal, std::log(num / den), 1e-5);
}

// Three priors of one true reward: one exact, one off by N(0, 0.3^2) at every cell, one wrong.
// The trials teach each its gap: the exact one keeps it near 0, the noisy one learns about 0.3,
// and the likelihoods order them exact > noisy > wrong.
TEST(GapPrior, TheTrialsLearnEachPriorsGap) {
  const int cells = 200;
  const Matrix centres = CellLayout::uniform(1, cells).cell_centers();
  Vector truth(cells), noisy(cells), wrong(cells);
  Rng rng(17);
  for (int i = 0; i < cells; ++i) {
    const double x = centres(0, i);
    truth[i] = std::sin(6 * x) + 0.5 * x;
    noisy[i] = truth[i] + 0.3 * rng.normal();
    wrong[i] = -std::sin(6 * x);
  }
  const GapPrior gap{{0, 0.05, 0.1, 0.2, 0.3, 0.45, 0.7, 1, 1.5}, {}};
  Options o = fixed_model(0.5, 0.1, gap);
  Optimizer opt(Box::unit(1), centres,
                {line_prior("exact", truth), line_prior("noisy", noisy), line_prior("wrong", wrong)}, o);
  for (int t = 0; t < 25; ++t) {
    const int i = static_cast<int>(rng.index(cells));
    opt.tell(centres.col(i), truth[i]);
  }
  const Suggestion s = opt.ask();
  ASSERT_EQ(s.gap_stds.size(), 3u);
  EXPECT_LT(s.gap_stds[0], 0.03);
  EXPECT_GT(s.gap_stds[1], 0.2);
  EXPECT_LT(s.gap_stds[1], 0.45);
  EXPECT_GT(s.gap_stds[2], 0.5);
  EXPECT_GT(s.log_likelihoods[0], s.log_likelihoods[1]);
  EXPECT_GT(s.log_likelihoods[1], s.log_likelihoods[2]);
  EXPECT_EQ(s.prior, 0);  // MLEI runs the exact prior
  // The most probable component is what model(p) shows.
  const std::vector<double>& w = opt.gap_log_weights(1);
  const auto k = std::max_element(w.begin(), w.end()) - w.begin();
  EXPECT_EQ(&opt.model(1), &opt.model(1, static_cast<int>(k)));
  EXPECT_THROW(opt.model(1, gap.size()), InputError);
}

// Over a box (function priors, the continuous search): the same learned gaps, the exact prior
// trusted, and the suggestion's acquisition the mixture's log sum_k w_k EI_k at the point.
TEST(GapPrior, TheTrialsLearnEachPriorsGapOverABox) {
  const auto truth = [](double x) { return std::sin(6 * x) + 0.5 * x; };
  const auto prior = [](const std::string& name, std::function<double(double)> f) -> prior::PriorPtr {
    return std::make_shared<prior::FunctionPrior>(name, [f](const Vector& x) { return f(x[0]); });
  };
  // "off": the truth plus a quick wiggle no smooth residual at these length scales follows.
  const GapPrior gap{{0, 0.05, 0.1, 0.2, 0.3, 0.45, 0.7, 1, 1.5}, {}};
  Options o = fixed_model(0.5, 0.1, gap);
  o.initial_samples = 1;
  Optimizer opt(Box::unit(1),
                {prior("exact", truth), prior("off", [&](double x) { return truth(x) + 0.3 * std::sin(97 * x); }),
                 prior("wrong", [](double x) { return -std::sin(6 * x); })},
                o);
  Rng rng(3);
  for (int t = 0; t < 25; ++t) {
    const double x = rng.uniform();
    opt.tell(Vector::Constant(1, x), truth(x));
  }
  const Suggestion s = opt.ask();
  ASSERT_EQ(s.gap_stds.size(), 3u);
  EXPECT_LT(s.gap_stds[0], 0.03);
  EXPECT_GT(s.gap_stds[1], 0.1);
  EXPECT_GT(s.gap_stds[2], s.gap_stds[1]);
  EXPECT_GT(s.log_likelihoods[0], s.log_likelihoods[1]);
  EXPECT_GT(s.log_likelihoods[1], s.log_likelihoods[2]);
  EXPECT_EQ(s.prior, 0);
  double sum = 0;
  const std::vector<double>& w = opt.gap_log_weights(0);
  for (int k = 0; k < static_cast<int>(gap.size()); ++k) {
    const gp::GaussianProcess& m = opt.model(0, k);
    const gp::Prediction p = m.predict(s.x, truth(s.x[0]));
    sum += std::exp(w[static_cast<std::size_t>(k)]) *
           acquisition::expected_improvement(p.mean, std::sqrt(p.variance), m.best_reward());
  }
  EXPECT_NEAR(s.acquisition, std::log(sum), 1e-9 * std::abs(std::log(sum)));
}

// With an exact gap prior the optimiser is the paper's model (one GP per prior); with a gap prior
// it is deterministic for a seed whatever the threads, fits included.
TEST(GapPrior, DeterministicWhateverTheThreads) {
  const int cells = 60;
  const Matrix centres = CellLayout::uniform(1, cells).cell_centers();
  Vector a(cells), b(cells);
  for (int i = 0; i < cells; ++i) a[i] = std::cos(5 * centres(0, i)), b[i] = centres(0, i);
  auto run = [&](int threads) {
    Options o;
    o.initial_samples = 0;
    o.gap = GapPrior::learned();
    o.likelihood_groups = {0, 1};
    o.threads = threads;
    Optimizer opt(Box::unit(1), centres, {line_prior("a", a), line_prior("b", b)}, o);
    opt.run([](const Vector& x) { return std::sin(9 * x[0]); }, 8);
    return opt.trace();
  };
  const Trace one = run(1), two = run(2);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].candidate, two[i].candidate);
    EXPECT_EQ(one[i].prior, two[i].prior);
    EXPECT_EQ(one[i].log_likelihoods, two[i].log_likelihoods);
    EXPECT_EQ(one[i].gap_stds, two[i].gap_stds);
  }
  EXPECT_TRUE(one[0].gap_stds.empty());  // the first trial is the priors' best: no data yet
  EXPECT_EQ(one[1].gap_stds.size(), 2u);
}

// With gap_shrinkage, under gap value delta a prior's values regress to their mean c over the
// candidates by s = V / (V + delta^2) (V their variance there) and the gap is s delta^2: the
// log-likelihoods are the densities of the residuals from the shrunk values, summed over the gap.
TEST(GapPrior, ShrinkageRegressesEachPriorsValuesToItsMeanByTheGap) {
  const int cells = 8;
  Vector a(cells);
  a << 0.1, 0.5, 0.9, 0.4, 0.2, 0.8, 0.3, 0.6;
  const Matrix centres = CellLayout::uniform(1, cells).cell_centers();
  const double ell = 0.3, sf = 0.4, noise = 1e-4;
  GapPrior gap{{0, 0.2, 0.6}, {1, 2, 1}};
  gap.shrink = true;
  Optimizer opt(Box::unit(1), centres, {line_prior("a", a)}, fixed_model(ell, sf, gap));
  const std::vector<int> told{1, 4, 6};
  const std::vector<double> rewards{0.7, 0.1, 0.5};
  for (int t = 0; t < 3; ++t) opt.tell(centres.col(told[t]), rewards[t]);
  const double c = a.mean(), V = (a.array() - c).square().mean();
  const std::vector<double> log_pi = gap.log_weights();
  std::vector<double> joint;
  Vector u(3), r(3);
  for (std::size_t k = 0; k < 3; ++k) {
    const double d2 = gap.stds[k] * gap.stds[k], s = V / (V + d2);
    for (int t = 0; t < 3; ++t) u[t] = centres(0, told[t]), r[t] = rewards[t] - (c + s * (a[told[t]] - c));
    joint.push_back(log_pi[k] + log_density(u, r, ell, sf, noise, s * d2));
    EXPECT_NEAR(opt.model(0, static_cast<int>(k)).prior_shrinkage().factor, s, 1e-14);
  }
  const double top = *std::max_element(joint.begin(), joint.end());
  double sum = 0;
  for (double x : joint) sum += std::exp(x - top);
  EXPECT_NEAR(opt.ask().log_likelihoods[0], top + std::log(sum), 1e-9);

  // Off, the same trials give the unshrunk model; an exact gap shrinks nothing.
  gap.shrink = false;
  Optimizer plain(Box::unit(1), centres, {line_prior("a", a)}, fixed_model(ell, sf, gap));
  EXPECT_FALSE(plain.model(0, 2).prior_shrinkage().active());
  GapPrior exact = GapPrior::exact();
  exact.shrink = true;
  Optimizer same(Box::unit(1), centres, {line_prior("a", a)}, fixed_model(ell, sf, exact));
  EXPECT_FALSE(same.model(0, 0).prior_shrinkage().active());
  // The JSON key, and a continuous search (no candidates to take the mean over) refused.
  EXPECT_TRUE(options_from_json(nlohmann::json{{"gap_shrinkage", true}}).gap.shrink);
  EXPECT_THROW(options_from_json(nlohmann::json{{"gap_shrinkage", "yes"}}), InputError);
  Options box = fixed_model(ell, sf, GapPrior{{0, 0.5}, {}, true});
  box.initial_samples = 1;
  EXPECT_THROW(Optimizer(Box::unit(1), {line_prior("a", a)}, box), InputError);
}
