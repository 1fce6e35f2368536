// Invariants of the grid archive, against hand-computed cells and scores.
#include <gtest/gtest.h>

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/core/random.hpp"
#include "mlei/qd/grid_archive.hpp"

using namespace mlei;
using namespace mlei::qd;

namespace {
Vector v2(double a, double b) { return (Vector(2) << a, b).finished(); }
}  // namespace

TEST(GridArchive, HexapodShapeHas15625Cells) {
  GridArchive a(CellLayout::uniform(6, 5), 54);
  EXPECT_EQ(a.cells(), 15625u);
  // The paper's descriptor values {0, 0.2, ..., 0.8} each get their own bin with Floor binning.
  Vector d = Vector::Constant(6, 0.8);
  EXPECT_EQ(a.cell_of(d), 15624u);
  d[0] = 0.2;
  EXPECT_EQ(a.bin_indices(a.cell_of(d))[0], 1);
}

TEST(GridArchive, KeepsOneElitePerCellTheBetterOne) {
  GridArchive a(CellLayout::uniform(2, 4), 1);
  Vector g1 = Vector::Constant(1, 0.1), g2 = Vector::Constant(1, 0.2), g3 = Vector::Constant(1, 0.3);
  EXPECT_EQ(a.insert(v2(0.1, 0.1), 1.0, g1), Insertion::kNew);
  EXPECT_EQ(a.insert(v2(0.2, 0.05), 0.5, g2), Insertion::kRejected);  // same cell (0, 0), worse
  EXPECT_EQ(a.insert(v2(0.2, 0.05), 1.0, g2), Insertion::kRejected);  // a tie keeps the incumbent
  EXPECT_EQ(a.size(), 1u);
  EXPECT_EQ(a.at(0)->genome, g1);
  EXPECT_EQ(a.insert(v2(0.05, 0.2), 2.0, g3), Insertion::kImproved);
  EXPECT_EQ(a.size(), 1u);
  EXPECT_EQ(a.at(0)->genome, g3);
  EXPECT_DOUBLE_EQ(a.at(0)->reward, 2.0);
}

TEST(GridArchive, CoverageQdScoreBestAndNearest) {
  GridArchive a(CellLayout::uniform(2, 4), 1);  // 16 cells
  Vector g = Vector::Zero(1);
  a.insert(v2(0.1, 0.1), -1.0, g);   // cell (0, 0)
  a.insert(v2(0.9, 0.9), -3.0, g);   // cell (3, 3)
  a.insert(v2(0.6, 0.1), 2.0, g);    // cell (2, 0)
  EXPECT_DOUBLE_EQ(a.coverage(), 3.0 / 16.0);
  // Offset -10: (-1 + 10) + (-3 + 10) + (2 + 10) = 28.
  EXPECT_DOUBLE_EQ(a.qd_score(-10), 28.0);
  ASSERT_NE(a.best(), nullptr);
  EXPECT_DOUBLE_EQ(a.best()->reward, 2.0);
  // (0.7, 0.7) lies in empty cell (2, 2) with centre (0.625, 0.625); nearest filled centre is
  // (0.875, 0.875) of cell (3, 3).
  const Elite* n = a.nearest(v2(0.7, 0.7));
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->cell, a.cell_from_bins({3, 3}));
  // A descriptor in a filled cell gets that cell's elite.
  EXPECT_EQ(a.nearest(v2(0.55, 0.2))->cell, a.cell_from_bins({2, 0}));
}

TEST(GridArchive, RandomInsertionsKeepTheMaximumOfEachCell) {
  GridArchive a(CellLayout::uniform(2, 5), 2);
  Rng rng(3);
  std::vector<double> best(25, -INFINITY);
  for (int i = 0; i < 2000; ++i) {
    Vector d = rng.uniform(Vector::Zero(2), Vector::Ones(2));
    double r = rng.normal();
    a.insert(d, r, Vector::Constant(2, r));
    std::size_t cell = static_cast<std::size_t>(std::floor(d[0] * 5)) * 5 + static_cast<std::size_t>(std::floor(d[1] * 5));
    best[cell] = std::max(best[cell], r);
  }
  for (std::size_t c = 0; c < 25; ++c) {
    ASSERT_NE(a.at(c), nullptr);
    EXPECT_EQ(a.at(c)->reward, best[c]);
    EXPECT_EQ(a.at(c)->genome[0], best[c]);
    EXPECT_EQ(a.at(c)->cell, c);
  }
}

TEST(GridArchive, RejectsBadInput) {
  GridArchive a(CellLayout::uniform(2, 4), 3);
  EXPECT_THROW(a.insert(v2(0.5, 0.5), 1.0, Vector::Zero(2)), InputError);       // genome size
  EXPECT_THROW(a.insert(Vector::Zero(3), 1.0, Vector::Zero(3)), InputError);    // descriptor size
  EXPECT_THROW(a.insert(v2(0.5, 0.5), NAN, Vector::Zero(3)), InputError);       // reward
  EXPECT_THROW(a.insert(v2(NAN, 0.5), 1.0, Vector::Zero(3)), InputError);       // descriptor
  EXPECT_TRUE(a.empty());
}
