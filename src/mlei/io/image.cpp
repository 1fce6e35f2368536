#include "mlei/io/image.hpp"

#include <png.h>

#include <cstring>

#include "mlei/core/atomic_file.hpp"
#include "mlei/core/error.hpp"
#include "mlei/io/bitmap_font.hpp"

namespace mlei::io {

namespace {
constexpr int kMaxSide = 30000;
}

Image::Image(int width, int height, Rgb background) : width_(width), height_(height) {
  require(width >= 1 && height >= 1 && width <= kMaxSide && height <= kMaxSide,
          "image: " + std::to_string(width) + " x " + std::to_string(height) + " pixels is not in [1, " +
              std::to_string(kMaxSide) + "] per side");
  rgb_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t i = 0; i < rgb_.size(); i += 3) std::memcpy(&rgb_[i], background.data(), 3);
}

Rgb Image::pixel(int x, int y) const {
  require(x >= 0 && y >= 0 && x < width_ && y < height_, "image: pixel outside the image");
  const std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3];
  return {p[0], p[1], p[2]};
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  std::memcpy(&rgb_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3],
              c.data(), 3);
}

void Image::fill_rect(int x, int y, int w, int h, Rgb c) {
  for (int j = std::max(0, y); j < std::min(height_, y + h); ++j)
    for (int i = std::max(0, x); i < std::min(width_, x + w); ++i) set(i, j, c);
}

void Image::text(int x, int y, std::string_view s, Rgb c, int scale) {
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto& rows = detail::glyph(s[k]);
    int gx = x + static_cast<int>(k) * 6 * scale;
    for (int r = 0; r < 7; ++r)
      for (int col = 0; col < 5; ++col)
        if (rows[r] & (1u << (4 - col))) fill_rect(gx + col * scale, y + r * scale, scale, scale, c);
  }
}

// libpng's simplified API (1.6): no setjmp/longjmp crossing C++ frames.
std::string encode_png(const Image& image) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width());
  png.height = static_cast<png_uint_32>(image.height());
  png.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb().data(), 0, nullptr))
    throw Error(std::string("png: cannot encode: ") + png.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb().data(), 0, nullptr))
    throw Error(std::string("png: cannot encode: ") + png.message);
  bytes.resize(size);
  return bytes;
}

void write_png(const std::filesystem::path& path, const Image& image) { write_file_atomically(path, encode_png(image)); }

Image decode_png(std::string_view bytes) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw InputError(std::string("png: cannot decode: ") + png.message);
  png.format = PNG_FORMAT_RGB;
  if (png.width > static_cast<png_uint_32>(kMaxSide) || png.height > static_cast<png_uint_32>(kMaxSide)) {
    png_image_free(&png);
    throw InputError("png: image too large");
  }
  Image image(static_cast<int>(png.width), static_cast<int>(png.height), {0, 0, 0});
  std::vector<std::uint8_t> buffer(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, buffer.data(), 0, nullptr))
    throw InputError(std::string("png: cannot decode: ") + png.message);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const std::uint8_t* p = &buffer[(static_cast<std::size_t>(y) * png.width + static_cast<std::size_t>(x)) * 3];
      image.set(x, y, {p[0], p[1], p[2]});
    }
  return image;
}

}  // namespace mlei::io
