#include <gtest/gtest.h>

#include <cmath>

#include "mlei/bo/optimizer.hpp"
#include "mlei/core/error.hpp"
#include "mlei/qd/map_priors.hpp"

using namespace mlei;

namespace {
// A 1-D grid of 4 cells (floor binning: centres 0.125, 0.375, 0.625, 0.875).
qd::GridArchive archive(std::initializer_list<std::pair<double, double>> elites) {
  qd::GridArchive a(GridShape::uniform(1, 4), 1);
  for (auto [x, reward] : elites) a.insert(Vector::Constant(1, x), reward, Vector::Constant(1, 0.5));
  return a;
}
}  // namespace

TEST(MapPriors, AnArchivesPriorHoldsItsRewardsAndImputesTheRest) {
  const qd::GridArchive a = archive({{0.1, 2.0}, {0.9, -1.0}});
  const prior::PriorPtr p = qd::archive_prior(a, "a");
  EXPECT_EQ(p->name(), "a");
  EXPECT_EQ((*p)(Vector::Constant(1, 0.125)), 2.0);
  EXPECT_EQ((*p)(Vector::Constant(1, 0.875)), -1.0);
  EXPECT_TRUE(p->knows(Vector::Constant(1, 0.1)));
  EXPECT_FALSE(p->knows(Vector::Constant(1, 0.4)));
  EXPECT_EQ((*p)(Vector::Constant(1, 0.375)), 2.0);  // nearest filled cell: one away, against two
  const prior::PriorPtr c = qd::archive_prior(a, "c", prior::EmptyCells::constant(7.0));
  EXPECT_EQ((*c)(Vector::Constant(1, 0.375)), 7.0);
  EXPECT_THROW(qd::archive_prior(qd::GridArchive(GridShape::uniform(1, 4), 1), "empty"), InputError);
}

TEST(MapPriors, CellsFilledInAllOrAnyAndTheirCentres) {
  const qd::GridArchive a = archive({{0.1, 1.0}, {0.4, 1.0}}), b = archive({{0.4, 1.0}, {0.9, 1.0}});
  EXPECT_EQ(qd::filled_cells({&a, &b}, qd::CellsFilled::kInAll), (std::vector<std::size_t>{1}));
  EXPECT_EQ(qd::filled_cells({&a, &b}, qd::CellsFilled::kInAny), (std::vector<std::size_t>{0, 1, 3}));
  const Matrix centres = qd::cell_centers(a.shape(), {0, 3});
  EXPECT_EQ(centres.cols(), 2);
  EXPECT_DOUBLE_EQ(centres(0, 0), 0.125);
  EXPECT_DOUBLE_EQ(centres(0, 1), 0.875);
  const qd::GridArchive other(GridShape::uniform(1, 5), 1);
  EXPECT_THROW(qd::filled_cells({&a, &other}, qd::CellsFilled::kInAny), InputError);
  EXPECT_THROW(qd::filled_cells({}, qd::CellsFilled::kInAny), InputError);
}

// The recipe of map_priors.hpp end to end: MLEI over two maps, only one of which is right.
// The within-cell spread, by hand: a and b share cells 0 (2 vs 1) and 3 (-1 vs 0), a and c share
// cell 0 (2 vs 3), b and c cell 0 (1 vs 3): differences 1, -1, -1, -2, so sqrt((1+1+1+4) / (2 x 4)).
TEST(MapPriors, WithinCellSpreadOfIndependentMaps) {
  const qd::GridArchive a = archive({{0.1, 2.0}, {0.9, -1.0}}), b = archive({{0.1, 1.0}, {0.4, 5.0}, {0.9, 0.0}}),
                        c = archive({{0.1, 3.0}, {0.6, 9.0}});
  EXPECT_DOUBLE_EQ(qd::within_cell_spread({&a, &b, &c}), std::sqrt(7.0 / 8.0));
  EXPECT_DOUBLE_EQ(qd::within_cell_spread({&a, &a}), 0.0);  // the same map twice: no spread
  // No two maps to compare, or none sharing a cell, or different grids: refused.
  EXPECT_THROW(qd::within_cell_spread({&a}), InputError);
  const qd::GridArchive d = archive({{0.4, 1.0}});
  EXPECT_THROW(qd::within_cell_spread({&a, &d}), InputError);
  qd::GridArchive e(GridShape::uniform(1, 5), 1);
  e.insert(Vector::Constant(1, 0.1), 1.0, Vector::Constant(1, 0.5));
  EXPECT_THROW(qd::within_cell_spread({&a, &e}), InputError);
}

TEST(MapPriors, ShrinkageTowardTheCellMean) {
  const qd::GridArchive a = archive({{0.1, 2.0}, {0.9, -1.0}}), b = archive({{0.1, 1.0}, {0.4, 5.0}, {0.9, 0.0}}),
                        c = archive({{0.1, 3.0}, {0.6, 9.0}});
  const std::vector<qd::GridArchive> half = qd::shrink_to_cell_mean({&a, &b, &c}, 0.5);
  ASSERT_EQ(half.size(), 3u);
  // Cell 0: mean 2 of {2, 1, 3}; cell 3: mean -0.5 of {-1, 0}; cells 1 and 2 have one map each.
  EXPECT_DOUBLE_EQ(half[0].at(0)->reward, 2.0);
  EXPECT_DOUBLE_EQ(half[1].at(0)->reward, 1.5);
  EXPECT_DOUBLE_EQ(half[2].at(0)->reward, 2.5);
  EXPECT_DOUBLE_EQ(half[0].at(3)->reward, -0.75);
  EXPECT_DOUBLE_EQ(half[1].at(3)->reward, -0.25);
  EXPECT_DOUBLE_EQ(half[1].at(1)->reward, 5.0);
  EXPECT_DOUBLE_EQ(half[2].at(2)->reward, 9.0);
  for (std::size_t k = 0; k < 3; ++k) {
    const qd::GridArchive& original = k == 0 ? a : k == 1 ? b : c;
    EXPECT_EQ(half[k].size(), original.size());
    for (const qd::Elite* e : original.elites()) {
      EXPECT_EQ(half[k].at(e->cell)->genome, e->genome);  // the same gaits, other values
      EXPECT_EQ(half[k].at(e->cell)->descriptor, e->descriptor);
    }
  }
  // Differences between maps at a cell scale by beta, and so does their spread.
  EXPECT_DOUBLE_EQ(qd::within_cell_spread({&half[0], &half[1], &half[2]}), 0.5 * std::sqrt(7.0 / 8.0));
  EXPECT_EQ(qd::shrink_to_cell_mean({&a, &b, &c}, 1.0)[1], b);  // beta 1: unchanged
  EXPECT_DOUBLE_EQ(qd::shrink_to_cell_mean({&a, &b, &c}, 0.0)[1].at(0)->reward, 2.0);
  // Bad input: beta outside [0, 1] or NaN, no archive, different grids.
  for (double beta : {-0.1, 1.5, double(NAN)}) EXPECT_THROW(qd::shrink_to_cell_mean({&a, &b}, beta), InputError);
  EXPECT_THROW(qd::shrink_to_cell_mean({}, 0.5), InputError);
  qd::GridArchive e(GridShape::uniform(1, 5), 1);
  e.insert(Vector::Constant(1, 0.1), 1.0, Vector::Constant(1, 0.5));
  EXPECT_THROW(qd::shrink_to_cell_mean({&a, &e}, 0.5), InputError);
}

TEST(MapPriors, MleiOverTwoMapsRunsTheRightMapsGaits) {
  qd::GridArchive right(GridShape::uniform(1, 4), 1), wrong(GridShape::uniform(1, 4), 1);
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
