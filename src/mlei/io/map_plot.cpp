#include "mlei/io/map_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "mlei/core/error.hpp"

namespace mlei::io {

namespace {

constexpr long long kMaxPixels = 30000;  // per side, as Image allows

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string level_name(int level) {
  switch (level) {
    case 0: return "CELLS IN A SMALL GRID";
    case 1: return "SMALL GRIDS IN A BLOCK";
    case 2: return "BLOCKS";
    default: return "GRIDS OF LEVEL " + std::to_string(level + 1);
  }
}

}  // namespace

NestedGridLayout::NestedGridLayout(std::vector<int> bins, int cell_px) : bins_(std::move(bins)) {
  require(!bins_.empty(), "plot: the map has no dimension");
  require(cell_px >= 1, "plot: cell size must be at least 1 pixel");
  levels_ = static_cast<int>((bins_.size() + 1) / 2);
  cell_w_ = cell_px;
  // A 1-D map is a single row: give it some height so it can be seen.
  cell_h_ = bins_.size() == 1 ? std::max(cell_px, 30) : cell_px;
  extent_x_.resize(static_cast<std::size_t>(levels_));
  extent_y_.resize(static_cast<std::size_t>(levels_));
  for (int l = 0; l < levels_; ++l) {
    long long nx = bins_at(2 * static_cast<std::size_t>(l)), ny = bins_at(2 * static_cast<std::size_t>(l) + 1);
    long long inner_x = l == 0 ? cell_w_ : extent_x_[static_cast<std::size_t>(l - 1)];
    long long inner_y = l == 0 ? cell_h_ : extent_y_[static_cast<std::size_t>(l - 1)];
    long long g = l == 0 ? 0 : gap(l);
    extent_x_[static_cast<std::size_t>(l)] = nx * inner_x + (nx - 1) * g;
    extent_y_[static_cast<std::size_t>(l)] = ny * inner_y + (ny - 1) * g;
    if (extent_x_[static_cast<std::size_t>(l)] > kMaxPixels || extent_y_[static_cast<std::size_t>(l)] > kMaxPixels)
      throw InputError("plot: the map is too large to draw (more than " + std::to_string(kMaxPixels) +
                       " pixels across); use smaller cells (MapPlotOptions::cell_px)");
  }
  width_ = static_cast<int>(extent_x_.back());
  height_ = static_cast<int>(extent_y_.back());
}

int NestedGridLayout::gap(int level) const {
  int g = std::max(2, cell_w_ / 2);
  for (int l = 1; l < level; ++l) g *= 3;
  return g;
}

std::pair<int, int> NestedGridLayout::origin(const std::vector<int>& bin) const {
  require(bin.size() == bins_.size(), "plot: wrong number of bin indices");
  long long x = 0, y = 0;
  for (int l = 0; l < levels_; ++l) {
    auto dx = static_cast<std::size_t>(2 * l), dy = dx + 1;
    long long step_x = l == 0 ? cell_w_ : extent_x_[static_cast<std::size_t>(l - 1)] + gap(l);
    long long step_y = l == 0 ? cell_h_ : extent_y_[static_cast<std::size_t>(l - 1)] + gap(l);
    x += bin[dx] * step_x;
    if (dy < bin.size()) y += bin[dy] * step_y;
  }
  // Image rows grow downwards; bin 0 goes at the bottom like a plot's y axis.
  return {static_cast<int>(x), static_cast<int>(height_ - y - cell_h_)};
}

int NestedGridLayout::auto_cell_px(const std::vector<int>& bins) {
  for (int c = 24; c > 1; --c) {
    try {
      NestedGridLayout l(bins, c);
      if (l.width() <= 720 && l.height() <= 720) return c;
    } catch (const InputError&) {
    }
  }
  return 1;
}

Rgb reward_colour(double t) {
  // viridis sampled at 9 evenly spaced points, linearly interpolated.
  static constexpr std::array<std::array<double, 3>, 9> k{{{68, 1, 84},
                                                           {71, 44, 122},
                                                           {59, 81, 139},
                                                           {44, 113, 142},
                                                           {33, 144, 141},
                                                           {39, 173, 129},
                                                           {92, 200, 99},
                                                           {170, 220, 50},
                                                           {253, 231, 37}}};
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  double s = t * 8.0;
  int i = std::min(7, static_cast<int>(s));
  double f = s - i;
  Rgb c{};
  for (int ch = 0; ch < 3; ++ch)
    c[ch] = static_cast<std::uint8_t>(std::lround(k[i][ch] + f * (k[i + 1][ch] - k[i][ch])));
  return c;
}

Image render_map(const qd::GridArchive& archive, const MapPlotOptions& options) {
  const Rgb white{255, 255, 255}, black{0, 0, 0}, dark{70, 70, 70};
  int cell_px = options.cell_px > 0 ? options.cell_px : NestedGridLayout::auto_cell_px(archive.shape().bins);
  NestedGridLayout layout(archive.shape().bins, cell_px);

  double lo = options.reward_min.value_or(0.0), hi = options.reward_max.value_or(1.0);
  if (!archive.empty()) {
    auto elites = archive.elites();
    auto [mn, mx] = std::minmax_element(elites.begin(), elites.end(),
                                        [](const qd::Elite* a, const qd::Elite* b) { return a->reward < b->reward; });
    lo = options.reward_min.value_or((*mn)->reward);
    hi = options.reward_max.value_or((*mx)->reward);
  }
  require(std::isfinite(lo) && std::isfinite(hi) && lo <= hi, "plot: the reward scale's minimum exceeds its maximum");

  const int margin = 16, th = Image::text_height(), line = th + 8;
  const int map_x = margin, map_y = margin + line + 6;
  const int bar_h = std::max(layout.height(), 200), bar_w = 18;
  const int bar_x = map_x + layout.width() + 28, bar_y = map_y + line + th / 2 + 4;
  const int levels = (archive.dims() + 1) / 2;
  int width = bar_x + bar_w + 10 + Image::text_width("-0.000e+00") + margin;
  int caption_y = std::max(map_y + layout.height(), bar_y + bar_h + th / 2 + 6 + th) + 20;
  int height = caption_y + (levels + 1) * line + margin;
  std::vector<std::string> caption;
  for (int l = 0; l < levels; ++l) {
    // Appending piecewise: GCC 12 raises a false -Wrestrict on `"literal" + std::string`.
    std::string s = "D";
    s += std::to_string(2 * l);
    s += " ACROSS";
    if (2 * l + 1 < archive.dims()) s += ", D" + std::to_string(2 * l + 1) + " UP";
    caption.push_back(s + ": " + level_name(l));
  }
  caption.push_back("BIN 0 AT LEFT / BOTTOM. " + std::to_string(archive.size()) + " OF " +
                    std::to_string(archive.cells()) + " CELLS FILLED");
  for (const auto& s : caption) width = std::max(width, margin + Image::text_width(s) + margin);
  width = std::max(width, margin + Image::text_width(options.title) + margin);

  Image img(width, height, white);
  img.text(margin, margin, options.title, black);

  // Empty cells first, then the elites on top.
  for (std::size_t c = 0; c < archive.cells(); ++c) {
    auto [x, y] = layout.origin(archive.bin_indices(c));
    const qd::Elite* e = archive.at(c);
    Rgb colour = e ? reward_colour(hi > lo ? (e->reward - lo) / (hi - lo) : 0.5) : kEmptyCell;
    img.fill_rect(map_x + x, map_y + y, layout.cell_width(), layout.cell_height(), colour);
  }

  // Colour bar: highest reward at the top, five labelled ticks.
  img.text(bar_x, map_y - 2, "REWARD", black);
  for (int j = 0; j < bar_h; ++j)
    img.fill_rect(bar_x, bar_y + j, bar_w, 1, reward_colour(1.0 - static_cast<double>(j) / std::max(1, bar_h - 1)));
  for (int k = 0; k <= 4; ++k) {
    int y = bar_y + static_cast<int>(std::lround((bar_h - 1) * (1.0 - k / 4.0)));
    img.fill_rect(bar_x + bar_w, y, 5, 1, black);
    img.text(bar_x + bar_w + 8, std::clamp(y - th / 2, bar_y - th / 2, bar_y + bar_h - th / 2),
             short_number(lo + (hi - lo) * k / 4.0), dark);
  }
  int legend_y = bar_y + bar_h + th / 2 + 6;
  img.fill_rect(bar_x, legend_y, bar_w, th, kEmptyCell);
  img.text(bar_x + bar_w + 8, legend_y, "EMPTY", dark);

  for (std::size_t i = 0; i < caption.size(); ++i)
    img.text(margin, caption_y + static_cast<int>(i) * line, caption[i], dark);
  return img;
}

void plot_map(const std::filesystem::path& png, const qd::GridArchive& archive, const MapPlotOptions& options) {
  write_png(png, render_map(archive, options));
}

}  // namespace mlei::io
