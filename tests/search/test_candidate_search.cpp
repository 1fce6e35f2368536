#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/cell_layout.hpp"
#include "mlei/core/random.hpp"
#include "mlei/gp/gaussian_process.hpp"
#include "mlei/search/candidate_search.hpp"

using namespace mlei;
using namespace mlei::search;

namespace {
struct Problem {
  Matrix U, values;
  std::vector<gp::GaussianProcess> gps;
  std::vector<const gp::GaussianProcess*> ptrs() const {
    std::vector<const gp::GaussianProcess*> out;
    for (const auto& g : gps) out.push_back(&g);
    return out;
  }
};

// Priors and GPs over the candidates U (d x N), the observations at candidates.
Problem make_problem_on(Matrix U, int n_priors, int n_obs, std::uint64_t seed, gp::PriorScaling scaling = {}) {
  Problem pb;
  Rng rng(seed);
  pb.U = std::move(U);
  const int dim = static_cast<int>(pb.U.rows()), n_candidates = static_cast<int>(pb.U.cols());
  pb.values.resize(n_candidates, n_priors);
  for (int p = 0; p < n_priors; ++p)
    for (int i = 0; i < n_candidates; ++i) pb.values(i, p) = std::sin((p + 1) * pb.U(0, i)) - 0.2 * p;
  for (int p = 0; p < n_priors; ++p) {
    gp::Kernel k(gp::KernelType::kSquaredExponentialArd, dim);
    Vector lp = Vector::Constant(dim + 1, -0.5 + 0.1 * p);
    k.set_log_params(lp);
    pb.gps.emplace_back(k, 1e-5, scaling);
  }
  for (int j = 0; j < n_obs; ++j) {
    int i = static_cast<int>(rng.index(n_candidates));
    double y = std::sin(3 * pb.U(0, i)) + pb.U(1 % dim, i);
    for (int p = 0; p < n_priors; ++p) pb.gps[p].add(pb.U.col(i), y, pb.values(i, p));
  }
  return pb;
}

Problem make_problem(int dim, int n_candidates, int n_priors, int n_obs, std::uint64_t seed,
                     gp::PriorScaling scaling = {}) {
  return make_problem_on((Matrix::Random(dim, n_candidates).array() * 0.5 + 0.5).matrix(), n_priors, n_obs, seed,
                         scaling);
}

// Brute force over every offered (prior, candidate) with the single-point prediction.
SearchResult brute_force(const Problem& pb, const acquisition::PriorChoice& choice,
                         const CandidateMask& offered = CandidateMask()) {
  SearchResult best;
  best.score = -INFINITY;
  for (std::size_t c = 0; c < choice.priors.size(); ++c) {
    int p = choice.priors[c];
    for (int i = 0; i < pb.U.cols(); ++i) {
      if (offered.size() > 0 && !offered(i, p)) continue;
      gp::Prediction pr = pb.gps[p].predict(pb.U.col(i), pb.values(i, p));
      double a = acquisition::log_expected_improvement(pr.mean, std::sqrt(pr.variance), pb.gps[p].best_reward());
      if (choice.log_weights[c] + a > best.score) best = {p, i, choice.log_weights[c] + a, a};
    }
  }
  return best;
}
}  // namespace

TEST(CandidateSearch, MleiEqualsBruteForce) {
  Problem pb = make_problem(3, 1500, 4, 7, 2);
  acquisition::PriorChoice choice{{0, 1, 2, 3}, {}};
  for (const auto& g : pb.gps) choice.log_weights.push_back(g.log_likelihood());
  CandidateSearch search(pb.U, pb.values);
  SearchResult fast = search.maximize(pb.ptrs(), choice, {}, search.known(), 1);
  SearchResult ref = brute_force(pb, choice);
  EXPECT_EQ(fast.prior, ref.prior);
  EXPECT_EQ(fast.candidate, ref.candidate);
  EXPECT_NEAR(fast.score, ref.score, 1e-9 * std::abs(ref.score));
}

TEST(CandidateSearch, SameAnswerWithAnyThreadCount) {
  Problem pb = make_problem(6, 3000, 5, 10, 4);
  acquisition::PriorChoice choice{{0, 1, 2, 3, 4}, {-1, -2, -1.5, -3, -1.1}};
  CandidateSearch search(pb.U, pb.values);
  SearchResult one = search.maximize(pb.ptrs(), choice, {}, search.known(), 1);
  for (int threads : {2, 3, 8}) {
    SearchResult r = search.maximize(pb.ptrs(), choice, {}, search.known(), threads);
    EXPECT_EQ(r.prior, one.prior);
    EXPECT_EQ(r.candidate, one.candidate);
    EXPECT_EQ(r.score, one.score);
  }
}

TEST(CandidateSearch, EmptyGpUsesThePrior) {
  Problem pb = make_problem(2, 200, 2, 0, 1);
  CandidateSearch search(pb.U, pb.values);
  // No data: best = -inf, so EI is infinite everywhere... the mean decides through UCB instead.
  acquisition::AcquisitionSpec ucb;
  ucb.kind = acquisition::AcquisitionKind::kUcb;
  SearchResult r = search.maximize(pb.ptrs(), {{1}, {0}}, ucb, search.known(), 2);
  Eigen::Index argmax;
  pb.values.col(1).maxCoeff(&argmax);
  EXPECT_EQ(r.candidate, argmax);
  EXPECT_EQ(r.prior, 1);
}

TEST(CandidateSearch, RejectsMismatchedInputs) {
  EXPECT_THROW(CandidateSearch(Matrix::Zero(2, 10), Matrix::Zero(9, 1)), InputError);
  EXPECT_THROW(CandidateSearch(Matrix::Zero(2, 0), Matrix::Zero(0, 1)), InputError);
  Problem pb = make_problem(2, 50, 2, 3, 1);
  CandidateSearch search(pb.U, pb.values);
  EXPECT_THROW(search.maximize(pb.ptrs(), {{5}, {0}}, {}, search.known(), 1), InputError);
}

// Each prior searches only what it offers; with the prior scaling the posterior changes, and the
// pruned search still finds the brute-force maximiser.
TEST(CandidateSearch, MaskedAndScaledSearchEqualsBruteForce) {
  for (const gp::PriorScaling scaling : {gp::PriorScaling{}, gp::PriorScaling{0.5, 0.8}}) {
    Problem pb = make_problem(3, 1200, 3, 6, 7, scaling);
    Rng rng(9);
    CandidateMask known(1200, 3);
    for (Eigen::Index i = 0; i < known.size(); ++i) known(i) = rng.uniform() < 0.6;
    CandidateSearch search(pb.U, pb.values, known);
    CandidateMask offered = known;
    // Withdraw each prior's best candidate: the next best must come out.
    acquisition::PriorChoice choice{{0, 1, 2}, {}};
    for (const auto& g : pb.gps) choice.log_weights.push_back(g.log_likelihood());
    for (int round = 0; round < 3; ++round) {
      const SearchResult fast = search.maximize(pb.ptrs(), choice, {}, offered, 2);
      const SearchResult ref = brute_force(pb, choice, offered);
      ASSERT_GE(fast.candidate, 0);
      EXPECT_TRUE(offered(fast.candidate, fast.prior));
      EXPECT_EQ(fast.prior, ref.prior);
      EXPECT_EQ(fast.candidate, ref.candidate);
      EXPECT_NEAR(fast.score, ref.score, 1e-9 * std::abs(ref.score));
      offered(fast.candidate, fast.prior) = false;
    }
  }
}

TEST(CandidateSearch, NothingOfferedGivesNoCandidate) {
  Problem pb = make_problem(2, 50, 2, 3, 1);
  CandidateSearch search(pb.U, pb.values);
  CandidateMask none = CandidateMask::Constant(50, 2, false);
  none(7, 1) = true;  // prior 1 offers one candidate, prior 0 none
  EXPECT_EQ(search.maximize(pb.ptrs(), {{0}, {0}}, {}, none, 1).candidate, -1);
  const SearchResult r = search.maximize(pb.ptrs(), {{0, 1}, {0, 0}}, {}, none, 1);
  EXPECT_EQ(r.prior, 1);
  EXPECT_EQ(r.candidate, 7);
  EXPECT_THROW(search.maximize(pb.ptrs(), {{0}, {0}}, {}, CandidateMask::Constant(3, 2, true), 1), InputError);
}

// The model average by its definition, in plain arithmetic: mean over the knowing priors of
// w_p EI_p(i), divided by the mean of their weights; the gait of the offering prior with the
// largest w_p EI_p(i).
TEST(CandidateSearch, ModelAverageEqualsItsDefinition) {
  Problem pb = make_problem(3, 600, 3, 6, 11);
  Rng rng(4);
  CandidateMask known(600, 3);
  for (Eigen::Index i = 0; i < known.size(); ++i) known(i) = rng.uniform() < 0.7;
  CandidateMask offered = known;
  for (Eigen::Index i = 0; i < 600; i += 3) offered(i, 0) = false;
  CandidateSearch search(pb.U, pb.values, known);
  const acquisition::PriorChoice choice{{0, 1, 2}, {-0.3, -1.7, -0.9}};
  double best = -INFINITY;
  long best_i = -1;
  int best_p = -1;
  for (int i = 0; i < 600; ++i) {
    double num = 0, den = 0, top = -INFINITY;
    int gait = -1;
    for (int p = 0; p < 3; ++p) {
      if (!known(i, p)) continue;
      const gp::Prediction pr = pb.gps[p].predict(pb.U.col(i), pb.values(i, p));
      const double ei =
          std::exp(acquisition::log_expected_improvement(pr.mean, std::sqrt(pr.variance), pb.gps[p].best_reward()));
      num += std::exp(choice.log_weights[p]) * ei;
      den += std::exp(choice.log_weights[p]);
      if (offered(i, p) && std::exp(choice.log_weights[p]) * ei > top) {
        top = std::exp(choice.log_weights[p]) * ei;
        gait = p;
      }
    }
    if (gait < 0) continue;
    if (std::log(num / den) > best) {
      best = std::log(num / den);
      best_i = i;
      best_p = gait;
    }
  }
  for (int threads : {1, 2}) {
    const SearchResult r = search.maximize_average(pb.ptrs(), choice, {}, offered, threads);
    EXPECT_EQ(r.candidate, best_i);
    EXPECT_EQ(r.prior, best_p);
    EXPECT_NEAR(r.score, best, 1e-9 * std::abs(best));
  }
  acquisition::AcquisitionSpec ucb;
  ucb.kind = acquisition::AcquisitionKind::kUcb;
  EXPECT_THROW(search.maximize_average(pb.ptrs(), choice, ucb, offered, 1), InputError);
}

// Within policy groups (priors predicting the same policy at a candidate): normalised, the model
// average of each group; not normalised, MLEI over groups that are each one prior, the mixture of
// its members by their likelihoods: log of the mean over the knowing members of w_p EI_p(i). The
// gait is the offering member's with the largest w_p EI_p(i).
TEST(CandidateSearch, PolicyGroupAverageAndMixtureEqualTheirDefinitions) {
  const int P = 4, N = 500;
  Problem pb = make_problem(3, N, P, 5, 31);
  Rng rng(9);
  CandidateMask known(N, P);
  for (Eigen::Index i = 0; i < known.size(); ++i) known(i) = rng.uniform() < 0.75;
  CandidateMask offered = known;
  for (Eigen::Index i = 0; i < N; i += 4) offered(i, 1) = false;
  CandidateSearch search(pb.U, pb.values, known);
  const acquisition::PriorChoice choice{{0, 1, 2, 3}, {-0.2, -2.5, -0.8, -1.1}};
  const std::vector<int> groups{7, 7, 3, 3};
  for (bool normalize : {true, false}) {
    double best = -INFINITY;
    long best_i = -1;
    int best_p = -1;
    for (int i = 0; i < N; ++i)
      for (int first : {0, 2}) {
        double num = 0, den = 0, count = 0, top = -INFINITY;
        int gait = -1;
        for (int p = first; p < first + 2; ++p) {
          if (!known(i, p)) continue;
          const gp::Prediction pr = pb.gps[p].predict(pb.U.col(i), pb.values(i, p));
          const double w_ei = std::exp(choice.log_weights[p]) *
                              acquisition::expected_improvement(pr.mean, std::sqrt(pr.variance), pb.gps[p].best_reward());
          num += w_ei;
          den += std::exp(choice.log_weights[p]);
          count += 1;
          if (offered(i, p) && w_ei > top) {
            top = w_ei;
            gait = p;
          }
        }
        if (gait < 0) continue;
        const double score = std::log(num / (normalize ? den : count));
        if (score > best) {
          best = score;
          best_i = i;
          best_p = gait;
        }
      }
    for (int threads : {1, 2}) {
      const SearchResult r =
          search.maximize_average(single_models(pb.ptrs()), choice, {}, offered, threads, groups, normalize);
      EXPECT_EQ(r.candidate, best_i) << normalize;
      EXPECT_EQ(r.prior, best_p) << normalize;
      EXPECT_NEAR(r.score, best, 1e-9 * std::abs(best)) << normalize;
    }
  }
  EXPECT_THROW(search.maximize_average(single_models(pb.ptrs()), choice, {}, offered, 1, {0, 0, 1}), InputError);
}

// A prior's model as a mixture of GPs (the gap values of bo::GapPrior): the pruned search finds
// the maximiser of w_p + log sum_k w_pk EI_pk(i) that a plain scan computes, and a single
// component of weight 1 is the plain search, bit for bit.
TEST(CandidateSearch, MixtureOfGpsEqualsBruteForce) {
  const int P = 3, N = 900;
  Problem base = make_problem(3, N, P, 6, 21);
  const std::vector<double> gaps{0.0, 0.3, 1.2};
  std::vector<std::vector<gp::GaussianProcess>> mixtures(P);
  Rng rng(5);
  for (int p = 0; p < P; ++p)
    for (double g : gaps) {
      gp::GaussianProcess m(base.gps[p].kernel(), 1e-5, {}, g * g);
      for (int j = 0; j < base.gps[p].size(); ++j)
        m.add(base.gps[p].points().col(j), base.gps[p].rewards()[j], base.gps[p].prior_values()[j]);
      mixtures[p].push_back(std::move(m));
    }
  std::vector<PriorModel> models(P);
  for (int p = 0; p < P; ++p) {
    std::vector<double> w{std::log(0.5), std::log(0.3), std::log(0.2)};
    std::rotate(w.begin(), w.begin() + p, w.end());
    for (auto& m : mixtures[p]) models[p].components.push_back(&m);
    models[p].log_weights = w;
  }
  CandidateMask known(N, P);
  for (Eigen::Index i = 0; i < known.size(); ++i) known(i) = rng.uniform() < 0.8;
  CandidateSearch search(base.U, base.values, known);
  const acquisition::PriorChoice choice{{0, 1, 2}, {-2.0, -1.0, -1.5}};
  SearchResult ref;
  ref.score = -INFINITY;
  for (int c = 0; c < P; ++c)
    for (int i = 0; i < N; ++i) {
      if (!known(i, c)) continue;
      double sum = 0;
      for (std::size_t k = 0; k < gaps.size(); ++k) {
        const gp::GaussianProcess& m = mixtures[c][k];
        const gp::Prediction pr = m.predict(base.U.col(i), base.values(i, c));
        sum += std::exp(models[c].log_weights[k]) *
               acquisition::expected_improvement(pr.mean, std::sqrt(pr.variance), m.best_reward());
      }
      const double score = choice.log_weights[c] + std::log(sum);
      if (score > ref.score) ref = {c, i, score, std::log(sum)};
    }
  for (int threads : {1, 2}) {
    const SearchResult fast = search.maximize(models, choice, {}, known, threads);
    EXPECT_EQ(fast.prior, ref.prior);
    EXPECT_EQ(fast.candidate, ref.candidate);
    EXPECT_NEAR(fast.score, ref.score, 1e-9 * std::abs(ref.score));
    EXPECT_NEAR(fast.acquisition, ref.acquisition, 1e-9 * std::abs(ref.acquisition));
  }
  // The gap widens every component's predictive variance by g^2, which no observation reduces.
  const gp::Prediction far = mixtures[0][2].predict(Vector::Constant(3, 40.0), 0.0);
  EXPECT_NEAR(far.variance, base.gps[0].kernel().signal_variance() + 1.44, 1e-12);
  // One component of weight 1 (log 0) is the plain search, to the last bit.
  const SearchResult plain = search.maximize(base.ptrs(), choice, {}, known, 2);
  const SearchResult single = search.maximize(single_models(base.ptrs()), choice, {}, known, 2);
  EXPECT_EQ(plain.prior, single.prior);
  EXPECT_EQ(plain.candidate, single.candidate);
  EXPECT_EQ(plain.score, single.score);
  // A model needs one weight per component; a mixture is searched by EI only.
  std::vector<PriorModel> bad = models;
  bad[1].log_weights.pop_back();
  EXPECT_THROW(search.maximize(bad, choice, {}, known, 1), InputError);
  acquisition::AcquisitionSpec ucb;
  ucb.kind = acquisition::AcquisitionKind::kUcb;
  EXPECT_THROW(search.maximize(models, choice, ucb, known, 1), InputError);
}

// Candidates that are a map's cell centres take their cross-covariances from the grid tables
// (gp/grid_cross_covariance.hpp): the chosen (prior, candidate) is still the exact scan's, with
// the GPs' likelihoods as weights, with equal weights (nothing pruned whole), with masks and with
// the prior scaling's basis; scores agree to rounding.
TEST(CandidateSearch, OnAGridTheTablesChooseWhatTheExactScanChooses) {
  for (gp::PriorScaling scaling : {gp::PriorScaling{}, gp::PriorScaling{0.4, 0.3}}) {
    Problem pb = make_problem_on(CellLayout::uniform(6, 4).cell_centers(), 5, 9, 17, scaling);
    Rng rng(5);
    CandidateMask known(pb.U.cols(), 5);
    for (Eigen::Index i = 0; i < known.size(); ++i) known(i) = rng.uniform() < 0.8;
    CandidateSearch search(pb.U, pb.values, known);
    ASSERT_TRUE(search.on_grid());
    acquisition::PriorChoice fitted{{0, 1, 2, 3, 4}, {}};
    for (const auto& g : pb.gps) fitted.log_weights.push_back(g.log_likelihood());
    const acquisition::PriorChoice equal{{0, 1, 2, 3, 4}, std::vector<double>(5, 0.0)};
    for (const acquisition::PriorChoice& choice : {fitted, equal})
      for (int threads : {1, 2}) {
        const SearchResult fast = search.maximize(pb.ptrs(), choice, {}, known, threads);
        const SearchResult ref = brute_force(pb, choice, known);
        EXPECT_EQ(fast.prior, ref.prior);
        EXPECT_EQ(fast.candidate, ref.candidate);
        EXPECT_NEAR(fast.score, ref.score, 1e-9 * std::abs(ref.score));
      }
  }
  // Scattered candidates are searched with the kernel itself.
  EXPECT_FALSE(CandidateSearch(make_problem(3, 500, 1, 0, 1).U, Matrix::Zero(500, 1)).on_grid());
}

namespace {
// An objective written here: arm a scores candidate i as offset[a] - |u_i - target| (u 1-D), which
// a plain scan maximises; it declares a bound (its offset) that lets the search skip arms.
class Distance : public CandidateObjective {
 public:
  Distance(const Matrix& U, std::vector<double> offsets, bool candidate_major, std::atomic<int>& scored)
      : U_(U), offsets_(std::move(offsets)), candidate_major_(candidate_major), scored_(scored) {}
  int arms() const override { return static_cast<int>(offsets_.size()); }
  double bound(int arm) const override { return offsets_[static_cast<std::size_t>(arm)]; }
  bool candidate_major() const override { return candidate_major_; }
  std::vector<int> order() const override {  // the highest offset first
    std::vector<int> o(offsets_.size());
    for (std::size_t a = 0; a < o.size(); ++a) o[a] = static_cast<int>(a);
    std::stable_sort(o.begin(), o.end(), [&](int a, int b) { return offsets_[a] > offsets_[b]; });
    return o;
  }
  void score(int arm, long start, long len, BlockScores& out) const override {
    ++scored_;
    for (long i = start; i < start + len; ++i) {
      const double s = offsets_[static_cast<std::size_t>(arm)] - std::abs(std::round(U_(0, i) * 8) / 8 - 0.5);
      out.offer(i, s, s, 10 + arm);
    }
  }

 private:
  const Matrix& U_;
  std::vector<double> offsets_;
  bool candidate_major_;
  std::atomic<int>& scored_;
};
}  // namespace

// The exhaustive search takes any objective: its best (arm, candidate), ties broken as declared,
// arms pruned by their bounds, the same answer on any number of threads.
TEST(CandidateSearch, AnyObjectiveIsMaximisedWithItsTieRule) {
  const int N = 3000;  // several blocks
  Matrix U(1, N);
  for (int i = 0; i < N; ++i) U(0, i) = static_cast<double>(i) / (N - 1);
  const CandidateSearch search(U, Matrix::Zero(N, 1));
  // Rounding to eighths makes every candidate near 0.5 tie: the lowest such candidate is the first
  // whose u rounds to 0.5, i.e. the first u >= 0.4375.
  long first_tie = 0;
  while (std::round(U(0, first_tie) * 8) / 8 != 0.5) ++first_tie;
  for (int threads : {1, 2}) {
    std::atomic<int> scored{0};
    // Arm 1 and 2 tie (offset 1); arm 0 is lower. Arm-major: the earlier arm (1), then the lowest candidate.
    const SearchResult r = search.maximize(Distance(U, {0.0, 1.0, 1.0}, false, scored), threads);
    EXPECT_EQ(r.prior, 11);
    EXPECT_EQ(r.candidate, first_tie);
    EXPECT_DOUBLE_EQ(r.score, 1.0);
    // Arm 0 (bound 0 < 1 once a block of arm 1 is scored) is skipped whole on one thread.
    if (threads == 1) {
      EXPECT_EQ(scored.load(), 2 * ((N + 511) / 512));
    }
    // Candidate-major ties: the lowest candidate among the best, then the earlier arm.
    std::atomic<int> unused{0};
    const SearchResult c = search.maximize(Distance(U, {1.0, 0.0, 1.0}, true, unused), threads);
    EXPECT_EQ(c.candidate, first_tie);
    EXPECT_EQ(c.prior, 10);
  }
  // An objective that scores nothing: no candidate.
  struct Nothing : CandidateObjective {
    int arms() const override { return 2; }
    void score(int, long, long, BlockScores&) const override {}
  };
  EXPECT_EQ(search.maximize(Nothing{}, 2).candidate, -1);
  // An order that is not one of the arms is refused.
  struct BadOrder : Nothing {
    std::vector<int> order() const override { return {0}; }
  };
  EXPECT_THROW(search.maximize(BadOrder{}, 1), InputError);
}
