#pragma once
// The cells of a box of descriptor space: which cell a descriptor falls in, and the centre of each
// cell. Shared by the behavior-performance map priors and the MAP-Elites archive. The cells are a
// regular grid (bins per dimension), or the Voronoi cells of a set of centroids (CVT-MAP-Elites,
// Vassiliades et al. 2018): the cell of a descriptor is then its nearest centroid.
#include <cstddef>
#include <string>
#include <vector>

#include "mlei/core/types.hpp"

namespace mlei {

/// How a normalised descriptor value v in [0, 1] picks one of n bins along a dimension.
enum class Binning {
  /// bin = min(floor(v n), n - 1): cells are the intervals [k/n, (k+1)/n). The paper's body
  /// orientation descriptor ({0, 0.2, ..., 0.8} with 5 bins) is binned this way.
  kFloor,
  /// bin = round(v (n - 1)): cells are centred on the grid points k/(n-1). The Sferes2 MAP-Elites
  /// of Intelligent Trial & Error (Nature 2015) bins this way: its duty-cycle map of 5 bins has
  /// one elite per point of {0, 0.25, ..., 1}^6.
  kRound,
};

/// "floor" / "round", and back (throws InputError on anything else, naming `what`).
std::string to_string(Binning binning);
Binning parse_binning(const std::string& name, const std::string& what = "binning");

struct CellLayout {
  std::vector<int> bins;  ///< bins per dimension (a regular grid; empty for a CVT)
  Vector lower, upper;    ///< descriptor range per dimension
  Binning binning = Binning::kFloor;
  /// A CVT: dims x K centroids in descriptor units, one column per cell. The nearest one (Euclidean
  /// distance in the range-normalised space, ties to the lower index) is a descriptor's cell; bins
  /// and binning are unused.
  Matrix centroids;

  /// `dims` dimensions of `bins` bins each over [0, 1].
  static CellLayout uniform(int dims, int bins, Binning binning = Binning::kFloor);
  /// The Voronoi cells of `centroids` (dims x K) over [lower, upper].
  static CellLayout cvt(Matrix centroids, Vector lower, Vector upper);
  bool is_cvt() const { return centroids.size() > 0; }
  int dims() const { return is_cvt() ? static_cast<int>(centroids.rows()) : static_cast<int>(bins.size()); }
  std::size_t cells() const;
  /// Throws InputError if the shape is empty, a dimension has fewer than 1 bin, a range is bad, or
  /// a centroid is outside the range or not finite.
  void validate() const;

  /// The cell of a descriptor (grid: row-major, the last dimension varies fastest). Values outside
  /// the range are clamped to it. Throws InputError on a wrong dimension or a NaN.
  std::size_t cell_of(const Vector& descriptor) const;
  /// Per-dimension bin indices of a cell. Throws InputError for a CVT, which has no bins.
  std::vector<int> bin_indices(std::size_t cell) const;
  std::size_t cell_from_bins(const std::vector<int>& bins) const;
  /// The descriptor at the centre of a cell (the grid point for Binning::kRound; the centroid of a CVT).
  Vector cell_center(std::size_t cell) const;
  /// All cell centres as the columns of a dims x cells matrix.
  Matrix cell_centers() const;
  /// Where a cell is, in units of one cell: its bin indices on a grid; on a CVT of K cells, its
  /// range-normalised centroid times K^(1/dims), the side of a cell of a regular grid of K cells.
  /// Distances between cells (MapPrior's empty-cell rule) use these.
  Vector cell_coordinates(std::size_t cell) const;

  bool operator==(const CellLayout& o) const;

 private:
  std::size_t nearest_centroid(const Vector& descriptor) const;
};

}  // namespace mlei
