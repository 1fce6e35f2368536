#pragma once
// A grid archive for MAP-Elites: a grid of cells over a behavior descriptor space, each cell
// holding the best genome found for that behavior (its elite).
#include <cstddef>
#include <optional>
#include <vector>

#include "mlei/core/types.hpp"

namespace mlei::qd {

/// How a normalised descriptor value v in [0, 1] picks one of n bins along a dimension.
enum class Binning {
  /// bin = min(floor(v n), n - 1): cells are the intervals [k/n, (k+1)/n). The paper's body
  /// orientation descriptor ({0, 0.2, ..., 0.8} with 5 bins) is binned this way.
  Floor,
  /// bin = round(v (n - 1)): cells are centred on the grid points k/(n-1). The Sferes2 MAP-Elites
  /// of Intelligent Trial & Error (Nature 2015) bins this way: its duty-cycle map of 5 bins has
  /// one elite per point of {0, 0.25, ..., 1}^6.
  Round,
};

struct Elite {
  std::size_t cell = 0;
  Vector descriptor;
  double reward = 0;
  Vector genome;
};

struct GridShape {
  std::vector<int> bins;  ///< bins per dimension
  Vector lower, upper;    ///< descriptor range per dimension
  Binning binning = Binning::Floor;

  /// `dims` dimensions of `bins` bins each over [0, 1].
  static GridShape uniform(int dims, int bins, Binning binning = Binning::Floor);
  int dims() const { return static_cast<int>(bins.size()); }
  std::size_t cells() const;
  /// Throws InputError if the shape is empty, a dimension has fewer than 1 bin, or a range is bad.
  void validate() const;
};

enum class Insertion { New, Improved, Rejected };

class GridArchive {
 public:
  GridArchive(GridShape shape, int genome_size);

  const GridShape& shape() const { return shape_; }
  int dims() const { return shape_.dims(); }
  int genome_size() const { return genome_size_; }
  std::size_t cells() const { return cells_.size(); }
  std::size_t size() const { return occupied_; }
  bool empty() const { return occupied_ == 0; }
  double coverage() const { return static_cast<double>(occupied_) / static_cast<double>(cells()); }

  /// The cell of a descriptor. Values outside the range are clamped to the border cells.
  /// Throws InputError on a wrong dimension or a non-finite value.
  std::size_t cell_of(const Vector& descriptor) const;
  /// Per-dimension bin indices of a cell (row-major, the last dimension varies fastest).
  std::vector<int> bin_indices(std::size_t cell) const;
  std::size_t cell_from_bins(const std::vector<int>& bins) const;
  /// The descriptor at the centre of a cell (the grid point for Binning::Round).
  Vector cell_center(std::size_t cell) const;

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
  GridShape shape_;
  int genome_size_;
  std::vector<std::optional<Elite>> cells_;
  std::size_t occupied_ = 0;
};

}  // namespace mlei::qd
