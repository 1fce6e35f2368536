#include <gtest/gtest.h>

#include <map>

#include "mlei/core/error.hpp"
#include "mlei/io/image.hpp"
#include "mlei/io/map_plot.hpp"
#include "mlei/io/map_summary.hpp"

using namespace mlei;

TEST(NestedGridLayout, SixDimensionsAsInTheNatureFigure) {
  // 4-px cells: small grids 20 px, gaps 2 px between small grids and 6 px between blocks.
  io::NestedGridLayout l(std::vector<int>(6, 5), 4);
  EXPECT_EQ(l.gap(1), 2);
  EXPECT_EQ(l.gap(2), 6);
  EXPECT_EQ(l.width(), 5 * (5 * 20 + 4 * 2) + 4 * 6);  // 564
  EXPECT_EQ(l.height(), 564);
  using P = std::pair<int, int>;
  EXPECT_EQ(l.origin({0, 0, 0, 0, 0, 0}), P(0, 560));  // bin 0 at the bottom left
  EXPECT_EQ(l.origin({1, 0, 0, 0, 0, 0}), P(4, 560));
  EXPECT_EQ(l.origin({0, 1, 0, 0, 0, 0}), P(0, 556));
  EXPECT_EQ(l.origin({0, 0, 1, 0, 0, 0}), P(22, 560));
  EXPECT_EQ(l.origin({0, 0, 0, 1, 0, 0}), P(0, 538));
  EXPECT_EQ(l.origin({0, 0, 0, 0, 1, 0}), P(114, 560));
  EXPECT_EQ(l.origin({4, 4, 4, 4, 4, 4}), P(560, 0));
}

TEST(NestedGridLayout, OneTwoAndThreeDimensions) {
  io::NestedGridLayout one({7}, 6);
  EXPECT_EQ(one.width(), 42);
  EXPECT_EQ(one.height(), 30);  // a single row is drawn 30 px high
  EXPECT_EQ(one.origin({3}), std::make_pair(18, 0));
  io::NestedGridLayout two({3, 2}, 10);
  EXPECT_EQ(two.width(), 30);
  EXPECT_EQ(two.height(), 20);
  EXPECT_EQ(two.origin({2, 1}), std::make_pair(20, 0));
  io::NestedGridLayout three({2, 3, 4}, 5);  // dim 2 runs across only
  EXPECT_EQ(three.width(), 4 * 10 + 3 * 2);
  EXPECT_EQ(three.height(), 15);
  EXPECT_EQ(three.origin({1, 2, 3}), std::make_pair(3 * 12 + 5, 0));
  EXPECT_LE(io::NestedGridLayout(std::vector<int>(6, 5), io::NestedGridLayout::auto_cell_px(std::vector<int>(6, 5))).width(), 720);
  EXPECT_THROW(io::NestedGridLayout({100000, 2}, 4), InputError);
}

TEST(MapPlot, PngRoundTripsAndColoursEveryCell) {
  qd::GridArchive a(qd::GridShape::uniform(2, 3), 1);
  Vector g = Vector::Zero(1);
  auto at = [](double x, double y) {
    Vector d(2);
    d << x, y;
    return d;
  };
  a.insert(at(0.1, 0.1), 0.0, g);
  a.insert(at(0.5, 0.1), 1.0, g);
  a.insert(at(0.9, 0.9), 2.0, g);
  io::MapPlotOptions o;
  o.cell_px = 12;
  io::Image img = io::render_map(a, o);
  io::Image back = io::decode_png(io::encode_png(img));
  ASSERT_EQ(back.width(), img.width());
  ASSERT_EQ(back.height(), img.height());
  std::map<io::Rgb, int> count;
  for (int y = 0; y < back.height(); ++y)
    for (int x = 0; x < back.width(); ++x) {
      EXPECT_EQ(back.pixel(x, y), img.pixel(x, y));
      ++count[back.pixel(x, y)];
    }
  // Each elite fills a 12 x 12 cell in its colour; the colour bar has at most a few rows of each.
  for (double t : {0.0, 0.5, 1.0}) EXPECT_GE(count[io::reward_colour(t)], 144) << t;
  EXPECT_GE(count[io::kEmptyCell], 6 * 144);  // six empty cells
  EXPECT_THROW(io::decode_png("not a png"), InputError);
}

TEST(MapPlot, ColourScaleEnds) {
  EXPECT_EQ(io::reward_colour(0.0), (io::Rgb{68, 1, 84}));
  EXPECT_EQ(io::reward_colour(1.0), (io::Rgb{253, 231, 37}));
  EXPECT_EQ(io::reward_colour(-3.0), io::reward_colour(0.0));
  EXPECT_EQ(io::reward_colour(0.5), (io::Rgb{33, 144, 141}));
}

TEST(MapSummary, QuantilesAndBestByHand) {
  EXPECT_DOUBLE_EQ(io::quantile_sorted({1, 2, 3, 4}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(io::quantile_sorted({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(io::quantile_sorted({7}, 0.75), 7.0);
  EXPECT_THROW(io::quantile_sorted({}, 0.5), InputError);

  qd::GridArchive a(qd::GridShape::uniform(2, 2), 1);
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
  EXPECT_FALSE(io::summarize(qd::GridArchive(qd::GridShape::uniform(1, 3), 1)).best_reward);
}
