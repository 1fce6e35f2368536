#pragma once
// A heat-map of a map's rewards. Any number of dimensions is drawn as nested 2-D grids, as in the
// figures of Cully et al. (Nature 2015): dimensions 0 and 1 place a cell inside a small grid
// (across, up), dimensions 2 and 3 place the small grid inside a block, 4 and 5 the block, and so
// on; a dimension without a partner (odd count) runs across only.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mlei/io/image.hpp"
#include "mlei/qd/grid_archive.hpp"

namespace mlei::io {

struct MapPlotOptions {
  /// Side of one cell in pixels; 0 picks the largest (up to 24) that keeps the map within 720 x 720.
  int cell_px = 0;
  /// Colour scale; unset ends take the lowest / highest reward in the map.
  std::optional<double> reward_min, reward_max;
  /// Drawn above the map (e.g. the file name).
  std::string title;
};

/// Where each cell goes in the nested layout. Gaps between grids grow with the nesting level so
/// that the levels stay distinguishable.
class NestedGridLayout {
 public:
  NestedGridLayout(std::vector<int> bins, int cell_px);
  int width() const { return width_; }
  int height() const { return height_; }
  int cell_width() const { return cell_w_; }
  int cell_height() const { return cell_h_; }
  /// Pixels between neighbouring grids of nesting level `level` (>= 1).
  int gap(int level) const;
  /// Top-left pixel (x, y) of the cell with these bin indices; bin 0 is at the left / bottom.
  std::pair<int, int> origin(const std::vector<int>& bin) const;
  /// The cell_px that auto sizing (MapPlotOptions::cell_px = 0) picks for these bins.
  static int auto_cell_px(const std::vector<int>& bins);

 private:
  int bins_at(std::size_t dim) const { return dim < bins_.size() ? bins_[dim] : 1; }
  std::vector<int> bins_;
  int cell_w_, cell_h_, levels_;
  std::vector<long long> extent_x_, extent_y_;  // size of one grid of each level
  int width_ = 0, height_ = 0;
};

/// The colour of t in [0, 1] (viridis: perceptually uniform, readable in grey and by colour-blind readers).
Rgb reward_colour(double t);
inline constexpr Rgb kEmptyCell{205, 205, 205};

Image render_map(const qd::GridArchive& archive, const MapPlotOptions& options = {});
/// render_map written as a PNG, atomically.
void plot_map(const std::filesystem::path& png, const qd::GridArchive& archive, const MapPlotOptions& options = {});

}  // namespace mlei::io
