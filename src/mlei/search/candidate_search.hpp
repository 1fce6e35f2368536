#pragma once
// Exhaustive maximisation of the acquisition over a finite candidate set (e.g. the 15625 cells
// of a behavior-performance map), batched over all candidates and priors and multi-threaded.
//
// Per prior, the posterior of a block of B candidates is the cross-kernel K* (B x n), then one
// dense product K* [L^-T, alpha], whose first n columns give sigma^2 = sf^2 - |L^-1 k|^2 and
// last column the mean. Priors are looked up once per candidate set, not per call. EI is pruned
// with a cheap upper bound (one log) before the exact log EI, so the result is the exact
// maximiser; ties go to the first prior of the choice, then the lowest candidate index, so the
// answer does not depend on the number of threads.
//
// Candidates on a tensor grid (a map's cell centres) get their squared-exponential
// cross-covariances from tables (gp/grid_cross_covariance.hpp): the same posteriors to the last bits.
//
// Each prior searches only the candidates it offers (a mask): a map offers the cells it fills,
// and a candidate already evaluated with a prior is withdrawn from it (bo::RepeatRule).
//
// The search itself takes any objective (CandidateObjective: a score per (arm, candidate), a block
// at a time); MLEI's weighted acquisition, model averaging and the prior combination are three.
#include <atomic>
#include <limits>
#include <optional>
#include <vector>

#include "mlei/acquisition/acquisition.hpp"
#include "mlei/acquisition/prior_selection.hpp"
#include "mlei/core/types.hpp"
#include "mlei/gp/gaussian_process.hpp"
#include "mlei/gp/grid_cross_covariance.hpp"
#include "mlei/search/prior_model.hpp"
#include "mlei/search/search_result.hpp"

namespace mlei::search {

/// offered(i, p): prior p may propose candidate i.
using CandidateMask = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;

/// Where an objective puts the scores of one block of candidates (CandidateObjective::score).
class BlockScores {
 public:
  /// The best score found so far by any block: a candidate the objective can show to score below
  /// it need not be offered.
  double threshold() const { return threshold_->load(std::memory_order_relaxed); }
  /// One scored candidate: its score, its acquisition (the score without the arm's weight) and the
  /// prior whose policy it runs.
  void offer(long candidate, double score, double acquisition, int prior);

  /// A block's best so far (kept by the search).
  struct Best {
    double score, acquisition;
    int arm, prior;
    long candidate;
  };

 private:
  friend class CandidateSearch;
  BlockScores(std::atomic<double>* threshold, Best* best, int arm, bool candidate_major)
      : threshold_(threshold), best_(best), arm_(arm), candidate_major_(candidate_major) {}
  std::atomic<double>* threshold_;
  Best* best_;
  int arm_;
  bool candidate_major_;
};

/// What the exhaustive search maximises: a score for each (arm, candidate) pair, computed a block
/// of consecutive candidates at a time, the blocks in parallel. An arm is what competes at a
/// candidate: one prior (MLEI), a group of priors (model averaging), one mixture (the prior
/// combination). Ties go to the earlier arm, then to the lower candidate; with candidate_major(),
/// to the lower candidate, then to the earlier arm.
class CandidateObjective {
 public:
  virtual ~CandidateObjective() = default;
  virtual int arms() const = 0;
  /// An upper bound of arm a's scores (+infinity: none known). An arm whose bound is below the best
  /// score found so far is skipped.
  virtual double bound(int /*arm*/) const { return std::numeric_limits<double>::infinity(); }
  /// The order the arms are searched in, a permutation of 0..arms()-1: the most promising first
  /// makes the threshold rise early. The result does not depend on it.
  virtual std::vector<int> order() const;
  virtual bool candidate_major() const { return false; }
  /// Scores arm a at the candidates [start, start + len) into `out`.
  virtual void score(int arm, long start, long len, BlockScores& out) const = 0;
};

class CandidateSearch {
 public:
  /// U: d x N candidates in the unit cube; prior_values: N x P, the value of prior p at candidate
  /// i; known: N x P, whether prior p knows candidate i (empty: every prior knows every one). A
  /// prior only ever offers candidates it knows.
  CandidateSearch(Matrix U, Matrix prior_values, CandidateMask known = CandidateMask());

  long size() const { return static_cast<long>(U_.cols()); }
  const Matrix& points() const { return U_; }
  const Matrix& prior_values() const { return prior_values_; }
  const CandidateMask& known() const { return known_; }
  /// Whether the candidates lie on a tensor grid, whose tables then give the cross-covariances.
  bool on_grid() const { return grid_.has_value(); }

  /// The best (arm, candidate) of any objective; the result's candidate is -1 when it scored none.
  SearchResult maximize(const CandidateObjective& objective, int threads) const;

  /// gps[p] is the GP of prior p (all holding the same observations); `offered` (N x P, within
  /// known()) says which candidates each prior may propose now. The result's candidate is -1 when
  /// no prior of the choice offers any candidate.
  SearchResult maximize(const std::vector<const gp::GaussianProcess*>& gps, const acquisition::PriorChoice& choice,
                        const acquisition::AcquisitionSpec& acq, const CandidateMask& offered, int threads) const;
  /// The same with each prior's model a mixture of GPs (prior_model.hpp; EI only when a model has
  /// several components): the score of (p, i) is the choice's log weight + log sum_k w_k EI_k(i).
  SearchResult maximize(const std::vector<PriorModel>& models, const acquisition::PriorChoice& choice,
                        const acquisition::AcquisitionSpec& acq, const CandidateMask& offered, int threads) const;
  /// Model averaging (selection "average", EI only): the candidate maximising the EI averaged
  /// over the priors of the choice that know it, each weighted by exp(log weight), i.e. log of
  /// sum_p w_p EI_p(i) / sum_p w_p over the p knowing i; only candidates some prior offers compete,
  /// and the prior returned is the offering one with the largest w_p EI_p(i). No pruning: every
  /// known pair is scored. The result's score is that log average; its acquisition the prior's log EI.
  SearchResult maximize_average(const std::vector<const gp::GaussianProcess*>& gps,
                                const acquisition::PriorChoice& choice, const acquisition::AcquisitionSpec& acq,
                                const CandidateMask& offered, int threads) const;
  /// The same over mixtures: each prior's EI is its mixture's. With `policy_groups` (one per prior),
  /// the average is over the priors of one group at a time (priors that predict the same policy at a
  /// candidate, e.g. one map's gait as each situation predicts it): each (candidate, group) competes.
  /// With `normalize` false the score is log of the mean of w_p EI_p(i) itself, not divided by the
  /// mean weight: MLEI over the groups, a group being one prior whose predictive distribution is the
  /// mixture of its members' by their likelihoods, and its likelihood their mean.
  SearchResult maximize_average(const std::vector<PriorModel>& models, const acquisition::PriorChoice& choice,
                                const acquisition::AcquisitionSpec& acq, const CandidateMask& offered, int threads,
                                const std::vector<int>& policy_groups = {}, bool normalize = true) const;
  /// Prior combination (selection "combine", EI only): one GP `gp` made with_basis, with
  /// each candidate's prior mean (N), features (N x q) and extra variance (N, the imputations').
  /// A candidate competes if some prior offers it, and is run with the policy of the offering prior
  /// of largest `policy_rank` (P values; ties to the lower index), whose EI adds that prior's
  /// `policy_variance` to the model's variance. Ties go to the lowest candidate index.
  SearchResult maximize_combined(const gp::GaussianProcess& gp, const Vector& mean, const Matrix& features,
                                 const Vector& extra_variance, const Vector& policy_rank, const Vector& policy_variance,
                                 const acquisition::AcquisitionSpec& acq, const CandidateMask& offered,
                                 int threads) const;

 private:
  Matrix U_;
  Matrix Ut_;  // N x d: the candidates as rows, for the vectorised kernel
  Matrix prior_values_;
  CandidateMask known_;
  std::vector<double> prior_max_, prior_abs_max_;  // per prior, over the candidates it knows
  // The tensor grid the candidates lie on (a map's cell centres), if any: the squared exponential's
  // cross-covariances then come from per-grid tables, not one exponential per pair.
  std::optional<gp::TensorGrid> grid_;
};

}  // namespace mlei::search
