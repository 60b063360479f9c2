// --dpi (render, panel, gallery): a PNG carries a pHYs chunk of that resolution (pixels per
// metre, with a valid CRC, before the image data) and still reads back pixel for pixel; a
// PDF's page and an SVG's size are the canvas at that DPI (1 px = 72 / dpi pt); without a
// DPI the PNG has no pHYs and the PDF keeps 1 px = 1 pt.
#include <gtest/gtest.h>

#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "render/vector/cairo_canvas.hpp"
#include "render/font_atlas.hpp"
#include "render/image/image.hpp"
#include "render/vector/svg_writer.hpp"

namespace mg::render {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(s[at + i]);
  return v;
}

TEST(RenderDpi, PngCarriesPhysOfTheResolution) {
  const fs::path dir = fs::temp_directory_path() / ("mg_dpi_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Image img(7, 5);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<std::uint8_t>(i * 37 % 251);
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  write_png(dir / "a.png", img, PngOptions{false, false, 300});
  const std::string bytes = slurp(dir / "a.png");
  const auto at = bytes.find("pHYs");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(at, bytes.find("IDAT"));
  EXPECT_EQ(be32(bytes, at - 4), 9u);                  // chunk length
  EXPECT_EQ(be32(bytes, at + 4), 11811u);              // 300 / 0.0254 pixels per metre, x
  EXPECT_EQ(be32(bytes, at + 8), 11811u);              // y
  EXPECT_EQ(bytes[at + 12], 1);                        // unit: metre
  const auto* data = reinterpret_cast<const Bytef*>(bytes.data() + at);
  EXPECT_EQ(be32(bytes, at + 13), static_cast<std::uint32_t>(crc32(0L, data, 13)));
  const Image back = read_png(dir / "a.png");
  ASSERT_EQ(back.width, 7);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) ASSERT_EQ(back.rgba[i], img.rgba[i]) << i;
  write_png(dir / "b.png", img);
  EXPECT_EQ(slurp(dir / "b.png").find("pHYs"), std::string::npos);
  fs::remove_all(dir);
}

TEST(RenderDpi, PdfAndSvgPagesAreTheCanvasAtTheResolution) {
  const fs::path dir = fs::temp_directory_path() / ("mg_dpi_pdf_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  static FontAtlas fonts;
  DrawList list;
  list.add_rect(Rect{10, 10, 50, 20}, Rgba{0, 0, 0, 1});
  write_pdf(dir / "a.pdf", list, 200, 100, Rgba{1, 1, 1, 1}, fonts, 144);
  EXPECT_NE(slurp(dir / "a.pdf").find("/MediaBox [ 0 0 100 50 ]"), std::string::npos);
  write_pdf(dir / "b.pdf", list, 200, 100, Rgba{1, 1, 1, 1}, fonts);
  EXPECT_NE(slurp(dir / "b.pdf").find("/MediaBox [ 0 0 200 100 ]"), std::string::npos);
  const std::string svg = svg_document(list, 200, 100, Rgba{1, 1, 1, 1}, 144);
  EXPECT_NE(svg.find("width=\"100pt\" height=\"50pt\" viewBox=\"0 0 200 100\""), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mg::render
