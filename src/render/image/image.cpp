#include "render/image/image.hpp"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"

namespace mg::render {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// A pHYs chunk (pixels per metre, unit 1) placed right after IHDR, which the PNG signature
// (8 bytes) and IHDR (4 + 4 + 13 + 4 bytes) put at byte 33; pHYs must precede IDAT.
void insert_phys(std::vector<std::uint8_t>& png, double dpi) {
  const auto per_m = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  std::vector<std::uint8_t> chunk;
  put_u32(chunk, 9);
  for (char c : {'p', 'H', 'Y', 's'}) chunk.push_back(static_cast<std::uint8_t>(c));
  put_u32(chunk, per_m);
  put_u32(chunk, per_m);
  chunk.push_back(1);  // the unit is the metre
  const auto crc = static_cast<std::uint32_t>(crc32(0L, chunk.data() + 4, 13));  // over type and data
  put_u32(chunk, crc);
  png.insert(png.begin() + 33, chunk.begin(), chunk.end());
}

}  // namespace

void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw RuntimeFailure("write_png " + path.string() + ": the image has no pixels");
  std::vector<std::uint8_t> rgb;
  const void* buffer = image.rgba.data();
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  if (!options.keep_alpha) {
    rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i)
      std::memcpy(&rgb[i * 3], &image.rgba[i * 4], 3);
    buffer = rgb.data();
    png.format = PNG_FORMAT_RGB;
  }
  // The simplified API writes an sRGB chunk for non-linear 8-bit formats.
  if (options.fast) png.flags |= PNG_IMAGE_FLAG_FAST;
  // Encoded in memory (a buffer of libpng's worst-case size, so once), then written through a
  // temporary file renamed into place.
  std::vector<std::uint8_t> bytes(PNG_IMAGE_PNG_SIZE_MAX(png));
  png_alloc_size_t size = bytes.size();
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, buffer, 0, nullptr)) {
    std::string why = png.message;
    png_image_free(&png);
    throw RuntimeFailure("cannot write PNG " + path.string() + ": " + why);
  }
  bytes.resize(size);
  if (options.dpi > 0) insert_phys(bytes, options.dpi);
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Image read_png(const std::filesystem::path& path) {
  // Read through read_text_file: a FIFO, a device or a huge file is refused, not waited on.
  const std::string bytes = read_text_file(path, "PNG image", std::size_t{256} << 20);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    std::string why = png.message;
    png_image_free(&png);
    throw InputError(path.string() + ": not a readable PNG (" + why + ")");
  }
  png.format = PNG_FORMAT_RGBA;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    std::string why = png.message;
    png_image_free(&png);
    throw InputError(path.string() + ": damaged PNG (" + why + ")");
  }
  return image;
}

Image crop(const Image& src, int x, int y, int w, int h) {
  const int x0 = std::clamp(x, 0, src.width), y0 = std::clamp(y, 0, src.height);
  const int x1 = std::clamp(x + w, 0, src.width), y1 = std::clamp(y + h, 0, src.height);
  Image out(x1 - x0, y1 - y0);
  for (int row = y0; row < y1; ++row)
    std::memcpy(out.pixel(0, row - y0), src.pixel(x0, row), static_cast<std::size_t>(x1 - x0) * 4);
  return out;
}

}  // namespace mg::render
