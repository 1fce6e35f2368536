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

// Better = higher score; ties to the earlier (choice position, candidate).
struct Best {
  double score = kNegInf;
  double acquisition = kNegInf;
  int position = std::numeric_limits<int>::max();
  long candidate = std::numeric_limits<long>::max();
  bool beats(const Best& o) const {
    if (score != o.score) return score > o.score;
    if (position != o.position) return position < o.position;
    return candidate < o.candidate;
  }
};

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
  const long N = size();
  const long blocks = (N + kBlock - 1) / kBlock;
  // Likeliest priors first: the pruning threshold then rises early.
  std::vector<int> order(positions);
  for (int c = 0; c < positions; ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return choice.log_weights[a] > choice.log_weights[b]; });
  std::vector<Best> local(static_cast<std::size_t>(positions * blocks));
  std::atomic<double> threshold(kNegInf);
  const BlockPosterior posterior(grid_, Ut_, prior_values_, models, choice.priors);

  parallel_for(local.size(), threads, [&](std::size_t task) {
    const int c = order[task / static_cast<std::size_t>(blocks)];
    const long start = static_cast<long>(task % static_cast<std::size_t>(blocks)) * kBlock;
    const long len = std::min(kBlock, N - start);
    const int p = choice.priors[c];
    const PriorModel& model = models[static_cast<std::size_t>(p)];
    const std::size_t K = model.components.size();
    const double w = choice.log_weights[c];
    Best& best = local[task];
    best.position = c;
    if (acq.kind == acquisition::AcquisitionKind::kEi && w + mixture_bound[c] < threshold.load(std::memory_order_relaxed))
      return;
    const auto offers = offered.col(p).segment(start, len);
    if (!offers.any()) return;

    // Per component: the posterior (sigma holds the variance until its square root is taken in place).
    std::vector<Eigen::ArrayXd> mean(K), sigma(K);
    for (std::size_t k = 0; k < K; ++k) {
      posterior.predict(p, k, start, len, mean[k], sigma[k]);
      sigma[k] = sigma[k].sqrt();
    }

    if (acq.kind == acquisition::AcquisitionKind::kUcb) {
      const Eigen::ArrayXd ucb = offers.select(mean[0] + acq.ucb_kappa * sigma[0], kNegInf);
      Eigen::Index i = 0;
      while (!offers[i]) ++i;
      for (Eigen::Index j = i + 1; j < len; ++j)
        if (offers[j] && ucb[j] > ucb[i]) i = j;  // the first maximum
      best = {w + ucb[i], ucb[i], c, start + static_cast<long>(i)};
      return;
    }
    const double incumbent = model.data().best_reward();
    Eigen::ArrayXd bound = mixture_log_ei(model, mean, sigma, incumbent, acq.ei_jitter, true) + w;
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
                   acquisition::log_expected_improvement(mean[k][i], sigma[k][i], incumbent, acq.ei_jitter);
      const double a = log_sum_exp(terms);
      Best b{w + a, a, c, start + static_cast<long>(i)};
      if (b.beats(best)) best = b;
    };
    score_one(first);
    raise_to(threshold, best.score);
    for (Eigen::Index i = 0; i < len; ++i) {
      if (i == first || !(bound[i] >= threshold.load(std::memory_order_relaxed))) continue;
      score_one(i);
      raise_to(threshold, best.score);
    }
  });

  Best overall;
  for (const Best& b : local)
    if (b.candidate != std::numeric_limits<long>::max() && b.beats(overall)) overall = b;  // skip empty blocks
  SearchResult r;
  if (overall.candidate == std::numeric_limits<long>::max()) return r;  // nothing offered
  r.prior = choice.priors[overall.position];
  r.candidate = overall.candidate;
  r.score = overall.score;
  r.acquisition = overall.acquisition;
  return r;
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
  const long N = size();
  const auto P = choice.priors.size();
  require(policy_groups.empty() || policy_groups.size() == models.size(),
          "candidate search: one policy group per prior is needed");
  for (int p : choice.priors) {
    require(p >= 0 && p < static_cast<int>(models.size()), "candidate search: prior index out of range");
    const PriorModel& m = models[static_cast<std::size_t>(p)];
    require(!m.components.empty() && m.components.size() == m.log_weights.size(),
            "candidate search: a prior's model needs one log weight per component");
  }
  // log(w_p EI_p(i)) for every prior of the choice and every candidate it knows (-inf elsewhere).
  Matrix scores = Matrix::Constant(N, static_cast<Eigen::Index>(P), kNegInf);
  const BlockPosterior posterior(grid_, Ut_, prior_values_, models, choice.priors);
  parallel_for(P, threads, [&](std::size_t c) {
    const int p = choice.priors[c];
    const PriorModel& model = models[static_cast<std::size_t>(p)];
    const std::size_t K = model.components.size();
    const double best = model.data().best_reward();
    for (long start = 0; start < N; start += kBlock) {
      check_stop();
      const long len = std::min(kBlock, N - start);
      const auto knows = known_.col(p).segment(start, len);
      if (!knows.any()) continue;
      std::vector<Eigen::ArrayXd> mean(K), sigma(K);
      for (std::size_t k = 0; k < K; ++k) {
        posterior.predict(p, k, start, len, mean[k], sigma[k]);
        sigma[k] = sigma[k].sqrt();
      }
      const Eigen::ArrayXd log_ei = mixture_log_ei(model, mean, sigma, best, acq.ei_jitter, false);
      for (long i = 0; i < len; ++i) {
        if (!knows[i]) continue;
        scores(start + i, static_cast<Eigen::Index>(c)) = choice.log_weights[c] + log_ei[i];
      }
    }
  });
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
  // Per candidate and group, in a fixed order: log sum_p exp(score) - log sum_p w_p over the
  // knowing priors.
  SearchResult r;
  double best_score = kNegInf;
  for (long i = 0; i < N; ++i) {
    for (const std::vector<std::size_t>& members : together) {
      int runner = -1;
      double top = kNegInf, weight_top = kNegInf;
      for (std::size_t c : members) {
        const int p = choice.priors[c];
        if (!known_(i, p)) continue;
        top = std::max(top, scores(i, static_cast<Eigen::Index>(c)));
        weight_top = std::max(weight_top, choice.log_weights[c]);
        if (offered(i, p) &&
            (runner < 0 || scores(i, static_cast<Eigen::Index>(c)) > scores(i, static_cast<Eigen::Index>(runner))))
          runner = static_cast<int>(c);
      }
      if (runner < 0 || top == kNegInf) continue;
      double sum = 0, weights = 0, count = 0;
      for (std::size_t c : members) {
        if (!known_(i, choice.priors[c])) continue;
        sum += std::exp(scores(i, static_cast<Eigen::Index>(c)) - top);
        weights += std::exp(choice.log_weights[c] - weight_top);
        count += 1;
      }
      const double score =
          normalize ? top + std::log(sum) - weight_top - std::log(weights) : top + std::log(sum / count);
      if (score > best_score || r.candidate < 0) {
        best_score = score;
        r.candidate = i;
        r.prior = choice.priors[static_cast<std::size_t>(runner)];
        r.score = score;
        r.acquisition = scores(i, runner) - choice.log_weights[static_cast<std::size_t>(runner)];
      }
    }
  }
  return r;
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
  struct Pick {
    double log_ei = kNegInf;
    long candidate = -1;
    int prior = -1;
  };
  const long blocks = (N + kBlock - 1) / kBlock;
  std::vector<Pick> local(static_cast<std::size_t>(blocks));
  const double best = gp.best_reward();
  parallel_for(local.size(), threads, [&](std::size_t b) {
    const long start = static_cast<long>(b) * kBlock, len = std::min(kBlock, N - start);
    if (!offered.middleRows(start, len).any()) return;
    Eigen::ArrayXd m, v;
    gp.predict_rows(Ut_.middleRows(start, len), mean.segment(start, len), features.middleRows(start, len), m, v);
    for (long k = 0; k < len; ++k) {
      const long i = start + k;
      int runner = -1;
      for (Eigen::Index p = 0; p < P; ++p)
        if (offered(i, p) && (runner < 0 || policy_rank[p] > policy_rank[runner])) runner = static_cast<int>(p);
      if (runner < 0) continue;
      const double sigma = std::sqrt(v[k] + extra_variance[i] + policy_variance[runner]);
      const double a = acquisition::log_expected_improvement(m[k], sigma, best, acq.ei_jitter);
      if (local[b].candidate < 0 || a > local[b].log_ei) local[b] = {a, i, runner};
    }
  });
  Pick overall;
  for (const Pick& p : local)  // blocks in candidate order: the first maximum wins ties
    if (p.candidate >= 0 && (overall.candidate < 0 || p.log_ei > overall.log_ei)) overall = p;
  SearchResult r;
  if (overall.candidate < 0) return r;
  r.candidate = overall.candidate;
  r.prior = overall.prior;
  r.score = r.acquisition = overall.log_ei;
  return r;
}

}  // namespace mlei::search
