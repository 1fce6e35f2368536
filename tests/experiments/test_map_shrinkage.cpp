#include <gtest/gtest.h>

#include <cmath>

#include "line_archive.hpp"
#include "mlei/core/error.hpp"
#include "mlei/experiments/map_shrinkage.hpp"
#include "mlei/qd/map_priors.hpp"

using namespace mlei;

using mlei::test::line_archive;

TEST(MapShrinkage, TowardTheCellMean) {
  const qd::GridArchive a = line_archive({{0.1, 2.0}, {0.9, -1.0}}), b = line_archive({{0.1, 1.0}, {0.4, 5.0}, {0.9, 0.0}}),
                        c = line_archive({{0.1, 3.0}, {0.6, 9.0}});
  const std::vector<qd::GridArchive> half = experiments::shrink_to_cell_mean({&a, &b, &c}, 0.5);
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
  EXPECT_EQ(experiments::shrink_to_cell_mean({&a, &b, &c}, 1.0)[1], b);  // beta 1: unchanged
  EXPECT_DOUBLE_EQ(experiments::shrink_to_cell_mean({&a, &b, &c}, 0.0)[1].at(0)->reward, 2.0);
  // Bad input: beta outside [0, 1] or NaN, no archive, different grids.
  for (double beta : {-0.1, 1.5, double(NAN)}) EXPECT_THROW(experiments::shrink_to_cell_mean({&a, &b}, beta), InputError);
  EXPECT_THROW(experiments::shrink_to_cell_mean({}, 0.5), InputError);
  qd::GridArchive e(CellLayout::uniform(1, 5), 1);
  e.insert(Vector::Constant(1, 0.1), 1.0, Vector::Constant(1, 0.5));
  EXPECT_THROW(experiments::shrink_to_cell_mean({&a, &e}, 0.5), InputError);
}
