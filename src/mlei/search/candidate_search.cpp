#include "mlei/search/candidate_search.hpp"

#include <atomic>
#include <cmath>
#include <limits>

#include "mlei/acquisition/expected_improvement.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"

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

// What a prior's GP contributes to every block: [L^-1; alpha^T] and its best observation.
struct PosteriorFactors {
  Matrix A;  // (n + 1) x n
  double sf2 = 1;
  double best = kNegInf;
};

PosteriorFactors factors_of(const gp::GaussianProcess& gp) {
  PosteriorFactors f;
  const Eigen::Index n = gp.size();
  f.sf2 = gp.kernel().signal_variance();
  f.best = gp.best_reward();
  f.A.resize(n + 1, n);
  if (n > 0) {
    f.A.topRows(n) = gp.cholesky().triangularView<Eigen::Lower>().solve(Matrix::Identity(n, n));
    f.A.row(n) = gp.alpha().transpose();
  }
  return f;
}

}  // namespace

CandidateSearch::CandidateSearch(Matrix U, Matrix prior_values) : U_(std::move(U)), prior_values_(std::move(prior_values)) {
  require(U_.cols() > 0, "candidate search: no candidate given");
  require(prior_values_.rows() == U_.cols(), "candidate search: prior values for " +
                                                 std::to_string(prior_values_.rows()) + " candidates, but " +
                                                 std::to_string(U_.cols()) + " candidates");
  require(U_.allFinite() && prior_values_.allFinite(), "candidate search: candidates and prior values must be finite");
}

SearchResult CandidateSearch::maximize(const std::vector<const gp::GaussianProcess*>& gps,
                                       const acquisition::PriorChoice& choice, const AcquisitionSpec& acq,
                                       int threads) const {
  require(!choice.priors.empty(), "candidate search: no prior to search");
  require(static_cast<Eigen::Index>(gps.size()) == prior_values_.cols(),
          "candidate search: one GP per prior is needed");
  const int positions = static_cast<int>(choice.priors.size());
  std::vector<PosteriorFactors> factors(positions);
  for (int c = 0; c < positions; ++c) {
    int p = choice.priors[c];
    require(p >= 0 && p < static_cast<int>(gps.size()), "candidate search: prior index out of range");
    factors[c] = factors_of(*gps[p]);
  }
  const long N = size();
  const long blocks = (N + kBlock - 1) / kBlock;
  std::vector<Best> local(static_cast<std::size_t>(positions * blocks));
  std::atomic<double> threshold(kNegInf);

  parallel_for(local.size(), threads, [&](std::size_t task) {
    const int c = static_cast<int>(task / static_cast<std::size_t>(blocks));
    const long start = static_cast<long>(task % static_cast<std::size_t>(blocks)) * kBlock;
    const long len = std::min(kBlock, N - start);
    const int p = choice.priors[c];
    const gp::GaussianProcess& gp = *gps[p];
    const PosteriorFactors& f = factors[c];
    const double w = choice.log_weights[c];
    const Eigen::Index n = gp.size();

    Eigen::ArrayXd mean = prior_values_.col(p).segment(start, len).array();
    Eigen::ArrayXd sigma;
    if (n > 0) {
      Matrix M = f.A * gp.kernel().cross(gp.points(), U_.middleCols(start, len));  // (n+1) x len
      mean += M.row(n).transpose().array();
      sigma = (f.sf2 - M.topRows(n).colwise().squaredNorm().transpose().array()).max(0.0).sqrt();
    } else {
      sigma = Eigen::ArrayXd::Constant(len, std::sqrt(f.sf2));
    }

    Best best;
    best.position = c;
    if (acq.kind == AcquisitionKind::Ucb) {
      Eigen::ArrayXd ucb = mean + acq.ucb_kappa * sigma;
      Eigen::Index i;
      double v = ucb.maxCoeff(&i);  // first maximum
      best = {w + v, v, c, start + static_cast<long>(i)};
    } else {
      const double target = f.best + acq.ei_jitter;
      // Upper bound of log EI: log(max(0, mu - M) + sigma / sqrt(2 pi)), vectorised.
      Eigen::ArrayXd bound = ((mean - target).max(0.0) + 0.3989422804014327 * sigma).log() + w;
      // Start from the block's most promising candidate so pruning bites at once.
      Eigen::Index first;
      bound.maxCoeff(&first);
      auto score_one = [&](Eigen::Index i) {
        double a = acquisition::log_expected_improvement(mean[i], sigma[i], f.best, acq.ei_jitter);
        Best b{w + a, a, c, start + static_cast<long>(i)};
        if (b.beats(best)) best = b;
      };
      score_one(first);
      raise_to(threshold, best.score);
      for (Eigen::Index i = 0; i < len; ++i) {
        // The margin covers rounding: the bound and the exact value are computed differently.
        if (i == first || bound[i] + 1e-9 < threshold.load(std::memory_order_relaxed)) continue;
        score_one(i);
        raise_to(threshold, best.score);
      }
    }
    local[task] = best;
  });

  Best overall;
  for (const Best& b : local)
    if (b.beats(overall)) overall = b;
  if (overall.position == std::numeric_limits<int>::max()) overall = {kNegInf, kNegInf, 0, 0};
  SearchResult r;
  r.prior = choice.priors[overall.position];
  r.candidate = overall.candidate;
  r.score = overall.score;
  r.acquisition = overall.acquisition;
  return r;
}

}  // namespace mlei::search
