#pragma once
// The cross-covariance of points on a tensor grid (every coordinate one of a few values per
// dimension, as the cell centres of a map are) with a GP's observations, for the squared
// exponential, whose correlation is a product over the dimensions:
//   k(u, x) = sf^2 prod_d exp(-(u_d - x_d)^2 / (2 l_d^2)).
// The dimensions are split into an outer and an inner group (the grid's leading and trailing
// dimensions). Each group's factor takes one value per combination of its dimensions' grid values
// and observation, so two small tables (for the 5^6 hexapod grid, 125 rows each) replace an
// exponential per (point, observation) by one multiplication. Points in row-major grid order share
// their outer combination over runs of consecutive points whose inner combinations are
// consecutive; a run is one vector product.
//
// The result differs from Kernel::cross_rows in the last bits (a product of exponentials rather
// than the exponential of a sum); correlations below 1e-95 are exactly 0 in both, and no table
// entry or product is ever a subnormal number (kernel.cpp says why that matters).
#include <optional>
#include <vector>

#include "mlei/core/types.hpp"
#include "mlei/gp/kernel.hpp"

namespace mlei::gp {

class TensorGrid {
 public:
  /// The grid the rows of Pt (m x d) lie on: the distinct values of each coordinate. None when
  /// the grid is too fine for small tables (a group of more than 4096 combinations) or when
  /// runs of consecutive points average fewer than `min_mean_run` points (the tables then save
  /// little over the direct kernel).
  static std::optional<TensorGrid> of_rows(const Eigen::Ref<const Matrix>& Pt, double min_mean_run = 8.0);

  int dim() const { return static_cast<int>(axes_.size()); }
  long size() const { return static_cast<long>(outer_.size()); }
  /// The distinct values of coordinate d, increasing.
  const Eigen::ArrayXd& axis(int d) const { return axes_[static_cast<std::size_t>(d)]; }
  /// Dimensions [0, split) are the outer group, [split, dim) the inner one.
  int split() const { return split_; }
  /// Per point, the index of its combination of outer (inner) grid values, row-major.
  const Eigen::ArrayXi& outer() const { return outer_; }
  const Eigen::ArrayXi& inner() const { return inner_; }
  int outer_combinations() const { return outer_count_; }
  int inner_combinations() const { return inner_count_; }

 private:
  std::vector<Eigen::ArrayXd> axes_;
  int split_ = 0;
  int outer_count_ = 1, inner_count_ = 1;
  Eigen::ArrayXi outer_, inner_;
};

class GridCrossCovariance {
 public:
  /// The tables of the correlations of every outer and inner combination of `grid` with the
  /// columns of X (d x n) under `kernel`. Keeps a reference to `grid`, which must outlive it.
  /// Throws InputError unless the kernel is the squared exponential of the grid's dimension.
  GridCrossCovariance(const TensorGrid& grid, const Kernel& kernel, const Matrix& X);

  /// Rows [start, start + len) of the cross-covariance of the grid's points with X (len x n):
  /// what Kernel::cross_rows gives for those points, to the last bits.
  void rows(long start, long len, Matrix& out) const;

 private:
  const TensorGrid* grid_;
  double signal_variance_;
  Matrix outer_table_;  // outer combinations x n
  Matrix inner_table_;  // inner combinations x n
};

}  // namespace mlei::gp
