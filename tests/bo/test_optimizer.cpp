#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/bo/optimizer.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/interrupt.hpp"
#include "mlei/prior/map_prior.hpp"
#include "mlei/selection/combine.hpp"

using namespace mlei;
using namespace mlei::bo;

namespace {
// Bumps centred at different points: prior k predicts a maximum at centre k.
prior::PriorPtr bump(const Vector& centre, const std::string& name) {
  return std::make_shared<prior::FunctionPrior>(name,
                                                [centre](const Vector& x) { return -(x - centre).squaredNorm(); });
}

std::vector<prior::PriorPtr> bump_priors(std::vector<Vector>& centres) {
  std::vector<prior::PriorPtr> priors;
  for (std::size_t k = 0; k < centres.size(); ++k) priors.push_back(bump(centres[k], "bump" + std::to_string(k)));
  return priors;
}

std::vector<Vector> three_centres() {
  Vector a(2), b(2), c(2);
  a << 0.2, 0.8;
  b << 0.7, 0.3;
  c << 0.5, 0.5;
  return {a, b, c};
}

Matrix grid_candidates(int per_side) {
  Matrix X(2, per_side * per_side);
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j) X.col(i * per_side + j) << i / (per_side - 1.0), j / (per_side - 1.0);
  return X;
}
}  // namespace

TEST(Optimizer, MleiSelectsThePriorThatGeneratedTheData) {
  std::vector<Vector> centres = three_centres();
  auto priors = bump_priors(centres);
  Vector truth = centres[1];
  auto objective = [&](const Vector& x) { return -(x - truth).squaredNorm() + 0.01 * std::sin(10 * x[0]); };
  Options o;
  o.seed = 3;
  Optimizer opt(Box::unit(2), grid_candidates(41), priors, o);
  opt.run(objective, 8);
  const Trace& t = opt.trace();
  for (int i = 3; i < 8; ++i) {
    EXPECT_EQ(t[i].prior, 1) << "iteration " << i;
    EXPECT_GT(t[i].log_likelihoods[1], t[i].log_likelihoods[0]);
    EXPECT_GT(t[i].log_likelihoods[1], t[i].log_likelihoods[2]);
  }
  EXPECT_GT(opt.best_reward(), -1e-3);  // found the optimum (0 at the centre, on the grid)
}

TEST(Optimizer, ContinuousMleiFindsTheOptimumFast) {
  std::vector<Vector> centres = three_centres();
  auto priors = bump_priors(centres);
  Box space(Vector::Constant(2, -1.0), Vector::Constant(2, 1.0));
  // Priors are written over [0, 1]^2: map the space there.
  std::vector<prior::PriorPtr> shifted;
  for (std::size_t k = 0; k < centres.size(); ++k)
    shifted.push_back(std::make_shared<prior::FunctionPrior>(
        std::to_string(k).insert(0, "p"), [&, k](const Vector& x) { return (*priors[k])(space.to_unit(x)); }));
  auto objective = [&](const Vector& x) { return (*priors[0])(space.to_unit(x)) + 0.05; };
  Options o;
  o.seed = 1;
  Optimizer opt(space, shifted, o);
  opt.run(objective, 6);
  EXPECT_GT(opt.best_reward(), 0.05 - 1e-3);
  EXPECT_EQ(opt.trace().back().prior, 0);
  EXPECT_TRUE(space.contains(opt.best_x()));
}

TEST(Optimizer, DeterministicForASeedWhateverTheThreads) {
  std::vector<Vector> centres = three_centres();
  auto priors = bump_priors(centres);
  auto objective = [](const Vector& x) { return -std::abs(x[0] - 0.33) - std::abs(x[1] - 0.66); };
  auto trace_of = [&](int threads, std::uint64_t seed, bool finite) {
    Options o;
    o.seed = seed;
    o.threads = threads;
    o.selection = "random";
    Optimizer opt =
        finite ? Optimizer(Box::unit(2), grid_candidates(21), priors, o) : Optimizer(Box::unit(2), priors, o);
    opt.run(objective, 7);
    return opt.trace();
  };
  for (bool finite : {true, false}) {
    Trace a = trace_of(1, 9, finite), b = trace_of(2, 9, finite), c = trace_of(1, 10, finite);
    bool differs = false;
    for (int i = 0; i < 7; ++i) {
      EXPECT_EQ(a[i].x, b[i].x);
      EXPECT_EQ(a[i].prior, b[i].prior);
      EXPECT_EQ(a[i].log_likelihoods, b[i].log_likelihoods);
      differs |= a[i].x != c[i].x;
    }
    EXPECT_TRUE(differs) << "another seed should give another run";
  }
}

TEST(Optimizer, TraceRecordsEveryIteration) {
  std::vector<Vector> centres = three_centres();
  Options o;
  o.initial_samples = 2;
  o.selection = "fixed";
  o.selection_options["fixed_prior"] = 2;
  Optimizer opt(Box::unit(2), bump_priors(centres), o);
  opt.run([](const Vector& x) { return x.sum(); }, 5);
  const Trace& t = opt.trace();
  ASSERT_EQ(t.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(t[i].iteration, i + 1);
    EXPECT_EQ(t[i].random, i < 2);
    EXPECT_EQ(t[i].prior, i < 2 ? -1 : 2);
    EXPECT_EQ(t[i].log_likelihoods.size(), i < 2 ? 0u : 3u);
    if (i > 0) {
      EXPECT_GE(t[i].best_reward, t[i - 1].best_reward);
    }
    EXPECT_NEAR(t[i].reward, t[i].x.sum(), 1e-15);
  }
}

TEST(Optimizer, AskIsIdempotentUntilTell) {
  std::vector<Vector> centres = three_centres();
  Optimizer opt(Box::unit(2), bump_priors(centres), Options{});
  Suggestion a = opt.ask(), b = opt.ask();
  EXPECT_EQ(a.x, b.x);
  opt.tell(a.x, 1.0);
  // A point that was not asked for is accepted too.
  opt.tell(Vector::Constant(2, 0.5), 0.5);
  EXPECT_EQ(opt.observations(), 2);
  EXPECT_EQ(opt.trace()[1].prior, -1);
}

TEST(Optimizer, RefusesBadInputAndKeepsItsState) {
  std::vector<Vector> centres = three_centres();
  Optimizer opt(Box::unit(2), bump_priors(centres), Options{});
  opt.tell(Vector::Constant(2, 0.5), 1.0);
  EXPECT_THROW(opt.tell(Vector::Constant(2, 0.5), NAN), InputError);
  EXPECT_THROW(opt.tell(Vector::Constant(2, 0.5), -INFINITY), InputError);
  EXPECT_THROW(opt.tell(Vector::Constant(3, 0.5), 1.0), InputError);
  EXPECT_THROW(opt.tell(Vector::Constant(2, 1.5), 1.0), InputError);
  EXPECT_EQ(opt.observations(), 1);
  EXPECT_EQ(opt.model(0).size(), 1);

  Options bad;
  bad.selection = "fixed";
  bad.selection_options["fixed_prior"] = 7;
  EXPECT_THROW(Optimizer(Box::unit(2), bump_priors(centres), bad), InputError);
  Options ucb;
  ucb.acquisition.kind = acquisition::AcquisitionKind::kUcb;
  EXPECT_THROW(Optimizer(Box::unit(2), bump_priors(centres), ucb), InputError);
  EXPECT_THROW(Optimizer(Box::unit(2), {}, Options{}), InputError);
  EXPECT_THROW(Optimizer(Box::unit(2), Matrix::Constant(2, 3, 2.0), bump_priors(centres), Options{}), InputError);
  EXPECT_THROW(Optimizer(Box::unit(2), Matrix::Constant(3, 3, 0.5), bump_priors(centres), Options{}), InputError);
}

TEST(Optimizer, SharedHyperparametersAreShared) {
  std::vector<Vector> centres = three_centres();
  Options o;
  o.share_hyperparameters = true;
  Optimizer opt(Box::unit(2), grid_candidates(11), bump_priors(centres), o);
  opt.run([](const Vector& x) { return -x.squaredNorm(); }, 5);
  EXPECT_EQ(opt.model(0).kernel().log_params(), opt.model(2).kernel().log_params());
  EXPECT_NE(opt.model(0).kernel().log_params(), Vector::Zero(3));
}

// initial_samples = 0: no random trial; the first trial is the candidate the (allowed) priors
// predict best, then BO goes on from that one observation.
TEST(Optimizer, PriorBestFirstTrialWithoutRandomSamples) {
  std::vector<Vector> centres = three_centres();
  std::vector<prior::PriorPtr> priors;
  const double offsets[] = {0.0, 0.2, 0.5};  // prior 2 predicts the highest reward
  for (int k = 0; k < 3; ++k)
    priors.push_back(std::make_shared<prior::FunctionPrior>(
        "p" + std::to_string(k),
        [c = centres[k], o = offsets[k]](const Vector& x) { return o - (x - c).squaredNorm(); }));
  Options o;
  o.initial_samples = 0;
  Optimizer mlei(Box::unit(2), grid_candidates(41), priors, o);
  Suggestion first = mlei.ask();
  EXPECT_FALSE(first.random);
  EXPECT_EQ(first.prior, 2);
  EXPECT_TRUE(first.x.isApprox(centres[2]));
  EXPECT_DOUBLE_EQ(first.acquisition, 0.5);  // the prior's value there

  o.selection = "fixed";
  o.selection_options["fixed_prior"] = 1;
  Optimizer fixed(Box::unit(2), grid_candidates(41), priors, o);
  first = fixed.ask();
  EXPECT_EQ(first.prior, 1);
  EXPECT_TRUE(first.x.isApprox(centres[1]));
  fixed.tell(first.x, -0.3);
  const Suggestion second = fixed.ask();  // a BO step on one observation
  EXPECT_FALSE(second.random);
  EXPECT_NE(second.log_likelihoods[1], 0.0);

  // A continuous search has no candidate to start from.
  Options box;
  box.initial_samples = 0;
  EXPECT_THROW(Optimizer(Box::unit(2), priors, box), InputError);
  // Model averaging is over candidates the priors know: a continuous search has none.
  Options average;
  average.selection = "average";
  EXPECT_THROW(Optimizer(Box::unit(2), priors, average), InputError);
}

namespace {
// A map prior over a 1-D grid of `cells` cells: `values` per cell, NaN = not filled.
prior::PriorPtr line_map(const std::string& name, const std::vector<double>& values) {
  Vector v = Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
  return std::make_shared<prior::MapPrior>(name, CellLayout::uniform(1, static_cast<int>(values.size())), v);
}
Matrix line_centres(int cells) { return CellLayout::uniform(1, cells).cell_centers(); }
}  // namespace

// The paper's code re-ran the gait it had just run when EI collapsed; our finite search never
// proposes an evaluated (prior, candidate) pair again while a new one is left.
TEST(Optimizer, NeverRepeatsAnEvaluatedPairUntilAllAreUsed) {
  // A flat prior with one peak: a GP that believes it would keep proposing the peak.
  const auto p = line_map("peak", {0, 0, 5, 0});
  Options o;
  o.initial_samples = 0;
  o.fit_hyperparameters = false;
  Optimizer opt(Box::unit(1), line_centres(4), {p}, o);
  std::set<long> seen;
  for (int t = 0; t < 4; ++t) {
    const Suggestion s = opt.ask();
    EXPECT_FALSE(s.repeat);
    EXPECT_TRUE(seen.insert(s.candidate).second) << "candidate " << s.candidate << " proposed twice";
    opt.tell(s.x, -1.0);  // the peak is a lie: everything scores -1
  }
  // Every pair used: a repeat is allowed, and said.
  const Suggestion again = opt.ask();
  EXPECT_TRUE(again.repeat);
  opt.tell(again.x, -1.0);
  EXPECT_TRUE(opt.trace().back().repeat);
  // The paper's code, asked for: the peak again and again.
  o.repeats = RepeatRule::kAllow;
  Optimizer allow(Box::unit(1), line_centres(4), {p}, o);
  int peak = 0;
  for (int t = 0; t < 3; ++t) {
    const Suggestion s = allow.ask();
    peak += s.candidate == 2;
    allow.tell(s.x, 4.0);  // close to the prior: EI stays highest at the peak
  }
  EXPECT_GE(peak, 2);
}

// With two maps, the pair (map, cell) is the policy: the same cell with the other map's gait is
// new (RepeatRule::kNewPair); RepeatRule::kNewCandidate withdraws the cell from both.
TEST(Optimizer, RepeatRulesPairAndCandidate) {
  const auto a = line_map("a", {0, 0, 5, 0}), b = line_map("b", {0, 0, 4.9, 0});
  Options o;
  o.initial_samples = 0;
  o.fit_hyperparameters = false;  // MLEI: both maps are searched at every trial
  for (RepeatRule rule : {RepeatRule::kNewPair, RepeatRule::kNewCandidate}) {
    o.repeats = rule;
    Optimizer opt(Box::unit(1), line_centres(4), {a, b}, o);
    std::set<std::pair<int, long>> pairs;
    std::set<long> cells;
    const int budget = rule == RepeatRule::kNewPair ? 8 : 4;
    for (int t = 0; t < budget; ++t) {
      const Suggestion s = opt.ask();
      EXPECT_FALSE(s.repeat) << to_string(rule) << " trial " << t;
      EXPECT_TRUE(pairs.insert({s.prior, s.candidate}).second);
      if (rule == RepeatRule::kNewCandidate) {
        EXPECT_TRUE(cells.insert(s.candidate).second);
      }
      opt.tell(s.x, -1.0);
    }
    EXPECT_TRUE(opt.ask().repeat);
  }
  EXPECT_EQ(parse_repeat_rule("pair"), RepeatRule::kNewPair);
  EXPECT_EQ(to_string(parse_repeat_rule("candidate")), "candidate");
  EXPECT_THROW(parse_repeat_rule("never"), InputError);
}

// A map proposes only the cells it fills; where the likelihood needs it elsewhere, its value is
// imputed (with a variance), never the constant that made sparse maps look likely.
TEST(Optimizer, EachMapProposesItsOwnCellsAndImputesTheOthers) {
  const auto left = line_map("left", {1, 2, NAN, NAN, NAN}), right = line_map("right", {NAN, NAN, NAN, 3, 1});
  Options o;
  o.initial_samples = 0;
  o.fit.iterations = 20;
  Optimizer opt(Box::unit(1), line_centres(5), {left, right}, o);
  for (int t = 0; t < 4; ++t) {
    const Suggestion s = opt.ask();
    ASSERT_GE(s.prior, 0);
    const auto* map = dynamic_cast<const prior::MapPrior*>(opt.priors()[static_cast<std::size_t>(s.prior)].get());
    EXPECT_TRUE(map->knows(s.x)) << "map " << map->name() << " proposed cell " << s.candidate << " it does not fill";
    opt.tell(s.x, 0.5 * t);
  }
  // Each GP holds every observation; the other map's cells carry an imputed value's variance.
  for (int p = 0; p < 2; ++p) {
    const gp::GaussianProcess& g = opt.model(p);
    ASSERT_EQ(g.size(), 4);
    for (int i = 0; i < 4; ++i) {
      const bool known = opt.priors()[static_cast<std::size_t>(p)]->knows(opt.trace()[static_cast<std::size_t>(i)].x);
      EXPECT_EQ(g.extra_variances()[i] > 0, !known) << "prior " << p << " observation " << i;
    }
  }
  // The middle cell is filled by no map: it is never proposed, and a prior knowing no candidate
  // at all is refused.
  EXPECT_THROW(Optimizer(Box::unit(1), line_centres(5).middleCols(2, 1), {left, right}, o), InputError);
}

// MLEI's score is log EI + w x log-likelihood: w = 1 is the paper's EI x likelihood.
TEST(Optimizer, LikelihoodWeightScalesTheLogLikelihood) {
  const auto a = line_map("a", {0, 1, 2, 3, 4, 5}), b = line_map("b", {5, 4, 3, 2, 1, 0});
  for (double w : {0.0, 0.5, 1.0}) {
    Options o;
    o.initial_samples = 0;
    o.fit.iterations = 10;
    o.likelihood_weight = w;
    Optimizer opt(Box::unit(1), line_centres(6), {a, b}, o);
    for (int t = 0; t < 3; ++t) {
      const Suggestion s = opt.ask();
      if (t > 0) {
        EXPECT_NEAR(s.score, s.acquisition + w * s.log_likelihoods[static_cast<std::size_t>(s.prior)], 1e-9);
      }
      opt.tell(s.x, 2.0 - t);
    }
  }
  Options bad;
  bad.likelihood_weight = -1;
  EXPECT_THROW(bad.validate(2), InputError);
}

// Pooled likelihoods: a failure at one map counts against its sibling. Maps a1 and a2 (group 0)
// promise 5.5 (at the right end) and 5, b (group 1) promises 2; the first trial runs a1's best
// and gets 0. Alone, a2 still wins on EI (its GP knows nothing about a1's failure at a cell it
// predicts 1); pooled, a2 carries a1's likelihood and b wins.
TEST(Optimizer, PooledLikelihoodsCountAgainstTheWholeGroup) {
  const auto a1 = line_map("a1", {0, 0, 0, 0, 0, 5.5}), a2 = line_map("a2", {1, 1, 5, 1, 1, 1}),
             b = line_map("b", {0, 0, 0, 0, 2, 0.2});
  auto second_prior = [&](std::vector<int> groups) {
    Options o;
    o.initial_samples = 0;
    o.fit_hyperparameters = false;
    o.fit.initial_length_scale = 0.05;  // cells uncorrelated: only the likelihood carries the failure
    o.likelihood_groups = std::move(groups);
    Optimizer opt(Box::unit(1), line_centres(6), {a1, a2, b}, o);
    const Suggestion first = opt.ask();
    EXPECT_EQ(first.prior, 0);
    EXPECT_EQ(first.candidate, 5);
    opt.tell(first.x, 0.0);
    const Suggestion second = opt.ask();
    if (!o.likelihood_groups.empty()) {
      const double pooled = second.log_likelihoods[0] + second.log_likelihoods[1];
      EXPECT_NEAR(second.score, second.acquisition + (second.prior == 2 ? second.log_likelihoods[2] : pooled), 1e-9);
    }
    return second.prior;
  };
  EXPECT_EQ(second_prior({}), 1);
  EXPECT_EQ(second_prior({0, 0, 1}), 2);
  Options bad;
  bad.likelihood_groups = {0, 1};
  EXPECT_THROW(bad.validate(3), InputError);
  bad.likelihood_groups = {0, -1, 1};
  EXPECT_THROW(bad.validate(3), InputError);
}

// Posterior sampling (kSample): a group drawn by its pooled likelihood, uniformly before any
// data, then MLEI within it. MLEI's first trial is always the most optimistic map's best cell.
TEST(Optimizer, SampleDrawsAGroupByItsLikelihoodThenMleiWithinIt) {
  const auto a1 = line_map("a1", {0, 0, 0, 0, 0, 5.5}), a2 = line_map("a2", {1, 1, 5, 1, 1, 1}),
             b = line_map("b", {0, 0, 0, 0, 2, 0.2});
  const int seeds = 300;
  int first_b = 0, second_b = 0;
  double p_b = 0;  // the second draw's probability of group 1, from its log-likelihoods
  for (int seed = 1; seed <= seeds; ++seed) {
    Options o;
    o.initial_samples = 0;
    o.fit_hyperparameters = false;
    o.fit.initial_length_scale = 0.05;
    o.likelihood_groups = {0, 0, 1};
    o.selection = "sample";
    o.seed = static_cast<std::uint64_t>(seed);
    Optimizer opt(Box::unit(1), line_centres(6), {a1, a2, b}, o);
    const Suggestion first = opt.ask();
    if (first.prior == 2) {
      ++first_b;
      EXPECT_EQ(first.candidate, 4);  // group 1's best cell
      opt.tell(opt.ask().x, 2.0);
      continue;
    }
    EXPECT_EQ(first.prior, 0);  // group 0's best: a1's 5.5
    EXPECT_EQ(first.candidate, 5);
    opt.tell(first.x, 3.5);  // a1 fell short of its 5.5: its group is less likely (p_b about 0.69)
    const Suggestion second = opt.ask();
    const double pooled = second.log_likelihoods[0] + second.log_likelihoods[1];
    p_b += 1 / (1 + std::exp(pooled - second.log_likelihoods[2]));
    second_b += second.prior == 2;
    if (second.prior != 2) {
      EXPECT_EQ(second.prior, 1);  // within group 0, a1's best pair is spent: a2's peak
      EXPECT_NEAR(second.score, second.acquisition + pooled, 1e-9);
    }
  }
  EXPECT_NEAR(static_cast<double>(first_b) / seeds, 0.5, 0.1);  // uniform over the 2 groups
  const int second_draws = seeds - first_b;
  ASSERT_GT(second_draws, 0);
  EXPECT_GT(p_b / second_draws, 0.5);  // the failure moved the weight to group 1
  EXPECT_NEAR(static_cast<double>(second_b) / second_draws, p_b / second_draws, 0.12);
}

// With a policy spread, a trial of prior q's own gait is exact in q's GP and carries the spread's
// variance in the other priors' GPs (another gait of that cell); a point told without being asked
// for is no prior's gait. The GPs equal ones built by hand with those variances.
TEST(Optimizer, PolicySpreadCountsOtherPriorsGaitsAsUncertain) {
  const auto a = line_map("a", {0, 1, 4, 2}), b = line_map("b", {3, 0, 1, 0});
  Options o;
  o.initial_samples = 0;
  o.fit_hyperparameters = false;
  o.reward_unit = RewardUnit::kAbsolute;
  o.policy_spread = {0.5, 0.2};
  Optimizer opt(Box::unit(1), line_centres(4), {a, b}, o);
  const Suggestion first = opt.ask();  // a's cell 2, the best promise
  ASSERT_EQ(first.prior, 0);
  ASSERT_EQ(first.candidate, 2);
  opt.tell(first.x, 1.5);
  const Vector told = line_centres(4).col(0);
  opt.tell(told, 2.5);
  EXPECT_EQ(opt.model(0).extra_variances(), (Vector(2) << 0.0, 0.25).finished());
  EXPECT_EQ(opt.model(1).extra_variances(), (Vector(2) << 0.2 * 0.2, 0.2 * 0.2).finished());
  for (int p = 0; p < 2; ++p) {
    const gp::GaussianProcess& model = opt.model(p);
    gp::GaussianProcess by_hand(model.kernel(), model.noise_variance());
    const double spread2 = o.policy_spread[static_cast<std::size_t>(p)] * o.policy_spread[static_cast<std::size_t>(p)];
    by_hand.add(Box::unit(1).to_unit(first.x), 1.5, p == 0 ? 4.0 : 1.0, p == 0 ? 0.0 : spread2);
    by_hand.add(told, 2.5, p == 0 ? 0.0 : 3.0, spread2);
    EXPECT_NEAR(model.log_likelihood(), by_hand.log_likelihood(), 1e-12) << "prior " << p;
    EXPECT_NEAR(model.predict(line_centres(4).col(1), p == 0 ? 1.0 : 0.0).mean,
                by_hand.predict(line_centres(4).col(1), p == 0 ? 1.0 : 0.0).mean, 1e-12);
  }
  // One entry per prior, finite and >= 0; a continuous search has no other policies at a point.
  Options bad;
  bad.policy_spread = {0.5};
  EXPECT_THROW(bad.validate(2), InputError);
  bad.policy_spread = {0.5, -0.1};
  EXPECT_THROW(bad.validate(2), InputError);
  bad.policy_spread = {0.5, NAN};
  EXPECT_THROW(bad.validate(2), InputError);
  std::vector<Vector> centres = three_centres();
  Options continuous;
  continuous.policy_spread = {0.1, 0.0, 0.0};
  EXPECT_THROW(Optimizer(Box::unit(2), bump_priors(centres), continuous), InputError);
  continuous.policy_spread = {0.0, 0.0, 0.0};
  EXPECT_NO_THROW(Optimizer(Box::unit(2), bump_priors(centres), continuous));
}

// tell() with each prior's prediction of the policy run (e.g. the gait simulated in each map's
// situation): a given prediction is that prior's exact value at the observation, without the
// policy spread; NaN keeps the usual value. Checked against GPs built by hand.
TEST(Optimizer, ToldPredictionsReplaceThePriorsValuesExactly) {
  const auto a = line_map("a", {0, 1, 4, 2}), b = line_map("b", {3, 0, 1, 0});
  Options o;
  o.initial_samples = 0;
  o.fit_hyperparameters = false;
  o.reward_unit = RewardUnit::kAbsolute;
  o.policy_spread = {0.5, 0.2};
  Optimizer opt(Box::unit(1), line_centres(4), {a, b}, o);
  const Suggestion first = opt.ask();  // a's cell 2
  ASSERT_EQ(first.prior, 0);
  opt.tell(first.x, 1.5, {4.0, 0.7});  // b predicts 0.7 for a's gait (its own value there: 1)
  const Vector told = line_centres(4).col(0);
  opt.tell(told, 2.5, {NAN, 2.0});  // a has no prediction: its value 0 with its spread
  EXPECT_EQ(opt.model(0).extra_variances(), (Vector(2) << 0.0, 0.25).finished());
  EXPECT_EQ(opt.model(1).extra_variances(), Vector::Zero(2));
  const double values[2][2] = {{4.0, 0.0}, {0.7, 2.0}};
  const double variances[2][2] = {{0.0, 0.25}, {0.0, 0.0}};
  for (int p = 0; p < 2; ++p) {
    const gp::GaussianProcess& model = opt.model(p);
    gp::GaussianProcess by_hand(model.kernel(), model.noise_variance());
    by_hand.add(Box::unit(1).to_unit(first.x), 1.5, values[p][0], variances[p][0]);
    by_hand.add(told, 2.5, values[p][1], variances[p][1]);
    EXPECT_NEAR(model.log_likelihood(), by_hand.log_likelihood(), 1e-12) << "prior " << p;
    EXPECT_NEAR(model.predict(line_centres(4).col(1), p == 0 ? 1.0 : 0.0).mean,
                by_hand.predict(line_centres(4).col(1), p == 0 ? 1.0 : 0.0).mean, 1e-12);
  }
  // With prediction_std, a told prediction carries that variance (both priors' GPs, exactly).
  Options loose = o;
  loose.prediction_std = 0.3;
  Optimizer noisy(Box::unit(1), line_centres(4), {a, b}, loose);
  noisy.ask();
  noisy.tell(first.x, 1.5, {4.0, 0.7});
  for (int p = 0; p < 2; ++p) {
    ASSERT_EQ(noisy.model(p).extra_variances().size(), 1);
    EXPECT_NEAR(noisy.model(p).extra_variances()[0], 0.09, 1e-15);
  }
  loose.prediction_std = -1;
  EXPECT_THROW(loose.validate(2), InputError);
  // All NaN is the plain tell(), digit for digit.
  Optimizer plain(Box::unit(1), line_centres(4), {a, b}, o), nan(Box::unit(1), line_centres(4), {a, b}, o);
  const Suggestion s = plain.ask();
  plain.tell(s.x, 1.5);
  nan.ask();
  nan.tell(s.x, 1.5, {NAN, NAN});
  EXPECT_EQ(plain.model(1).log_likelihood(), nan.model(1).log_likelihood());
  // One prediction per prior, NaN or finite; a refused tell() changes nothing.
  EXPECT_THROW(opt.tell(told, 1.0, {1.0}), InputError);
  EXPECT_THROW(opt.tell(told, 1.0, {1.0, INFINITY}), InputError);
  EXPECT_EQ(opt.observations(), 2);
  EXPECT_EQ(opt.model(1).size(), 2);
}

// Prior combination: one GP whose mean is the priors' weighted sum, checked against a GP built by
// hand with the features [P_a, P_b, 1], and the next trial against EI computed here per candidate.
TEST(Optimizer, CombinationIsOneBasisFunctionGpOverThePriors) {
  const auto a = line_map("a", {0, 1, 4, 2}), b = line_map("b", {3, NAN, 1, 0});  // b lacks cell 1
  Options o;
  o.selection = "combine";
  o.initial_samples = 0;
  o.fit_hyperparameters = false;
  o.reward_unit = RewardUnit::kAbsolute;
  o.policy_spread = {0.5, 0.2};
  o.selection_options["combination_weight_std"] = 0.5;
  o.selection_options["combination_offset_std"] = 0.3;
  const Matrix cells = line_centres(4);
  Optimizer opt(Box::unit(1), cells, {a, b}, o);
  const auto* combine = dynamic_cast<const selection::Combine*>(&opt.strategy());
  ASSERT_NE(combine, nullptr);
  const prior::PriorValue imputed = b->value_at(cells.col(1));  // the nearest cells' mean, 2
  ASSERT_NEAR(imputed.value, 2.0, 1e-12);
  // The first trial: the best mean of the mixture, (4 + 1) / 2 in cell 2, with a's gait (the higher).
  const Suggestion first = opt.ask();
  EXPECT_EQ(first.candidate, 2);
  EXPECT_EQ(first.prior, 0);
  opt.tell(first.x, 1.5);
  opt.tell(cells.col(0), 2.5);  // told without being asked: some other policy
  gp::GaussianProcess by_hand =
      gp::GaussianProcess::with_basis(combine->model().kernel(), o.noise_variance, Vector{{0.25, 0.25, 0.09}});
  by_hand.add(cells.col(2), 1.5, 2.5, 0.25, Vector{{4.0, 1.0, 1.0}});               // a's own spread
  by_hand.add(cells.col(0), 2.5, 1.5, (0.25 + 0.04) / 2, Vector{{0.0, 3.0, 1.0}});  // the mean spread
  EXPECT_EQ(combine, dynamic_cast<const selection::Combine*>(&opt.strategy()));  // the same rule, updated
  EXPECT_NEAR(combine->model().log_likelihood(), by_hand.log_likelihood(), 1e-12);
  const Vector weights = combine->weights();
  ASSERT_EQ(weights.size(), 3);
  EXPECT_LT((weights - (Vector{{0.5, 0.5, 0.0}} + by_hand.basis_weight_shift())).norm(), 1e-12);
  // The next trial by hand: per cell, the offering prior of larger weight runs, with its spread.
  const std::vector<std::vector<int>> offering{{0, 1}, {0}, {1}, {0, 1}};  // a's cell 2 was run
  const std::vector<Vector> features{Vector{{0.0, 3.0, 1.0}}, Vector{{1.0, imputed.value, 1.0}},
                                     Vector{{4.0, 1.0, 1.0}}, Vector{{2.0, 0.0, 1.0}}};
  double best = -INFINITY;
  int best_cell = -1, best_prior = -1;
  for (int i = 0; i < 4; ++i) {
    int gait = offering[static_cast<std::size_t>(i)].front();
    for (int p : offering[static_cast<std::size_t>(i)])
      if (weights[p] > weights[gait]) gait = p;
    const Vector& h = features[static_cast<std::size_t>(i)];
    Eigen::ArrayXd mean, variance;
    by_hand.predict_rows(cells.col(i).transpose(), Vector::Constant(1, 0.5 * (h[0] + h[1])), h.transpose(), mean,
                         variance);
    const double imputation = i == 1 ? (0.25 + 0.25) * imputed.variance : 0.0;
    const double sigma = std::sqrt(variance[0] + imputation + std::pow(o.policy_spread[gait], 2));
    const double log_ei = acquisition::log_expected_improvement(mean[0], sigma, 2.5);
    if (log_ei > best) best = log_ei, best_cell = i, best_prior = gait;
  }
  const Suggestion next = opt.ask();
  EXPECT_EQ(next.candidate, best_cell);
  EXPECT_EQ(next.prior, best_prior);
  EXPECT_NEAR(next.acquisition, best, 1e-9);
}

// Rewards that follow one prior move the weight to it; bad settings are refused.
TEST(Optimizer, CombinationWeighsThePriorTheDataFollow) {
  const auto a = line_map("a", {0, 1, 4, 2}), b = line_map("b", {3, 0, 1, 0});
  Options o;
  o.selection = "combine";
  o.initial_samples = 0;
  o.fit_hyperparameters = false;
  o.reward_unit = RewardUnit::kAbsolute;
  Optimizer opt(Box::unit(1), line_centres(4), {a, b}, o);
  const std::vector<double> follows_a{0, 1, 4, 2};
  for (int i = 0; i < 4; ++i) opt.tell(line_centres(4).col(i), follows_a[static_cast<std::size_t>(i)]);
  const Vector w = dynamic_cast<const selection::Combine&>(opt.strategy()).weights();
  EXPECT_GT(w[0], 0.8);
  EXPECT_LT(w[1], 0.2);
  EXPECT_EQ(opt.ask().prior, 0);  // a's gaits now, wherever both offer one
  Options bad = o;
  bad.selection_options["combination_weight_std"] = -1;
  EXPECT_THROW(bad.validate(2), InputError);
  bad = o;
  bad.selection_options["combination_offset_std"] = NAN;
  EXPECT_THROW(bad.validate(2), InputError);
  bad = o;
  bad.acquisition.kind = acquisition::AcquisitionKind::kUcb;
  EXPECT_THROW(bad.validate(2), InputError);
  std::vector<Vector> centres = three_centres();
  Options continuous = o;
  continuous.initial_samples = 3;
  EXPECT_THROW(Optimizer(Box::unit(2), bump_priors(centres), continuous), InputError);  // refused
  Optimizer other(Box::unit(1), line_centres(4), {a, b}, Options{});
  EXPECT_EQ(dynamic_cast<const selection::Combine*>(&other.strategy()), nullptr);
  EXPECT_EQ(other.strategy().name(), "mlei");
}

// sigma_f from the spread of each prior's values over the candidates it knows.
TEST(Optimizer, SignalScaleFromThePriorsSpread) {
  const auto a = line_map("a", {0, 1, 2, 3}), b = line_map("b", {10, 10, NAN, 10});  // b is flat
  Options o;
  o.initial_samples = 0;
  o.signal_scale = SignalScale::kPriorSpread;
  o.reward_unit = RewardUnit::kAbsolute;  // the spreads below are in rewards
  o.fit.initial_signal_std = 2.0;
  o.fit.fit_signal_variance = false;
  Optimizer opt(Box::unit(1), line_centres(4), {a, b}, o);
  const double spread = std::sqrt(1.25);  // population std of {0, 1, 2, 3}
  EXPECT_NEAR(std::sqrt(opt.model(0).kernel().signal_variance()), 2.0 * spread, 1e-12);
  EXPECT_NEAR(std::sqrt(opt.model(1).kernel().signal_variance()), 2.0, 1e-12);  // no spread: absolute
  // A fixed sigma_f stays through the fits.
  for (int t = 0; t < 3; ++t) {
    const Suggestion s = opt.ask();
    opt.tell(s.x, 1.0 + t);
  }
  opt.ask();
  EXPECT_NEAR(std::sqrt(opt.model(0).kernel().signal_variance()), 2.0 * spread, 1e-12);
  EXPECT_EQ(parse_signal_scale("prior-spread"), SignalScale::kPriorSpread);
  EXPECT_EQ(to_string(SignalScale::kAbsolute), "absolute");
  EXPECT_THROW(parse_signal_scale("relative"), InputError);
}

namespace {
// Four maps over a 6 x 6 grid and the true reward, all multiplied by `scale`; MLEI runs 8 trials.
std::vector<std::pair<int, long>> scaled_run(double scale, RewardUnit unit, std::vector<double>* log_likelihoods) {
  const CellLayout grid = CellLayout::uniform(2, 6);
  const Matrix centres = grid.cell_centers();
  auto bump = [&](double cx, double cy, double height) {
    Vector v(centres.cols());
    for (Eigen::Index i = 0; i < centres.cols(); ++i)
      v[i] = scale * height * std::exp(-8.0 * (std::pow(centres(0, i) - cx, 2) + std::pow(centres(1, i) - cy, 2)));
    return v;
  };
  std::vector<prior::PriorPtr> priors;
  const double maps[4][3] = {{0.2, 0.2, 1.0}, {0.8, 0.3, 0.9}, {0.7, 0.7, 1.1}, {0.3, 0.8, 0.8}};
  for (int k = 0; k < 4; ++k)
    priors.push_back(
        std::make_shared<prior::MapPrior>("m" + std::to_string(k), grid, bump(maps[k][0], maps[k][1], maps[k][2])));
  const Vector truth = bump(0.75, 0.65, 0.7);
  Options o;
  o.initial_samples = 0;
  o.reward_unit = unit;
  o.fit.iterations = 60;
  Optimizer opt(Box::unit(2), centres, priors, o);
  std::vector<std::pair<int, long>> trials;
  for (int t = 0; t < 8; ++t) {
    const Suggestion s = opt.ask();
    trials.emplace_back(s.prior, s.candidate);
    if (log_likelihoods)
      log_likelihoods->insert(log_likelihoods->end(), s.log_likelihoods.begin(), s.log_likelihoods.end());
    opt.tell(s.x, truth[s.candidate]);
  }
  return trials;
}
}  // namespace

// Multiplying every reward and prior by c changes nothing in the prior-spread unit: the same maps
// and cells, and the same log-likelihoods (they are in that unit). In absolute units the noise
// variance (1e-5) swamps rewards a thousand times smaller, and BO does something else.
TEST(Optimizer, ThePriorSpreadUnitMakesBoIndependentOfTheRewardsUnit) {
  std::vector<double> ll_one, ll_small, ll_large;
  const auto one = scaled_run(1.0, RewardUnit::kPriorSpread, &ll_one);
  EXPECT_EQ(scaled_run(1e-3, RewardUnit::kPriorSpread, &ll_small), one);
  EXPECT_EQ(scaled_run(1e3, RewardUnit::kPriorSpread, &ll_large), one);
  ASSERT_EQ(ll_small.size(), ll_one.size());
  for (std::size_t i = 0; i < ll_one.size(); ++i) {
    EXPECT_NEAR(ll_small[i], ll_one[i], 1e-6 * (1 + std::abs(ll_one[i])));
    EXPECT_NEAR(ll_large[i], ll_one[i], 1e-6 * (1 + std::abs(ll_one[i])));
  }
  EXPECT_NE(scaled_run(1e-3, RewardUnit::kAbsolute, nullptr), scaled_run(1.0, RewardUnit::kAbsolute, nullptr));
  EXPECT_EQ(parse_reward_unit("prior-spread"), RewardUnit::kPriorSpread);
  EXPECT_EQ(to_string(RewardUnit::kAbsolute), "absolute");
  EXPECT_THROW(parse_reward_unit("metres"), InputError);
}

// ask() is all or nothing: a prior that throws during the search (or a stop request) leaves the
// optimiser as it was, its fitted models included, and the next ask is the one of an optimiser
// that never failed.
TEST(Optimizer, AnAskThatThrowsChangesNothing) {
  for (const bool warm_start : {false, true}) {
    int calls = 0, fail_at = 0;
    auto flaky = std::make_shared<prior::FunctionPrior>("flaky", [&](const Vector& x) {
      if (++calls == fail_at) throw std::runtime_error("simulator lost");
      return -(x.array() - 0.6).square().sum();
    });
    Options o;
    o.seed = 4;
    o.threads = 1;
    o.fit.warm_start = warm_start;
    Optimizer opt(Box::unit(2), {flaky, std::make_shared<prior::ZeroPrior>()}, o), twin = opt;
    for (Optimizer* p : {&opt, &twin})
      for (int t = 0; t < 4; ++t) {
        const Suggestion s = p->ask();
        p->tell(s.x, -(s.x.array() - 0.3).square().sum());
      }
    const Vector before = opt.model(0).kernel().log_params();
    calls = 0;
    fail_at = 700;  // within the DIRECT search of the ask
    EXPECT_THROW(opt.ask(), std::runtime_error);
    EXPECT_EQ(calls, 700);
    EXPECT_EQ(opt.model(0).kernel().log_params(), before) << "the fitted hyper-parameters were kept";
    fail_at = 0;
    EXPECT_EQ(opt.ask().x, twin.ask().x) << "warm start " << warm_start;
    // A stop request: the same.
    opt.tell(opt.ask().x, -1.0);
    twin.tell(twin.ask().x, -1.0);
    std::atomic<bool> stop{true};
    {
      StopScope scope(&stop);
      EXPECT_THROW(opt.ask(), Interrupted);
    }
    EXPECT_EQ(opt.ask().x, twin.ask().x);
  }
}

// Policy groups: a and a' hold the same gaits (one map as two situations predict it), b its own.
// The first trial by the best mean takes the policy the group's priors agree on, not the most
// optimistic value; a trial of a's gait is a's' too (withdrawn from both, no policy spread); and GPs
// told the same data are fitted once, to what a fit of each by itself gives.
TEST(Optimizer, PolicyGroupsShareTheirTrialsAndTheFirstTrialTakesTheBestMean) {
  const auto a = line_map("a", {0.0, 3.0, 1.8, 0.5}), a2 = line_map("a@other", {0.0, -1.0, 1.6, 0.4}),
             b = line_map("b", {0.2, 0.1, 0.3, 2.5});
  Options o;
  o.initial_samples = 0;
  o.reward_unit = RewardUnit::kAbsolute;
  o.policy_groups = {0, 0, 1};
  o.likelihood_groups = {0, 1, 2};
  o.policy_spread = {0.5, 0.5, 0.5};
  Options best = o;
  Optimizer by_best(Box::unit(1), line_centres(4), {a, a2, b}, best);
  EXPECT_EQ(by_best.ask().candidate, 1);  // a's 3.0, whatever a' says of that gait
  o.first_trial = selection::FirstTrial::kMean;
  Optimizer opt(Box::unit(1), line_centres(4), {a, a2, b}, o);
  const Suggestion first = opt.ask();
  // Means: a's gaits 0, 1, 1.7, 0.45; b's 2.5 alone: b's cell 3.
  EXPECT_EQ(first.candidate, 3);
  EXPECT_EQ(first.prior, 2);
  EXPECT_DOUBLE_EQ(first.acquisition, 2.5);
  opt.tell(first.x, 0.1, {0.6, 0.6, NAN});
  const Suggestion second = opt.ask();  // MLEI now: one of a's gaits (a promises 3 at cell 1)
  ASSERT_TRUE(second.prior == 0 || second.prior == 1);
  const long cell = second.candidate;
  opt.tell(second.x, 1.2);
  // Both a and a' took it as their own gait: no policy spread on it; b did not.
  EXPECT_EQ(opt.model(0).extra_variances()[1], 0.0);
  EXPECT_EQ(opt.model(1).extra_variances()[1], 0.0);
  EXPECT_EQ(opt.model(2).extra_variances()[1], 0.25);
  // Withdrawn from both: a's gait at that cell is never run again while others are offered.
  for (int t = 0; t < 3; ++t) {
    const Suggestion s = opt.ask();
    EXPECT_FALSE(s.candidate == cell && (s.prior == 0 || s.prior == 1)) << t;
    opt.tell(s.x, 0.5, {1.0, 1.0, 0.2});
  }
  // a and a' were told the same predictions at every trial but the first's cell, where each has
  // its own value: their data differ there, so they are fitted apart. Told identical data from the
  // start, two priors are fitted once, to the very hyper-parameters of a fit of each alone.
  Options same = o;
  same.policy_groups.clear();
  same.policy_spread.clear();
  Optimizer twins(Box::unit(1), line_centres(4), {a, a2, b}, same);
  twins.ask();
  for (int t = 0; t < 4; ++t) twins.tell(line_centres(4).col(t), 0.3 * t, {0.1 * t, 0.1 * t, 1.0 - 0.2 * t});
  twins.ask();
  EXPECT_EQ(twins.model(0).kernel().log_params(), twins.model(1).kernel().log_params());
  EXPECT_NE(twins.model(0).kernel().log_params(), twins.model(2).kernel().log_params());
  for (int p : {0, 1}) {
    gp::GaussianProcess alone(twins.model(p).kernel(), twins.model(p).noise_variance());
    alone.set_hyperparameters(gp::initial_log_params(1, same.fit), same.noise_variance);
    for (int t = 0; t < 4; ++t) alone.add(line_centres(4).col(t), 0.3 * t, 0.1 * t);
    gp::fit_hyperparameters(alone, same.fit);
    EXPECT_EQ(alone.kernel().log_params(), twins.model(p).kernel().log_params()) << p;
    EXPECT_EQ(alone.log_likelihood(), twins.model(p).log_likelihood()) << p;
  }
  Options bad = o;
  bad.policy_groups = {0, 1};
  EXPECT_THROW(bad.validate(3), InputError);
  bad.policy_groups = {0, -1, 1};
  EXPECT_THROW(bad.validate(3), InputError);
}
