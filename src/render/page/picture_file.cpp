#include "render/page/picture_file.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "core/error.hpp"
#include "render/vector/cairo_canvas.hpp"
#include "render/vector/svg_writer.hpp"

namespace mg::render {

std::optional<PictureFormat> picture_format(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return PictureFormat::Png;
  if (ext == ".svg") return PictureFormat::Svg;
  if (ext == ".pdf") return PictureFormat::Pdf;
  return std::nullopt;
}

void write_picture(const std::filesystem::path& path, Renderer& renderer, const DrawList& list, int width,
                   int height, const Rgba& background, const PngOptions& png) {
  const auto format = picture_format(path);
  if (!format) throw RuntimeFailure(path.string() + ": not a .png, .svg or .pdf file name");
  switch (*format) {
    case PictureFormat::Png:
      write_png(path, renderer.draw(list, width, height, background), png);
      break;
    case PictureFormat::Svg:
      write_svg(path, list, width, height, background, png.dpi);
      break;
    case PictureFormat::Pdf:
      write_pdf(path, list, width, height, background, renderer.fonts(), png.dpi);
      break;
  }
}

}  // namespace mg::render
