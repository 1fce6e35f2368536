#include "mlei/qd/cvt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "mlei/core/error.hpp"
#include "mlei/core/parallel.hpp"
#include "mlei/core/random.hpp"

namespace mlei::qd {
namespace {

constexpr double kMaxSamples = 1e9;
// Samples per task of the parallel assignment.
constexpr std::size_t kChunk = 256;

// Uniform in [0, 1) from the top 53 bits of one draw: the same number from the same engine state
// with every standard library (std::uniform_real_distribution's algorithm is the library's).
double unit_draw(Rng& rng) { return static_cast<double>(rng.engine()() >> 11) * 0x1.0p-53; }

// Uniform in [0, n) by rejection, portable for the same reason.
std::size_t index_draw(Rng& rng, std::size_t n) {
  const std::uint64_t bucket = std::numeric_limits<std::uint64_t>::max() / n;
  for (;;) {
    const std::uint64_t r = rng.engine()() / bucket;
    if (r < n) return static_cast<std::size_t>(r);
  }
}

void check_box(const Vector& lower, const Vector& upper) {
  require(lower.size() >= 1, "CVT: the descriptor box has no dimension (lower, upper)");
  require(lower.size() == upper.size(), "CVT: the descriptor box has " + std::to_string(lower.size()) +
                                            " lower bounds and " + std::to_string(upper.size()) +
                                            " upper bounds (lower, upper)");
  for (Eigen::Index d = 0; d < lower.size(); ++d)
    require(std::isfinite(lower[d]) && std::isfinite(upper[d]) && lower[d] < upper[d],
            "CVT: the descriptor box is empty or not finite in dimension " + std::to_string(d) + " (lower, upper)");
}

// The index of the smallest value, the lowest one on ties. Four interleaved scans (indices i mod 4),
// each keeping its first minimum, then the smallest of the four, the lowest index on ties: the
// index of one scan, without its one chain of dependent comparisons.
std::size_t argmin(const std::vector<double>& v) {
  constexpr std::size_t kLanes = 4;
  std::size_t best[kLanes];
  double low[kLanes];
  const std::size_t n = v.size();
  const std::size_t lanes = std::min(kLanes, n);
  for (std::size_t l = 0; l < lanes; ++l) {
    best[l] = l;
    low[l] = v[l];
  }
  std::size_t i = lanes;
  for (; i + kLanes <= n; i += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l)
      if (v[i + l] < low[l]) {
        low[l] = v[i + l];
        best[l] = i + l;
      }
  for (std::size_t l = 0; i < n; ++i, ++l)
    if (v[i] < low[l]) {
      low[l] = v[i];
      best[l] = i;
    }
  std::size_t out = best[0];
  for (std::size_t l = 1; l < lanes; ++l)
    if (low[l] < v[out] || (low[l] == v[out] && best[l] < out)) out = best[l];
  return out;
}

// The nearest centroid of each sample, `ct` holding the centroids as rows (K x dims, so that a
// dimension of all centroids is contiguous). Each distance is the sum over dimensions in order
// 0..dims-1 of the squared differences; the loop over centroids has no reduction, so vectorising
// it changes no bit. Each sample's answer depends on nothing else, so neither does the split over
// threads.
void assign(const Matrix& samples, const Matrix& ct, int threads, std::vector<std::size_t>& out) {
  const Eigen::Index dims = samples.rows(), k = ct.rows();
  const std::size_t n = static_cast<std::size_t>(samples.cols());
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  parallel_for(chunks, threads, [&](std::size_t c) {
    std::vector<double> d2(static_cast<std::size_t>(k));
    const std::size_t end = std::min(n, (c + 1) * kChunk);
    for (std::size_t j = c * kChunk; j < end; ++j) {
      const double* x = samples.col(static_cast<Eigen::Index>(j)).data();
      std::fill(d2.begin(), d2.end(), 0.0);
      for (Eigen::Index d = 0; d < dims; ++d) {
        const double xd = x[d];
        const double* cd = ct.col(d).data();
        double* acc = d2.data();
        for (Eigen::Index i = 0; i < k; ++i) {
          const double diff = cd[i] - xd;
          acc[i] += diff * diff;
        }
      }
      out[j] = argmin(d2);
    }
  });
}

}  // namespace

void CvtOptions::validate(std::size_t centroids) const {
  require(static_cast<double>(samples) <= kMaxSamples,
          "CVT: CvtOptions::samples is " + std::to_string(samples) + ", more than 1e9");
  require(samples >= centroids, "CVT: CvtOptions::samples is " + std::to_string(samples) + ", fewer than the " +
                                    std::to_string(centroids) + " centroids asked for");
  require(max_iterations >= 1,
          "CVT: CvtOptions::max_iterations must be at least 1, got " + std::to_string(max_iterations));
  require(std::isfinite(tolerance) && tolerance >= 0,
          "CVT: CvtOptions::tolerance must be finite and non-negative, got " + std::to_string(tolerance));
  require(threads >= 0, "CVT: CvtOptions::threads must be 0 (all cores) or positive, got " + std::to_string(threads));
}

Matrix cvt_samples(int dims, const CvtOptions& options, std::uint64_t seed) {
  require(dims >= 1, "CVT: the descriptor box has no dimension (dims " + std::to_string(dims) + ")");
  require(static_cast<double>(options.samples) <= kMaxSamples,
          "CVT: CvtOptions::samples is " + std::to_string(options.samples) + ", more than 1e9");
  Rng rng(seed, {stream_tag("cvt"), stream_tag("samples")});
  Matrix samples(dims, static_cast<Eigen::Index>(options.samples));
  for (Eigen::Index j = 0; j < samples.cols(); ++j)
    for (Eigen::Index d = 0; d < dims; ++d) samples(d, j) = unit_draw(rng);
  return samples;
}

Matrix cvt_centroids(std::size_t k, const Vector& lower, const Vector& upper, const CvtOptions& options,
                     std::uint64_t seed, CvtSummary* summary) {
  require(k >= 1, "CVT: needs at least 1 centroid (k is 0)");
  require(static_cast<double>(k) <= kMaxSamples, "CVT: more than 1e9 centroids (k)");
  check_box(lower, upper);
  options.validate(k);
  const int dims = static_cast<int>(lower.size());
  const Matrix samples = cvt_samples(dims, options, seed);  // in the unit cube
  const std::size_t n = options.samples;
  const Eigen::Index kk = static_cast<Eigen::Index>(k);

  // k distinct samples chosen by the seed (a partial Fisher-Yates shuffle of the sample indices).
  Matrix ct(kk, dims);  // centroids as rows
  {
    Rng rng(seed, {stream_tag("cvt"), stream_tag("init")});
    std::vector<std::size_t> index(n);
    std::iota(index.begin(), index.end(), std::size_t{0});
    for (std::size_t i = 0; i < k; ++i) {
      std::swap(index[i], index[i + index_draw(rng, n - i)]);
      ct.row(static_cast<Eigen::Index>(i)) = samples.col(static_cast<Eigen::Index>(index[i])).transpose();
    }
  }

  CvtSummary s;
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> assignment(n, kNone), next(n);
  Matrix sums(kk, dims);
  std::vector<std::size_t> counts(k);
  for (int it = 0; it < options.max_iterations; ++it) {
    assign(samples, ct, options.threads, next);
    if (next == assignment) {  // the centroids are already the means of this assignment
      s.converged = true;
      s.last_shift = 0;
      break;
    }
    assignment.swap(next);
    // Sums in sample order, whatever the thread count.
    sums.setZero();
    std::fill(counts.begin(), counts.end(), std::size_t{0});
    for (std::size_t j = 0; j < n; ++j) {
      const Eigen::Index c = static_cast<Eigen::Index>(assignment[j]);
      for (Eigen::Index d = 0; d < dims; ++d) sums(c, d) += samples(d, static_cast<Eigen::Index>(j));
      ++counts[assignment[j]];
    }
    double shift2 = 0;
    s.empty_clusters = 0;
    for (Eigen::Index c = 0; c < kk; ++c) {
      const std::size_t m = counts[static_cast<std::size_t>(c)];
      if (m == 0) {
        ++s.empty_clusters;
        continue;
      }
      double move2 = 0;
      for (Eigen::Index d = 0; d < dims; ++d) {
        const double mean = sums(c, d) / static_cast<double>(m);
        const double diff = mean - ct(c, d);
        move2 += diff * diff;
        ct(c, d) = mean;
      }
      shift2 = std::max(shift2, move2);
    }
    s.iterations = it + 1;
    s.last_shift = std::sqrt(shift2);
    if (s.last_shift <= options.tolerance) {
      s.converged = true;
      break;
    }
  }
  if (summary) *summary = s;

  // Back to descriptor units; the clamp keeps a centroid of the last cell row inside the box when
  // lower + u (upper - lower) rounds past upper.
  Matrix out(dims, kk);
  for (Eigen::Index c = 0; c < kk; ++c)
    for (Eigen::Index d = 0; d < dims; ++d)
      out(d, c) = std::clamp(lower[d] + ct(c, d) * (upper[d] - lower[d]), lower[d], upper[d]);
  return out;
}

}  // namespace mlei::qd
