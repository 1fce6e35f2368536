#pragma once
// A behavior-performance map as a prior: the reward stored in the map for the cell of x
// (Intelligent Trial & Error; the paper's hexapod priors).
//
// A map fills only some of its cells. Where it does not, the prior is not known: a candidate
// search never offers that cell for this map, and the value the likelihood needs there (the cell
// was run with another map's gait) comes from the map's empty-cell rule:
//   - Nearest (the default): the mean of the filled cells nearest to it (Euclidean distance in
//     cells: in bin indices on a grid, CellLayout::cell_coordinates on a CVT), with the variance k s^2 (1 - exp(-d^2)), where d is that
//     distance and s^2 the variance of the map's rewards: with k = 1, what a GP over the map with
//     unit length scale (one cell) knows at distance d from one filled cell. One cell away that is
//     63 % of s^2, so an imputed value counts for less, and a sparse map does not look likely for
//     it; k = 0 trusts the nearest cells fully;
//   - Constant: a fixed value with no variance (the old behaviour; a 0 made sparse maps look
//     likely wherever rewards are small).
#include <cmath>
#include <string>
#include <vector>

#include "mlei/core/cell_layout.hpp"
#include "mlei/prior/prior.hpp"

namespace mlei::prior {

/// The empty-cell rule of a map prior (see above).
struct EmptyCells {
  enum class Rule { kNearest, kConstant };
  Rule rule = Rule::kNearest;
  double variance_scale = 1.0;  ///< k of kNearest
  double value = 0;             ///< the value of kConstant
  static EmptyCells nearest(double variance_scale = 1.0) { return {Rule::kNearest, variance_scale, 0.0}; }
  static EmptyCells constant(double value) { return {Rule::kConstant, 0.0, value}; }
};

class MapPrior final : public Prior {
 public:
  /// `values` holds one reward per cell of `grid` (row-major, see CellLayout::cell_of); a NaN marks
  /// an empty cell, answered by `empty`. Throws InputError on a size mismatch, an infinite value,
  /// a map with no filled cell, or a non-finite or negative rule parameter.
  MapPrior(std::string name, CellLayout grid, Vector values, EmptyCells empty = EmptyCells::nearest());

  double operator()(const Vector& x) const override { return value_at(x).value; }
  PriorValue value_at(const Vector& x) const override;
  bool knows(const Vector& x) const override {
    return !std::isnan(values_[static_cast<Eigen::Index>(grid_.cell_of(x))]);
  }
  std::string name() const override { return name_; }

  const CellLayout& grid() const { return grid_; }
  /// Raw per-cell values (NaN = empty).
  const Vector& values() const { return values_; }
  /// The prediction at a cell (filled, or by the empty-cell rule).
  PriorValue cell_value(std::size_t cell) const;
  /// The variance of the filled cells' values (s^2 of the Nearest rule).
  double reward_variance() const { return reward_variance_; }

 private:
  void check();
  PriorValue nearest(std::size_t cell) const;

  std::string name_;
  CellLayout grid_;
  Vector values_;
  EmptyCells empty_;
  double reward_variance_ = 0;
  std::vector<std::size_t> filled_;  // the filled cells, increasing
  Matrix filled_coordinates_;        // theirs (CellLayout::cell_coordinates), one column per cell
};

}  // namespace mlei::prior
