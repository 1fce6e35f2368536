#include <gtest/gtest.h>

#include "mlei/core/error.hpp"
#include "mlei/io/map_summary.hpp"

using namespace mlei;

TEST(MapSummary, QuantilesAndBestByHand) {
  EXPECT_DOUBLE_EQ(io::quantile_sorted({1, 2, 3, 4}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(io::quantile_sorted({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(io::quantile_sorted({7}, 0.75), 7.0);
  EXPECT_THROW(io::quantile_sorted({}, 0.5), InputError);

  qd::GridArchive a(qd::CellLayout::uniform(2, 2), 1);
  Vector g = Vector::Zero(1), d(2);
  d << 0.2, 0.2;
  a.insert(d, 3.0, g);
  d << 0.8, 0.2;
  a.insert(d, -1.0, g);
  d << 0.2, 0.8;
  a.insert(d, 2.0, g);
  io::MapSummary s = io::summarize(a);
  EXPECT_EQ(s.cells, 4u);
  EXPECT_EQ(s.filled, 3u);
  EXPECT_DOUBLE_EQ(s.coverage, 0.75);
  ASSERT_TRUE(s.best_reward);
  EXPECT_EQ(*s.best_reward, 3.0);
  EXPECT_EQ(s.best_cell, 0u);
  ASSERT_TRUE(s.reward_quantiles);
  auto q = *s.reward_quantiles;
  EXPECT_DOUBLE_EQ(q[0], -1.0);
  EXPECT_DOUBLE_EQ(q[1], 0.5);
  EXPECT_DOUBLE_EQ(q[2], 2.0);
  EXPECT_DOUBLE_EQ(q[3], 2.5);
  EXPECT_DOUBLE_EQ(q[4], 3.0);
  EXPECT_FALSE(io::summarize(qd::GridArchive(qd::CellLayout::uniform(1, 3), 1)).best_reward);
}
