#pragma once
// A regular grid over a box of descriptor space: which cell a descriptor falls in, and the
// centre of each cell. Shared by the behavior-performance map priors and the MAP-Elites archive.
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

struct GridShape {
  std::vector<int> bins;  ///< bins per dimension
  Vector lower, upper;    ///< descriptor range per dimension
  Binning binning = Binning::kFloor;

  /// `dims` dimensions of `bins` bins each over [0, 1].
  static GridShape uniform(int dims, int bins, Binning binning = Binning::kFloor);
  int dims() const { return static_cast<int>(bins.size()); }
  std::size_t cells() const;
  /// Throws InputError if the shape is empty, a dimension has fewer than 1 bin, or a range is bad.
  void validate() const;

  /// The cell of a descriptor (row-major, the last dimension varies fastest). Values outside the
  /// range are clamped to the border cells. Throws InputError on a wrong dimension or a NaN.
  std::size_t cell_of(const Vector& descriptor) const;
  /// Per-dimension bin indices of a cell.
  std::vector<int> bin_indices(std::size_t cell) const;
  std::size_t cell_from_bins(const std::vector<int>& bins) const;
  /// The descriptor at the centre of a cell (the grid point for Binning::kRound).
  Vector cell_center(std::size_t cell) const;
  /// All cell centres as the columns of a dims x cells matrix.
  Matrix cell_centers() const;

  bool operator==(const GridShape& o) const {
    return bins == o.bins && binning == o.binning && lower == o.lower && upper == o.upper;
  }
};

}  // namespace mlei
