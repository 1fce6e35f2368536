#pragma once
// The centroids of a centroidal Voronoi tessellation (CVT) of a box of descriptor space, the cells
// of CVT-MAP-Elites (Vassiliades et al. 2018): k-means (Lloyd's algorithm) on uniform random
// samples of the box, as pymap_elites' cvt() (sklearn KMeans on 25 000 samples) and pyribs'
// CVTArchive (k-means on 100 000 samples) make them. The result goes to CellLayout::cvt.
//
// Determinism: the samples and the initial centroids come from streams derived from the seed, the
// raw 64-bit draws are turned into numbers by explicit bit arithmetic (not by the standard
// library's distributions, whose algorithms differ between libraries), distances are plain
// per-dimension sums in a fixed order and the means are sums in sample order. The centroids for a
// seed are therefore the same on every machine and for every thread count.
#include <cstddef>
#include <cstdint>

#include "mlei/core/types.hpp"

namespace mlei::qd {

struct CvtOptions {
  /// Uniform random samples of the box clustered by k-means; at least the number of centroids.
  /// pymap_elites' default (pyribs uses 100 000).
  std::size_t samples = 25000;
  /// Lloyd iterations (assignment + update) at most.
  int max_iterations = 100;
  /// Stops once no centroid moved by more than this in an iteration (Euclidean distance in the
  /// range-normalised box, whose sides are 1). 0: only when the assignment stops changing.
  double tolerance = 1e-4;
  /// Threads of the assignment step (0 = all cores). The result does not depend on it.
  int threads = 0;

  /// Throws InputError naming the field: fewer samples than `centroids`, more than 1e9 samples,
  /// max_iterations < 1, a negative or non-finite tolerance, threads < 0.
  void validate(std::size_t centroids) const;
  bool operator==(const CvtOptions&) const = default;
};

/// How the k-means went.
struct CvtSummary {
  int iterations = 0;              ///< update steps done
  bool converged = false;          ///< stopped by the tolerance or a stable assignment, not max_iterations
  double last_shift = 0;           ///< the largest centroid move of the last update (range-normalised)
  std::size_t empty_clusters = 0;  ///< clusters without a sample at the last update (they kept their centroid)
};

/// `k` centroids of the box [lower, upper] by Lloyd's algorithm on `options.samples` uniform samples
/// drawn from `seed`: the initial centroids are k distinct samples chosen by the seed, each step
/// assigns every sample to its nearest centroid (range-normalised Euclidean distance, ties to the
/// lower index) and moves each centroid to the mean of its samples (a centroid without samples
/// stays where it is). Returns the dims x k centroids in descriptor units, inside the box, ready
/// for CellLayout::cvt(centroids, lower, upper). Throws InputError for k < 1, a box without
/// dimensions, of mismatched sizes, empty or not finite in a dimension, or bad options.
Matrix cvt_centroids(std::size_t k, const Vector& lower, const Vector& upper, const CvtOptions& options,
                     std::uint64_t seed, CvtSummary* summary = nullptr);

/// The samples cvt_centroids clusters for `seed`: dims x options.samples points of the unit cube
/// [0, 1)^dims (scale them to the box to compare with its centroids). Throws InputError for
/// dims < 1 or more than 1e9 samples.
Matrix cvt_samples(int dims, const CvtOptions& options, std::uint64_t seed);

}  // namespace mlei::qd
