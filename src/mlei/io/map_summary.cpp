#include "mlei/io/map_summary.hpp"

#include <algorithm>
#include <cmath>

#include "mlei/core/error.hpp"

namespace mlei::io {

double quantile_sorted(const std::vector<double>& sorted, double q) {
  require(!sorted.empty(), "quantile: no values");
  require(q >= 0.0 && q <= 1.0, "quantile: q must be in [0, 1]");
  double pos = q * static_cast<double>(sorted.size() - 1);
  auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  double f = pos - static_cast<double>(i);
  return sorted[i] + f * (sorted[i + 1] - sorted[i]);
}

MapSummary summarize(const qd::GridArchive& archive) {
  MapSummary s;
  s.cells = archive.cells();
  s.filled = archive.size();
  s.coverage = archive.coverage();
  s.dims = archive.dims();
  s.genome_size = archive.genome_size();
  s.bins = archive.shape().bins;
  s.binning = archive.shape().binning;
  s.cvt = archive.shape().is_cvt();
  if (const qd::Elite* best = archive.best()) {
    s.best_reward = best->reward;
    s.best_cell = best->cell;
    if (!s.cvt) s.best_bins = archive.bin_indices(best->cell);
    s.best_center = archive.cell_center(best->cell);
    std::vector<double> rewards;
    rewards.reserve(archive.size());
    for (const qd::Elite* e : archive.elites()) rewards.push_back(e->reward);
    std::sort(rewards.begin(), rewards.end());
    s.reward_quantiles = std::array<double, 5>{};
    for (int k = 0; k < 5; ++k) (*s.reward_quantiles)[k] = quantile_sorted(rewards, k / 4.0);
  }
  return s;
}

}  // namespace mlei::io
