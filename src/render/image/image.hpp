#pragma once
// Images as the renderer produces them (8-bit sRGB RGBA, rows top-down) and their PNG files.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace mg::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 at the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  std::uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

struct PngOptions {
  bool keep_alpha = false;  // false: RGB (alpha dropped); true: RGBA (transparent backgrounds)
  bool fast = false;        // faster, larger files (libpng's PNG_IMAGE_FLAG_FAST)
  double dpi = 0;           // > 0: a pHYs chunk of this resolution (pixels per inch); 0: none
};

// Writes `image` as a PNG (sRGB chunk) through a temporary file renamed into place.
// Throws RuntimeFailure naming the path when it cannot be written; nothing is left behind.
void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options = {});

// Reads any PNG as 8-bit RGBA. Throws InputError naming the file and libpng's reason.
Image read_png(const std::filesystem::path& path);

// Copies the rectangle of `src` at (x, y) of size w x h (clipped to src).
Image crop(const Image& src, int x, int y, int w, int h);

}  // namespace mg::render
