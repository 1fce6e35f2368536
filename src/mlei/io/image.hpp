#pragma once
// A plain RGB raster for the figures the io layer draws (map heat-maps), its PNG encoding through
// libpng, and a tiny bitmap font for labels, so figures need no Python at run time.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mlei::io {

using Rgb = std::array<std::uint8_t, 3>;

class Image {
 public:
  /// Throws InputError if a side is not in [1, 30000] pixels.
  Image(int width, int height, Rgb background);
  int width() const { return width_; }
  int height() const { return height_; }
  Rgb pixel(int x, int y) const;
  /// Pixels outside the image are ignored, so callers may draw across its border.
  void set(int x, int y, Rgb c);
  void fill_rect(int x, int y, int w, int h, Rgb c);
  /// Draws text with the built-in 5x7 font (upper case; lower case is drawn as upper case) at
  /// `scale` pixels per font dot; (x, y) is the top-left corner.
  void text(int x, int y, std::string_view s, Rgb c, int scale = 2);
  static int text_width(std::string_view s, int scale = 2) { return static_cast<int>(s.size()) * 6 * scale; }
  static int text_height(int scale = 2) { return 7 * scale; }
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

/// The image as a PNG file's bytes (8-bit RGB).
std::string encode_png(const Image& image);
/// Writes the PNG atomically (never a half file).
void write_png(const std::filesystem::path& path, const Image& image);
/// Decodes an 8-bit RGB PNG (what encode_png writes), for tests. Throws InputError otherwise.
Image decode_png(std::string_view bytes);

}  // namespace mlei::io
