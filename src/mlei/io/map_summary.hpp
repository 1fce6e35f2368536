#pragma once
// What `mlei map info` reports about a map: size, coverage, the best elite, reward quantiles.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mlei/qd/grid_archive.hpp"

namespace mlei::io {

struct MapSummary {
  std::size_t cells = 0, filled = 0;
  double coverage = 0;
  int dims = 0, genome_size = 0;
  std::vector<int> bins;  ///< empty for a CVT
  qd::Binning binning = qd::Binning::kFloor;
  bool cvt = false;  ///< the cells are centroids (CellLayout::is_cvt)
  /// Set when the map has at least one elite.
  std::optional<double> best_reward;
  std::size_t best_cell = 0;
  std::vector<int> best_bins;  ///< grid only
  Vector best_center;           ///< the best cell's centre (its centroid on a CVT)
  /// Reward quantiles 0, 25, 50, 75, 100 % (linear interpolation between order statistics, as
  /// numpy's default); set when the map has at least one elite.
  std::optional<std::array<double, 5>> reward_quantiles;
};

MapSummary summarize(const qd::GridArchive& archive);

/// The q-quantile (q in [0, 1]) of sorted values, interpolating linearly between order statistics
/// (Hyndman & Fan type 7). Throws InputError on an empty input or q outside [0, 1].
double quantile_sorted(const std::vector<double>& sorted, double q);

}  // namespace mlei::io
