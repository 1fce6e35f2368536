#include <gtest/gtest.h>

#include <cmath>

#include "mlei/bo/optimizer.hpp"
#include "line_archive.hpp"
#include "mlei/core/error.hpp"
#include "mlei/qd/map_priors.hpp"

using namespace mlei;

using mlei::test::line_archive;

TEST(MapPriors, AnArchivesPriorHoldsItsRewardsAndImputesTheRest) {
  const qd::GridArchive a = line_archive({{0.1, 2.0}, {0.9, -1.0}});
  const prior::PriorPtr p = qd::archive_prior(a, "a");
  EXPECT_EQ(p->name(), "a");
  EXPECT_EQ((*p)(Vector::Constant(1, 0.125)), 2.0);
  EXPECT_EQ((*p)(Vector::Constant(1, 0.875)), -1.0);
  EXPECT_TRUE(p->knows(Vector::Constant(1, 0.1)));
  EXPECT_FALSE(p->knows(Vector::Constant(1, 0.4)));
  EXPECT_EQ((*p)(Vector::Constant(1, 0.375)), 2.0);  // nearest filled cell: one away, against two
  const prior::PriorPtr c = qd::archive_prior(a, "c", prior::EmptyCells::constant(7.0));
  EXPECT_EQ((*c)(Vector::Constant(1, 0.375)), 7.0);
  EXPECT_THROW(qd::archive_prior(qd::GridArchive(CellLayout::uniform(1, 4), 1), "empty"), InputError);
}

TEST(MapPriors, CellsFilledInAllOrAnyAndTheirCentres) {
  const qd::GridArchive a = line_archive({{0.1, 1.0}, {0.4, 1.0}}), b = line_archive({{0.4, 1.0}, {0.9, 1.0}});
  EXPECT_EQ(qd::filled_cells({&a, &b}, qd::CellsFilled::kInAll), (std::vector<std::size_t>{1}));
  EXPECT_EQ(qd::filled_cells({&a, &b}, qd::CellsFilled::kInAny), (std::vector<std::size_t>{0, 1, 3}));
  const Matrix centres = qd::cell_centers(a.shape(), {0, 3});
  EXPECT_EQ(centres.cols(), 2);
  EXPECT_DOUBLE_EQ(centres(0, 0), 0.125);
  EXPECT_DOUBLE_EQ(centres(0, 1), 0.875);
  const qd::GridArchive other(CellLayout::uniform(1, 5), 1);
  EXPECT_THROW(qd::filled_cells({&a, &other}, qd::CellsFilled::kInAny), InputError);
  EXPECT_THROW(qd::filled_cells({}, qd::CellsFilled::kInAny), InputError);
}

// The recipe of map_priors.hpp end to end: MLEI over two maps, only one of which is right.
// The within-cell spread, by hand: a and b share cells 0 (2 vs 1) and 3 (-1 vs 0), a and c share
// cell 0 (2 vs 3), b and c cell 0 (1 vs 3): differences 1, -1, -1, -2, so sqrt((1+1+1+4) / (2 x 4)).
TEST(MapPriors, WithinCellSpreadOfIndependentMaps) {
  const qd::GridArchive a = line_archive({{0.1, 2.0}, {0.9, -1.0}}), b = line_archive({{0.1, 1.0}, {0.4, 5.0}, {0.9, 0.0}}),
                        c = line_archive({{0.1, 3.0}, {0.6, 9.0}});
  EXPECT_DOUBLE_EQ(qd::within_cell_spread({&a, &b, &c}), std::sqrt(7.0 / 8.0));
  EXPECT_DOUBLE_EQ(qd::within_cell_spread({&a, &a}), 0.0);  // the same map twice: no spread
  // No two maps to compare, or none sharing a cell, or different grids: refused.
  EXPECT_THROW(qd::within_cell_spread({&a}), InputError);
  const qd::GridArchive d = line_archive({{0.4, 1.0}});
  EXPECT_THROW(qd::within_cell_spread({&a, &d}), InputError);
  qd::GridArchive e(CellLayout::uniform(1, 5), 1);
  e.insert(Vector::Constant(1, 0.1), 1.0, Vector::Constant(1, 0.5));
  EXPECT_THROW(qd::within_cell_spread({&a, &e}), InputError);
}

TEST(MapPriors, MleiOverTwoMapsRunsTheRightMapsGaits) {
  qd::GridArchive right(CellLayout::uniform(1, 4), 1), wrong(CellLayout::uniform(1, 4), 1);
  const double truth[4] = {0.1, 0.3, 0.9, 0.5};
  for (int c = 0; c < 4; ++c) {
    const Vector x = Vector::Constant(1, (c + 0.5) / 4);
    right.insert(x, truth[c], Vector::Constant(1, 0.5));
    wrong.insert(x, 1.0 - truth[c], Vector::Constant(1, 0.5));
  }
  const std::vector<std::size_t> cells = qd::filled_cells({&right, &wrong}, qd::CellsFilled::kInAny);
  bo::Options o;
  o.initial_samples = 0;
  o.fit.iterations = 20;
  bo::Optimizer opt(Box::unit(1), qd::cell_centers(right.shape(), cells),
                    {qd::archive_prior(wrong, "wrong"), qd::archive_prior(right, "right")}, o);
  double best = -1;
  for (int t = 0; t < 3; ++t) {
    const bo::Suggestion s = opt.ask();
    const double reward = truth[cells[static_cast<std::size_t>(s.candidate)]];
    best = std::max(best, reward);
    opt.tell(s.x, reward);
  }
  EXPECT_EQ(best, 0.9);  // the right map's best cell, within three trials
}
