#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mlei/core/error.hpp"
#include "mlei/core/cell_layout.hpp"
#include "mlei/core/random.hpp"
#include "mlei/gp/gaussian_process.hpp"
#include "mlei/gp/grid_cross_covariance.hpp"

using namespace mlei;
using namespace mlei::gp;

namespace {

Kernel se_kernel(int dim, double log_length, double log_sf) {
  Kernel k(KernelType::kSquaredExponentialArd, dim);
  Vector p = Vector::Constant(dim + 1, log_length);
  for (int d = 0; d < dim; ++d) p[d] += 0.15 * d;  // a different length scale per dimension
  p[dim] = log_sf;
  k.set_log_params(p);
  return k;
}

// Observations at some of the points and off the grid.
Matrix observations(const Matrix& Pt, int on_grid, int off_grid, std::uint64_t seed) {
  Rng rng(seed);
  Matrix X(Pt.cols(), on_grid + off_grid);
  for (int o = 0; o < on_grid; ++o) X.col(o) = Pt.row(static_cast<Eigen::Index>(rng.index(Pt.rows()))).transpose();
  for (int o = on_grid; o < on_grid + off_grid; ++o)
    X.col(o) = rng.uniform(Vector::Zero(Pt.cols()), Vector::Ones(Pt.cols()));
  return X;
}

// The tables against the kernel's own cross-covariance, block by block; no value subnormal.
void expect_equal_to_kernel(const TensorGrid& grid, const Matrix& Pt, const Kernel& kernel, const Matrix& X) {
  const GridCrossCovariance tables(grid, kernel, X);
  const long block = 300;
  for (long start = 0; start < Pt.rows(); start += block) {
    const long len = std::min(block, static_cast<long>(Pt.rows()) - start);
    Matrix exact, fast;
    kernel.cross_rows(Pt.middleRows(start, len), X, exact);
    tables.rows(start, len, fast);
    ASSERT_EQ(fast.rows(), len);
    ASSERT_EQ(fast.cols(), X.cols());
    for (Eigen::Index i = 0; i < fast.size(); ++i) {
      ASSERT_NEAR(fast(i), exact(i), 1e-13 * kernel.signal_variance()) << "element " << i << " of block " << start;
      ASSERT_NE(std::fpclassify(fast(i)), FP_SUBNORMAL);
      if (exact(i) > 1e-80 * kernel.signal_variance()) {
        ASSERT_NEAR(fast(i) / exact(i), 1.0, 1e-13);
      }
    }
  }
}

}  // namespace

TEST(TensorGrid, FindsTheCellCentresOfAMap) {
  const Matrix Pt = CellLayout::uniform(6, 5).cell_centers().transpose();
  const auto grid = TensorGrid::of_rows(Pt);
  ASSERT_TRUE(grid.has_value());
  EXPECT_EQ(grid->dim(), 6);
  EXPECT_EQ(grid->size(), 15625);
  EXPECT_EQ(grid->split(), 3);
  EXPECT_EQ(grid->outer_combinations(), 125);
  EXPECT_EQ(grid->inner_combinations(), 125);
  for (int d = 0; d < 6; ++d) {
    ASSERT_EQ(grid->axis(d).size(), 5);
    EXPECT_TRUE(std::is_sorted(grid->axis(d).begin(), grid->axis(d).end()));
  }
  // Row-major: cell 7 = bins (0, 0, 0, 0, 1, 2).
  EXPECT_EQ(grid->outer()[7], 0);
  EXPECT_EQ(grid->inner()[7], 7);
  EXPECT_EQ(grid->outer()[15624], 124);
}

TEST(TensorGrid, ScatteredPointsAreNoGrid) {
  Rng rng(3);
  Matrix Pt(400, 3);
  for (Eigen::Index i = 0; i < Pt.size(); ++i) Pt(i) = rng.uniform();
  EXPECT_FALSE(TensorGrid::of_rows(Pt).has_value());  // 400 values per dimension: no small tables
  EXPECT_FALSE(TensorGrid::of_rows(Pt.leftCols(2)).has_value());  // small tables but runs of 1 point
  EXPECT_TRUE(TensorGrid::of_rows(Pt.leftCols(2), 1.0).has_value());
  Matrix bad = Pt;
  bad(5, 1) = NAN;
  EXPECT_FALSE(TensorGrid::of_rows(bad, 1.0).has_value());
  EXPECT_FALSE(TensorGrid::of_rows(Matrix(0, 3)).has_value());
}

TEST(GridCrossCovariance, EqualsTheKernelOnAMap) {
  const Matrix Pt = CellLayout::uniform(5, 4).cell_centers().transpose();
  const auto grid = TensorGrid::of_rows(Pt);
  ASSERT_TRUE(grid.has_value());
  const Matrix X = observations(Pt, 6, 5, 11);
  // Length scales from long (nothing negligible) to short (most correlations exactly 0).
  for (double log_length : {0.5, -1.0, -2.5, -4.0})
    for (double log_sf : {0.0, 1.3}) {
      SCOPED_TRACE(log_length);
      expect_equal_to_kernel(*grid, Pt, se_kernel(5, log_length, log_sf), X);
    }
}

TEST(GridCrossCovariance, EqualsTheKernelOnScatteredCellsInAnyOrder) {
  Matrix all = CellLayout::uniform(3, 7, Binning::kRound).cell_centers().transpose();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(all.rows()));
  std::iota(order.begin(), order.end(), 0);
  Rng rng(8);
  std::shuffle(order.begin(), order.end(), rng.engine());
  order.resize(150);
  Matrix Pt(150, 3);
  for (Eigen::Index i = 0; i < 150; ++i) Pt.row(i) = all.row(order[static_cast<std::size_t>(i)]);
  const auto grid = TensorGrid::of_rows(Pt, 1.0);
  ASSERT_TRUE(grid.has_value());
  expect_equal_to_kernel(*grid, Pt, se_kernel(3, -1.2, 0.4), observations(Pt, 3, 4, 2));
  expect_equal_to_kernel(*grid, Pt, se_kernel(3, -1.2, 0.4), Matrix(3, 0));  // no observation
}

TEST(GridCrossCovariance, RejectsWhatItCannotCompute) {
  const Matrix Pt = CellLayout::uniform(2, 4).cell_centers().transpose();
  const auto grid = TensorGrid::of_rows(Pt, 1.0);
  ASSERT_TRUE(grid.has_value());
  const Matrix X = Matrix::Constant(2, 3, 0.3);
  EXPECT_THROW(GridCrossCovariance(*grid, Kernel(KernelType::kMatern52Ard, 2), X), InputError);
  EXPECT_THROW(GridCrossCovariance(*grid, se_kernel(3, 0, 0), Matrix::Constant(3, 3, 0.3)), InputError);
  EXPECT_THROW(GridCrossCovariance(*grid, se_kernel(2, 0, 0), Matrix::Constant(3, 3, 0.3)), InputError);
  const GridCrossCovariance tables(*grid, se_kernel(2, 0, 0), X);
  Matrix out;
  EXPECT_THROW(tables.rows(10, 7, out), InputError);
  EXPECT_THROW(tables.rows(-1, 2, out), InputError);
}

// The GP's posterior from a given cross-covariance is the one it computes itself, the prior
// scaling's basis included.
TEST(GaussianProcess, PredictionFromAGivenCrossCovarianceEqualsItsOwn) {
  const Matrix Pt = CellLayout::uniform(3, 6).cell_centers().transpose();
  const Kernel k = se_kernel(3, -1.0, 0.2);
  GaussianProcess gp(k, 1e-4, PriorScaling{0.3, 0.2}, 0.05);
  const Matrix X = observations(Pt, 5, 2, 4);
  for (Eigen::Index o = 0; o < X.cols(); ++o) gp.add(X.col(o), std::sin(3 * X(0, o)), 0.5 * X(1, o));
  const Vector values = Pt.col(2) * 0.7;
  Eigen::ArrayXd m1, v1, m2, v2;
  gp.predict_rows(Pt, values, m1, v1);
  Matrix K;
  k.cross_rows(Pt, gp.points(), K);
  gp.predict_from_cross(K, values, m2, v2);
  EXPECT_LT((m1 - m2).abs().maxCoeff(), 1e-14);
  EXPECT_LT((v1 - v2).abs().maxCoeff(), 1e-14);
  Matrix wrong = Matrix::Zero(Pt.rows(), X.cols() + 1);
  EXPECT_THROW(gp.predict_from_cross(wrong, values, m2, v2), InputError);
}
