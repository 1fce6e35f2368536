#pragma once
// The CMA-ES under CMA-ME and CMA-MAE: a (mu/mu_w, lambda) evolution strategy with cumulative
// step-size adaptation and rank-one plus rank-mu covariance updates, with the default parameters
// of Hansen's tutorial ("The CMA Evolution Strategy: A Tutorial", 2016). The number of parents
// may change from one generation to the next (CMA-ME's parents are the offspring that entered
// the archive), so the weights and learning rates are those of each generation's parents.
// Samples stay inside [0, 1]^n: one that leaves is drawn again, up to kMaxResamples times, then
// clipped.
//
// The separable variant (sep-CMA-ES, Ros & Hansen, PPSN 2008) keeps a diagonal C with the larger
// learning rates of pycma: O(n) per sample instead of O(n^2), and no eigendecomposition.
// Full C is decomposed every 0.5 lambda / ((c1 + cmu) n) evaluations, pyribs' lazy gap, so that
// both libraries decompose equally often (Hansen's tutorial suggests a fifth of that gap; in 100-D
// that is a decomposition every generation, and its effect on the maps was not measured).
#include <cstdint>
#include <vector>

#include "mlei/core/random.hpp"
#include "mlei/core/types.hpp"

namespace mlei::qd {

class CmaEs {
 public:
  static constexpr int kMaxResamples = 100;

  CmaEs(int dims, double sigma0, Vector mean, bool separable = false);

  /// `lambda` samples, one per column.
  Matrix ask(std::size_t lambda, Rng& rng) const;
  /// One generation: `parents` are the chosen offspring, best first (one per column), out of
  /// `lambda` asked. Does nothing without parents.
  void tell(const Matrix& parents, std::size_t lambda);
  /// Whether the distribution has collapsed: a condition number of C above 1e14 or a largest
  /// axis sigma * sqrt(max eig C) below 1e-11.
  bool converged() const;
  /// Starts again from `mean` with step `sigma0` and C = I.
  void reset(Vector mean, double sigma0);

  int dims() const { return n_; }
  const Vector& mean() const { return mean_; }
  double sigma() const { return sigma_; }
  /// The covariance matrix C (diagonal for the separable variant).
  Matrix covariance() const;
  bool separable() const { return separable_; }
  std::uint64_t generation() const { return generation_; }

  /// Everything that carries over (mean, step, paths, C and its last eigendecomposition,
  /// counters), and back; restore throws InputError on a state of the wrong size or a
  /// non-finite value.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  void decompose();
  int n_;
  bool separable_;
  Vector mean_;
  double sigma_;
  Matrix C_, B_;  ///< full: C = B diag(D^2) B^T at the last decomposition; separable: unused
  Vector D_;      ///< full: the root eigenvalues of C at the last decomposition; separable: sqrt(diag C)
  Vector pc_, ps_;
  std::uint64_t generation_ = 0;
  std::uint64_t evaluations_ = 0;          ///< offspring told since the start or last reset
  std::uint64_t decomposed_at_ = 0;        ///< evaluations_ at the last decomposition
};

}  // namespace mlei::qd
