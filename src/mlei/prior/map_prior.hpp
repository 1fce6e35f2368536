#pragma once
// A behavior-performance map as a prior: the reward stored in the map for the cell of x
// (Intelligent Trial & Error; the paper's hexapod priors).
#include <string>

#include "mlei/core/grid.hpp"
#include "mlei/prior/prior.hpp"

namespace mlei::prior {

class MapPrior final : public Prior {
 public:
  /// `values` holds one reward per cell of `grid` (row-major, see GridShape::cell_of); a NaN
  /// marks an empty cell, whose prediction is `empty_value`. Throws InputError on a size mismatch
  /// or a non-finite empty_value.
  MapPrior(std::string name, GridShape grid, Vector values, double empty_value);

  double operator()(const Vector& x) const override;
  std::string name() const override { return name_; }

  const GridShape& grid() const { return grid_; }
  /// Raw per-cell values (NaN = empty).
  const Vector& values() const { return values_; }
  double empty_value() const { return empty_value_; }

 private:
  std::string name_;
  GridShape grid_;
  Vector values_;
  double empty_value_;
};

}  // namespace mlei::prior
