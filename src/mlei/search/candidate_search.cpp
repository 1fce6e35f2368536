#include "mlei/search/candidate_search.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/core/log_sum_exp.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/interrupt.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/gp/grid_cross_covariance.hpp"

namespace mlei::search {

namespace {

constexpr long kBlock = 512;
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

void raise_to(std::atomic<double>& target, double value) {
  double cur = target.load(std::memory_order_relaxed);
  while (value > cur && !target.compare_exchange_weak(cur, value, std::memory_order_relaxed)) {
  }
}

// What every block of a prior needs beyond its GP: the best observation and a bound of log EI.
struct PriorBound {
  double best = kNegInf;
  // Bound of log EI over every candidate: mu <= max prior + k_max |alpha|_1 since |k_i| <= k_max
  // (sf^2, plus the scaling's s_a^2 |p| |p_i| + s_b^2), and sigma^2 <= sf^2 + g + s_a^2 p^2 + s_b^2
  // (g the prior's gap variance, which no observation reduces).
  // A prior whose bound plus weight is below the running best is skipped whole.
  double log_ei_bound = std::numeric_limits<double>::infinity();
};

PriorBound bound_of(const gp::GaussianProcess& gp, double max_prior, double max_abs_prior, double xi) {
  PriorBound f;
  const double sf2 = gp.kernel().signal_variance();
  const gp::PriorScaling& scaling = gp.prior_scaling();
  f.best = gp.best_reward();
  const double max_abs_observed = gp.size() > 0 ? gp.prior_values().cwiseAbs().maxCoeff() : 0.0;
  const double k_max = sf2 + scaling.covariance(max_abs_prior, max_abs_observed);
  const double max_mean = max_prior + k_max * gp.alpha().lpNorm<1>();
  const double max_sigma = std::sqrt(sf2 + gp.gap_variance() + scaling.covariance(max_abs_prior, max_abs_prior));
  f.log_ei_bound = std::log(std::max(max_mean - xi - f.best, 0.0) + 0.3989422804014327 * max_sigma);
  f.log_ei_bound += 1e-9 * (1.0 + std::abs(f.log_ei_bound));
  return f;
}

// The posteriors of blocks of candidates under the models of the searched priors: through grid
// tables (gp/grid_cross_covariance.hpp) where the candidates lie on a tensor grid and a GP's kernel
// is the squared exponential, else through the kernel itself.
class BlockPosterior {
 public:
  BlockPosterior(const std::optional<gp::TensorGrid>& grid, const Matrix& Ut, const Matrix& prior_values,
                 const std::vector<PriorModel>& models, const std::vector<int>& priors)
      : Ut_(Ut), prior_values_(prior_values), models_(models), tables_(models.size()) {
    if (!grid) return;
    for (int p : priors) {
      auto& tables = tables_[static_cast<std::size_t>(p)];
      if (!tables.empty()) continue;  // a prior listed twice
      for (const gp::GaussianProcess* g : models[static_cast<std::size_t>(p)].components) {
        if (g->kernel().type() == gp::KernelType::kSquaredExponentialArd && g->size() > 0)
          tables.emplace_back(std::in_place, *grid, g->kernel(), g->points());
        else
          tables.emplace_back();
      }
    }
  }

  /// Means and variances of candidates [start, start + len) under component k of prior p's model.
  void predict(int p, std::size_t k, long start, long len, Eigen::ArrayXd& mean, Eigen::ArrayXd& variance) const {
    const auto P = static_cast<std::size_t>(p);
    const gp::GaussianProcess& g = *models_[P].components[k];
    const auto values = prior_values_.col(p).segment(start, len);
    if (k < tables_[P].size() && tables_[P][k]) {
      thread_local Matrix K;
      tables_[P][k]->rows(start, len, K);
      g.predict_from_cross(K, values, mean, variance);
    } else {
      g.predict_rows(Ut_.middleRows(start, len), values, mean, variance);
    }
  }

  /// Every component's mean and standard deviation (not variance) at those candidates.
  void predict_all(int p, std::size_t components, long start, long len, std::vector<Eigen::ArrayXd>& mean,
                   std::vector<Eigen::ArrayXd>& sigma) const {
    mean.resize(components);
    sigma.resize(components);
    for (std::size_t k = 0; k < components; ++k) {
      predict(p, k, start, len, mean[k], sigma[k]);
      sigma[k] = sigma[k].sqrt();
    }
  }

 private:
  const Matrix& Ut_;
  const Matrix& prior_values_;
  const std::vector<PriorModel>& models_;
  std::vector<std::vector<std::optional<gp::GridCrossCovariance>>> tables_;  // [prior][component]
};

// log-sum-exp over a model's components of log w_k + log EI_k (or of the EI bound, `bound`), per
// candidate of a block; with one component of weight log 1 = 0, that component's value bit for bit.
Eigen::ArrayXd mixture_log_ei(const PriorModel& model, const std::vector<Eigen::ArrayXd>& mean,
                              const std::vector<Eigen::ArrayXd>& sigma, double best, double xi, bool bound) {
  const std::size_t K = model.components.size();
  auto one = [&](std::size_t k) -> Eigen::ArrayXd {
    if (bound) return acquisition::log_expected_improvement_bound(mean[k], sigma[k], best, xi) + model.log_weights[k];
    Eigen::ArrayXd v(mean[k].size());
    for (Eigen::Index i = 0; i < v.size(); ++i)
      v[i] = acquisition::log_expected_improvement(mean[k][i], sigma[k][i], best, xi);
    return v + model.log_weights[k];
  };
  if (K == 1) return one(0);
  std::vector<Eigen::ArrayXd> terms;
  for (std::size_t k = 0; k < K; ++k) terms.push_back(one(k));
  Eigen::ArrayXd top = terms[0];
  for (std::size_t k = 1; k < K; ++k) top = top.max(terms[k]);
  Eigen::ArrayXd sum = Eigen::ArrayXd::Zero(top.size());
  for (std::size_t k = 0; k < K; ++k) sum += (terms[k] - top).exp();
  // A candidate where every component's EI is 0 stays -inf (top - top would be NaN).
  return (top == kNegInf).select(top, top + sum.log());
}


bool beats(const BlockScores::Best& a, const BlockScores::Best& b, bool candidate_major) {
  if (a.score != b.score) return a.score > b.score;
  if (candidate_major && a.candidate != b.candidate) return a.candidate < b.candidate;
  if (a.arm != b.arm) return a.arm < b.arm;
  return a.candidate < b.candidate;
}

// MLEI's objective (and every rule's that searches a choice of priors): arm c is prior
// choice.priors[c], its score the choice's log weight + the log EI of its model (or its UCB). Each
// block prunes with a cheap bound of log EI before computing the exact value.
class WeightedAcquisition : public CandidateObjective {
 public:
  WeightedAcquisition(const std::vector<PriorModel>& models, const acquisition::PriorChoice& choice,
                      const acquisition::AcquisitionSpec& acq, const CandidateMask& offered,
                      const BlockPosterior& posterior, std::vector<double> mixture_bound)
      : models_(models), choice_(choice), acq_(acq), offered_(offered), posterior_(posterior),
        mixture_bound_(std::move(mixture_bound)) {}
  int arms() const override { return static_cast<int>(choice_.priors.size()); }
  double bound(int c) const override {
    return acq_.kind == acquisition::AcquisitionKind::kEi ? choice_.log_weights[c] + mixture_bound_[c]
                                                          : std::numeric_limits<double>::infinity();
  }
  // Likeliest priors first: the pruning threshold then rises early.
  std::vector<int> order() const override {
    std::vector<int> order = CandidateObjective::order();
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return choice_.log_weights[a] > choice_.log_weights[b]; });
    return order;
  }
  void score(int c, long start, long len, BlockScores& out) const override {
    const int p = choice_.priors[c];
    const PriorModel& model = models_[static_cast<std::size_t>(p)];
    const std::size_t K = model.components.size();
    const double w = choice_.log_weights[c];
    const auto offers = offered_.col(p).segment(start, len);
    if (!offers.any()) return;
    std::vector<Eigen::ArrayXd> mean, sigma;
    posterior_.predict_all(p, K, start, len, mean, sigma);
    if (acq_.kind == acquisition::AcquisitionKind::kUcb) {
      const Eigen::ArrayXd ucb = offers.select(mean[0] + acq_.ucb_kappa * sigma[0], kNegInf);
      Eigen::Index i = 0;
      while (!offers[i]) ++i;
      for (Eigen::Index j = i + 1; j < len; ++j)
        if (offers[j] && ucb[j] > ucb[i]) i = j;  // the first maximum
      out.offer(start + static_cast<long>(i), w + ucb[i], ucb[i], p);
      return;
    }
    const double incumbent = model.data().best_reward();
    Eigen::ArrayXd bound = mixture_log_ei(model, mean, sigma, incumbent, acq_.ei_jitter, true) + w;
    // A relative margin covers rounding: the bound is tight in the far tail, and it is computed
    // differently from the exact value. A candidate not offered gets NaN, which no test passes.
    bound += 1e-9 * (1.0 + bound.abs());
    for (Eigen::Index i = 0; i < len; ++i)  // a plain loop: Eigen 3.4 does not vectorise select
      bound[i] = offers[i] ? bound[i] : std::numeric_limits<double>::quiet_NaN();
    // Start from the block's most promising offered candidate so pruning bites at once.
    Eigen::Index first = 0;
    while (!offers[first]) ++first;
    for (Eigen::Index i = first + 1; i < len; ++i)
      if (bound[i] > bound[first]) first = i;
    std::vector<double> terms(K);
    auto score_one = [&](Eigen::Index i) {
      for (std::size_t k = 0; k < K; ++k)
        terms[k] = model.log_weights[k] +
                   acquisition::log_expected_improvement(mean[k][i], sigma[k][i], incumbent, acq_.ei_jitter);
      const double a = log_sum_exp(terms);
      out.offer(start + static_cast<long>(i), w + a, a, p);
    };
    score_one(first);
    for (Eigen::Index i = 0; i < len; ++i)
      if (i != first && bound[i] >= out.threshold()) score_one(i);
  }

 private:
  const std::vector<PriorModel>& models_;
  const acquisition::PriorChoice& choice_;
  const acquisition::AcquisitionSpec& acq_;
  const CandidateMask& offered_;
  const BlockPosterior& posterior_;
  std::vector<double> mixture_bound_;
};

// Model averaging's objective: an arm is a group of the choice's priors (a policy group, or all of
// them), its score at a candidate log sum_p w_p EI_p / sum_p w_p over the group's priors that know
// it (or, not normalised, log of the mean of w_p EI_p), run with the offering prior of largest
// w_p EI_p. Ties go to the lower candidate, as a scan of the candidates would.
class AveragedAcquisition : public CandidateObjective {
 public:
  AveragedAcquisition(const std::vector<PriorModel>& models, const acquisition::PriorChoice& choice,
                      const acquisition::AcquisitionSpec& acq, const CandidateMask& offered,
                      const CandidateMask& known, const BlockPosterior& posterior,
                      std::vector<std::vector<std::size_t>> together, bool normalize)
      : models_(models), choice_(choice), acq_(acq), offered_(offered), known_(known), posterior_(posterior),
        together_(std::move(together)), normalize_(normalize) {}
  int arms() const override { return static_cast<int>(together_.size()); }
  bool candidate_major() const override { return true; }
  void score(int g, long start, long len, BlockScores& out) const override {
    const std::vector<std::size_t>& members = together_[static_cast<std::size_t>(g)];
    // log(w_p EI_p(i)) for every member and every candidate of the block it knows (-inf elsewhere).
    Matrix scores = Matrix::Constant(len, static_cast<Eigen::Index>(members.size()), kNegInf);
    for (std::size_t m = 0; m < members.size(); ++m) {
      const int p = choice_.priors[members[m]];
      const auto knows = known_.col(p).segment(start, len);
      if (!knows.any()) continue;
      const PriorModel& model = models_[static_cast<std::size_t>(p)];
      const std::size_t K = model.components.size();
      std::vector<Eigen::ArrayXd> mean, sigma;
      posterior_.predict_all(p, K, start, len, mean, sigma);
      const Eigen::ArrayXd log_ei =
          mixture_log_ei(model, mean, sigma, model.data().best_reward(), acq_.ei_jitter, false);
      for (long i = 0; i < len; ++i)
        if (knows[i]) scores(i, static_cast<Eigen::Index>(m)) = choice_.log_weights[members[m]] + log_ei[i];
    }
    // Per candidate: log sum_p exp(score) - log sum_p w_p over the knowing priors.
    for (long i = 0; i < len; ++i) {
      const long candidate = start + i;
      int runner = -1;
      double top = kNegInf, weight_top = kNegInf;
      for (std::size_t m = 0; m < members.size(); ++m) {
        const int p = choice_.priors[members[m]];
        if (!known_(candidate, p)) continue;
        const double s = scores(i, static_cast<Eigen::Index>(m));
        top = std::max(top, s);
        weight_top = std::max(weight_top, choice_.log_weights[members[m]]);
        if (offered_(candidate, p) && (runner < 0 || s > scores(i, runner))) runner = static_cast<int>(m);
      }
      if (runner < 0 || top == kNegInf) continue;
      double sum = 0, weights = 0, count = 0;
      for (std::size_t m = 0; m < members.size(); ++m) {
        if (!known_(candidate, choice_.priors[members[m]])) continue;
        sum += std::exp(scores(i, static_cast<Eigen::Index>(m)) - top);
        weights += std::exp(choice_.log_weights[members[m]] - weight_top);
        count += 1;
      }
      const double score =
          normalize_ ? top + std::log(sum) - weight_top - std::log(weights) : top + std::log(sum / count);
      const std::size_t chosen = members[static_cast<std::size_t>(runner)];
      out.offer(candidate, score, scores(i, runner) - choice_.log_weights[chosen], choice_.priors[chosen]);
    }
  }

 private:
  const std::vector<PriorModel>& models_;
  const acquisition::PriorChoice& choice_;
  const acquisition::AcquisitionSpec& acq_;
  const CandidateMask& offered_;
  const CandidateMask& known_;
  const BlockPosterior& posterior_;
  std::vector<std::vector<std::size_t>> together_;  // per arm, its members' positions in the choice
  bool normalize_;
};

// The prior combination's objective: one arm, the mixture's log EI, each candidate run with the
// offering prior of largest policy rank, whose policy variance adds to the mixture's.
class CombinedAcquisition : public CandidateObjective {
 public:
  CombinedAcquisition(const gp::GaussianProcess& gp, const Matrix& Ut, const Vector& mean, const Matrix& features,
                      const Vector& extra_variance, const Vector& policy_rank, const Vector& policy_variance,
                      const acquisition::AcquisitionSpec& acq, const CandidateMask& offered)
      : gp_(gp), Ut_(Ut), mean_(mean), features_(features), extra_variance_(extra_variance),
        policy_rank_(policy_rank), policy_variance_(policy_variance), acq_(acq), offered_(offered) {}
  int arms() const override { return 1; }
  void score(int, long start, long len, BlockScores& out) const override {
    if (!offered_.middleRows(start, len).any()) return;
    Eigen::ArrayXd m, v;
    gp_.predict_rows(Ut_.middleRows(start, len), mean_.segment(start, len), features_.middleRows(start, len), m, v);
    const double best = gp_.best_reward();
    for (long k = 0; k < len; ++k) {
      const long i = start + k;
      int runner = -1;
      for (Eigen::Index p = 0; p < offered_.cols(); ++p)
        if (offered_(i, p) && (runner < 0 || policy_rank_[p] > policy_rank_[runner])) runner = static_cast<int>(p);
      if (runner < 0) continue;
      const double sigma = std::sqrt(v[k] + extra_variance_[i] + policy_variance_[runner]);
      const double a = acquisition::log_expected_improvement(m[k], sigma, best, acq_.ei_jitter);
      out.offer(i, a, a, runner);
    }
  }

 private:
  const gp::GaussianProcess& gp_;
  const Matrix& Ut_;
  const Vector &mean_;
  const Matrix& features_;
  const Vector &extra_variance_, &policy_rank_, &policy_variance_;
  const acquisition::AcquisitionSpec& acq_;
  const CandidateMask& offered_;
};

}  // namespace

CandidateSearch::CandidateSearch(Matrix U, Matrix prior_values, CandidateMask known)
    : U_(std::move(U)),
      Ut_(U_.transpose()),
      prior_values_(std::move(prior_values)),
      known_(std::move(known)),
      grid_(gp::TensorGrid::of_rows(Ut_)) {
  require(U_.cols() > 0, "candidate search: no candidate given");
  require(prior_values_.rows() == U_.cols(), "candidate search: prior values for " +
                                                 std::to_string(prior_values_.rows()) + " candidates, but " +
                                                 std::to_string(U_.cols()) + " candidates");
  require(U_.allFinite() && prior_values_.allFinite(), "candidate search: candidates and prior values must be finite");
  if (known_.size() == 0) known_ = CandidateMask::Constant(prior_values_.rows(), prior_values_.cols(), true);
  require(known_.rows() == prior_values_.rows() && known_.cols() == prior_values_.cols(),
          "candidate search: the mask of known candidates must be candidates x priors");
  for (Eigen::Index p = 0; p < prior_values_.cols(); ++p) {
    double m = kNegInf, a = 0;
    for (Eigen::Index i = 0; i < prior_values_.rows(); ++i) {
      if (!known_(i, p)) continue;
      m = std::max(m, prior_values_(i, p));
      a = std::max(a, std::abs(prior_values_(i, p)));
    }
    prior_max_.push_back(m);
    prior_abs_max_.push_back(a);
  }
}

SearchResult CandidateSearch::maximize(const std::vector<const gp::GaussianProcess*>& gps,
                                       const acquisition::PriorChoice& choice, const acquisition::AcquisitionSpec& acq,
                                       const CandidateMask& offered, int threads) const {
  return maximize(single_models(gps), choice, acq, offered, threads);
}

void BlockScores::offer(long candidate, double score, double acquisition, int prior) {
  const Best b{score, acquisition, arm_, prior, candidate};
  if (beats(b, *best_, candidate_major_)) *best_ = b;
  raise_to(*threshold_, best_->score);
}

std::vector<int> CandidateObjective::order() const {
  std::vector<int> order(static_cast<std::size_t>(arms()));
  for (std::size_t a = 0; a < order.size(); ++a) order[a] = static_cast<int>(a);
  return order;
}

SearchResult CandidateSearch::maximize(const CandidateObjective& objective, int threads) const {
  const int arms = objective.arms();
  const std::vector<int> order = objective.order();
  require(static_cast<int>(order.size()) == arms, "candidate search: the objective's order is not one of its arms");
  const bool candidate_major = objective.candidate_major();
  const long N = size();
  const long blocks = (N + kBlock - 1) / kBlock;
  constexpr long kNone = std::numeric_limits<long>::max();
  std::vector<BlockScores::Best> local(static_cast<std::size_t>(arms) * static_cast<std::size_t>(blocks),
                                       BlockScores::Best{kNegInf, kNegInf, 0, -1, kNone});
  std::atomic<double> threshold(kNegInf);
  parallel_for(local.size(), threads, [&](std::size_t task) {
    check_stop();
    const int arm = order[task / static_cast<std::size_t>(blocks)];
    const long start = static_cast<long>(task % static_cast<std::size_t>(blocks)) * kBlock;
    BlockScores::Best& best = local[task];
    best.arm = arm;
    if (objective.bound(arm) < threshold.load(std::memory_order_relaxed)) return;
    BlockScores out(&threshold, &best, arm, candidate_major);
    objective.score(arm, start, std::min(kBlock, N - start), out);
  });
  BlockScores::Best overall{kNegInf, kNegInf, std::numeric_limits<int>::max(), -1, kNone};
  for (const BlockScores::Best& b : local)
    if (b.candidate != kNone && beats(b, overall, candidate_major)) overall = b;  // skip empty blocks
  SearchResult r;
  if (overall.candidate == kNone) return r;  // nothing scored
  r.prior = overall.prior;
  r.candidate = overall.candidate;
  r.score = overall.score;
  r.acquisition = overall.acquisition;
  return r;
}

SearchResult CandidateSearch::maximize(const std::vector<PriorModel>& models, const acquisition::PriorChoice& choice,
                                       const acquisition::AcquisitionSpec& acq, const CandidateMask& offered,
                                       int threads) const {
  require(!choice.priors.empty(), "candidate search: no prior to search");
  require(static_cast<Eigen::Index>(models.size()) == prior_values_.cols(),
          "candidate search: one model per prior is needed");
  require(offered.rows() == known_.rows() && offered.cols() == known_.cols(),
          "candidate search: the mask of offered candidates must be candidates x priors");
  const int positions = static_cast<int>(choice.priors.size());
  // Per position, each component's bound and the mixture's: log-sum-exp of weight + bound.
  std::vector<std::vector<PriorBound>> bounds(positions);
  std::vector<double> mixture_bound(positions);
  for (int c = 0; c < positions; ++c) {
    int p = choice.priors[c];
    require(p >= 0 && p < static_cast<int>(models.size()), "candidate search: prior index out of range");
    const PriorModel& m = models[static_cast<std::size_t>(p)];
    require(!m.components.empty() && m.components.size() == m.log_weights.size(),
            "candidate search: a prior's model needs one log weight per component");
    require(acq.kind == acquisition::AcquisitionKind::kEi || m.components.size() == 1,
            "candidate search: a mixture of GPs is searched by EI, not UCB");
    std::vector<double> terms;
    for (std::size_t k = 0; k < m.components.size(); ++k) {
      bounds[c].push_back(bound_of(*m.components[k], prior_max_[static_cast<std::size_t>(p)],
                                   prior_abs_max_[static_cast<std::size_t>(p)], acq.ei_jitter));
      terms.push_back(m.log_weights[k] + bounds[c].back().log_ei_bound);
    }
    mixture_bound[c] = log_sum_exp(terms);
  }
  const BlockPosterior posterior(grid_, Ut_, prior_values_, models, choice.priors);
  return maximize(WeightedAcquisition(models, choice, acq, offered, posterior, std::move(mixture_bound)), threads);
}

SearchResult CandidateSearch::maximize_average(const std::vector<const gp::GaussianProcess*>& gps,
                                               const acquisition::PriorChoice& choice,
                                               const acquisition::AcquisitionSpec& acq, const CandidateMask& offered,
                                               int threads) const {
  return maximize_average(single_models(gps), choice, acq, offered, threads);
}

SearchResult CandidateSearch::maximize_average(const std::vector<PriorModel>& models,
                                               const acquisition::PriorChoice& choice,
                                               const acquisition::AcquisitionSpec& acq, const CandidateMask& offered,
                                               int threads, const std::vector<int>& policy_groups,
                                               bool normalize) const {
  require(acq.kind == acquisition::AcquisitionKind::kEi, "candidate search: model averaging averages EI, not UCB");
  require(!choice.priors.empty(), "candidate search: no prior to search");
  require(offered.rows() == known_.rows() && offered.cols() == known_.cols(),
          "candidate search: the mask of offered candidates must be candidates x priors");
  const auto P = choice.priors.size();
  require(policy_groups.empty() || policy_groups.size() == models.size(),
          "candidate search: one policy group per prior is needed");
  for (int p : choice.priors) {
    require(p >= 0 && p < static_cast<int>(models.size()), "candidate search: prior index out of range");
    const PriorModel& m = models[static_cast<std::size_t>(p)];
    require(!m.components.empty() && m.components.size() == m.log_weights.size(),
            "candidate search: a prior's model needs one log weight per component");
  }
  // The priors averaged together: those of one policy group (they predict the same policy at a
  // candidate), or every prior of the choice without groups. Groups in the order they first appear.
  std::vector<std::vector<std::size_t>> together;
  if (policy_groups.empty()) {
    together.emplace_back();
    for (std::size_t c = 0; c < P; ++c) together.back().push_back(c);
  } else {
    std::vector<int> ids;
    for (std::size_t c = 0; c < P; ++c) {
      const int g = policy_groups[static_cast<std::size_t>(choice.priors[c])];
      const auto at = std::find(ids.begin(), ids.end(), g);
      if (at == ids.end()) {
        ids.push_back(g);
        together.push_back({c});
      } else {
        together[static_cast<std::size_t>(at - ids.begin())].push_back(c);
      }
    }
  }
  const BlockPosterior posterior(grid_, Ut_, prior_values_, models, choice.priors);
  return maximize(AveragedAcquisition(models, choice, acq, offered, known_, posterior, std::move(together), normalize),
                  threads);
}

SearchResult CandidateSearch::maximize_combined(const gp::GaussianProcess& gp, const Vector& mean,
                                                const Matrix& features, const Vector& extra_variance,
                                                const Vector& policy_rank, const Vector& policy_variance,
                                                const acquisition::AcquisitionSpec& acq, const CandidateMask& offered,
                                                int threads) const {
  require(acq.kind == acquisition::AcquisitionKind::kEi, "candidate search: the prior combination is searched by EI");
  const long N = size();
  const Eigen::Index P = known_.cols();
  require(mean.size() == N && features.rows() == N && extra_variance.size() == N,
          "candidate search: the combination needs a mean, features and a variance per candidate");
  require(policy_rank.size() == P && policy_variance.size() == P,
          "candidate search: the combination needs a rank and a variance per prior");
  require(offered.rows() == known_.rows() && offered.cols() == P,
          "candidate search: the mask of offered candidates must be candidates x priors");
  return maximize(CombinedAcquisition(gp, Ut_, mean, features, extra_variance, policy_rank, policy_variance, acq,
                                      offered),
                  threads);
}

}  // namespace mlei::search
