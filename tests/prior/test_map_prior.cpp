// Map priors: filled cells are known; an empty cell is imputed from its nearest filled cells with
// the documented variance, or is a constant when asked for one.
#include <gtest/gtest.h>

#include <cmath>

#include "mlei/core/error.hpp"
#include "mlei/prior/map_prior.hpp"

using namespace mlei;
using namespace mlei::prior;

namespace {

// A 5 x 5 grid over [0, 1]^2 (Floor bins) with three filled cells.
struct Map {
  CellLayout grid = CellLayout::uniform(2, 5);
  Vector values = Vector::Constant(25, NAN);
  Map() {
    values[grid.cell_from_bins({0, 0})] = 1.0;
    values[grid.cell_from_bins({0, 2})] = 3.0;
    values[grid.cell_from_bins({4, 4})] = -2.0;
  }
  Vector centre(int a, int b) const { return grid.cell_center(grid.cell_from_bins({a, b})); }
};

}  // namespace

TEST(MapPrior, FilledCellsAreKnownExactly) {
  const Map m;
  const MapPrior p("m", m.grid, m.values);
  const PriorValue v = p.value_at(m.centre(0, 2));
  EXPECT_TRUE(v.known);
  EXPECT_EQ(v.value, 3.0);
  EXPECT_EQ(v.variance, 0.0);
  EXPECT_TRUE(p.knows(m.centre(4, 4)));
  EXPECT_FALSE(p.knows(m.centre(2, 2)));
  EXPECT_EQ(p(m.centre(0, 0)), 1.0);
}

TEST(MapPrior, EmptyCellsTakeTheirNearestFilledCells) {
  const Map m;
  const MapPrior p("m", m.grid, m.values);
  // s^2: the population variance of {1, 3, -2}.
  const double mean = 2.0 / 3, s2 = (1 + 9 + 4) / 3.0 - mean * mean;
  EXPECT_NEAR(p.reward_variance(), s2, 1e-12);
  // (0, 1) is one cell from both (0, 0) and (0, 2): their mean, at distance 1.
  PriorValue v = p.value_at(m.centre(0, 1));
  EXPECT_FALSE(v.known);
  EXPECT_DOUBLE_EQ(v.value, 2.0);
  EXPECT_NEAR(v.variance, s2 * (1 - std::exp(-1.0)), 1e-12);
  // (3, 3) is sqrt(2) cells from (4, 4) only.
  v = p.value_at(m.centre(3, 3));
  EXPECT_DOUBLE_EQ(v.value, -2.0);
  EXPECT_NEAR(v.variance, s2 * (1 - std::exp(-2.0)), 1e-12);
  // (2, 4): (0, 2) at sqrt(8), (4, 4) at 2: the nearer one wins.
  EXPECT_DOUBLE_EQ(p.value_at(m.centre(2, 4)).value, -2.0);
  // The farther from any filled cell, the closer the variance gets to s^2.
  EXPECT_GT(p.value_at(m.centre(2, 1)).variance, p.value_at(m.centre(1, 1)).variance);
  EXPECT_LT(p.value_at(m.centre(2, 1)).variance, s2);
}

TEST(MapPrior, ConstantEmptyValueAndBadInput) {
  const Map m;
  const MapPrior p("m", m.grid, m.values, EmptyCells::constant(-5.0));
  const PriorValue v = p.value_at(m.centre(2, 2));
  EXPECT_FALSE(v.known);
  EXPECT_EQ(v.value, -5.0);
  EXPECT_EQ(v.variance, 0.0);
  EXPECT_THROW(MapPrior("m", m.grid, Vector::Constant(24, 1.0)), InputError);  // wrong size
  EXPECT_THROW(MapPrior("m", m.grid, Vector::Constant(25, NAN)), InputError);  // nothing filled
  Vector inf = m.values;
  inf[3] = INFINITY;
  EXPECT_THROW(MapPrior("m", m.grid, inf), InputError);
  EXPECT_THROW(MapPrior("m", m.grid, m.values, EmptyCells::constant(NAN)), InputError);
  EXPECT_THROW(MapPrior("m", m.grid, m.values, EmptyCells::nearest(-1)), InputError);
  // k scales the imputation's variance; k = 0 trusts the nearest cells fully.
  const MapPrior half("m", m.grid, m.values, EmptyCells::nearest(0.5)), full("m", m.grid, m.values);
  EXPECT_NEAR(half.value_at(m.centre(0, 1)).variance, 0.5 * full.value_at(m.centre(0, 1)).variance, 1e-15);
  EXPECT_EQ(MapPrior("m", m.grid, m.values, EmptyCells::nearest(0)).value_at(m.centre(0, 1)).variance, 0.0);
  EXPECT_THROW(p.cell_value(25), InputError);
}
