#pragma once
// A grid archive for MAP-Elites: a grid of cells over a behavior descriptor space, each cell
// holding the best genome found for that behavior (its elite).
#include <cstddef>
#include <optional>
#include <vector>

#include "mlei/core/cell_layout.hpp"
#include "mlei/core/types.hpp"

namespace mlei::qd {

// The grid geometry lives in core (the map priors use it too).
using mlei::Binning;
using mlei::CellLayout;

struct Elite {
  std::size_t cell = 0;
  Vector descriptor;
  double reward = 0;
  Vector genome;
};

enum class Insertion { kNew, kImproved, kRejected };

class GridArchive {
 public:
  GridArchive(CellLayout shape, int genome_size);

  const CellLayout& shape() const { return shape_; }
  int dims() const { return shape_.dims(); }
  int genome_size() const { return genome_size_; }
  std::size_t cells() const { return cells_.size(); }
  std::size_t size() const { return occupied_; }
  bool empty() const { return occupied_ == 0; }
  double coverage() const { return static_cast<double>(occupied_) / static_cast<double>(cells()); }

  /// The cell of a descriptor. Values outside the range are clamped to the border cells.
  /// Throws InputError on a wrong dimension or a non-finite value.
  std::size_t cell_of(const Vector& descriptor) const { return shape_.cell_of(descriptor); }
  /// Per-dimension bin indices of a cell (row-major, the last dimension varies fastest).
  std::vector<int> bin_indices(std::size_t cell) const { return shape_.bin_indices(cell); }
  std::size_t cell_from_bins(const std::vector<int>& bins) const { return shape_.cell_from_bins(bins); }
  /// The descriptor at the centre of a cell (the grid point for Binning::kRound).
  Vector cell_center(std::size_t cell) const { return shape_.cell_center(cell); }

  /// Keeps the genome if its cell is empty or it beats the cell's elite (strictly higher reward).
  /// Throws InputError on a wrong genome size or a non-finite reward.
  Insertion insert(const Vector& descriptor, double reward, const Vector& genome);

  /// The elite of a cell, or nullptr if the cell is empty.
  const Elite* at(std::size_t cell) const;
  /// The elite whose cell centre is nearest (Euclidean, in normalised descriptor space) to the
  /// descriptor; ties go to the lower cell index. nullptr if the archive is empty.
  const Elite* nearest(const Vector& descriptor) const;
  /// The occupied elites in increasing cell order.
  std::vector<const Elite*> elites() const;
  /// The elite with the highest reward (lowest cell on ties); nullptr if empty.
  const Elite* best() const;
  /// Sum over occupied cells of (reward - offset): the QD-score, with `offset` a lower bound of the
  /// reward so that every term is positive.
  double qd_score(double offset) const;

  bool operator==(const GridArchive& other) const;

 private:
  CellLayout shape_;
  int genome_size_;
  std::vector<std::optional<Elite>> cells_;
  std::size_t occupied_ = 0;
};

}  // namespace mlei::qd
