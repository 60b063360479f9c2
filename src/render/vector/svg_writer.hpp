#pragma once
// The SVG backend: a draw list as an SVG 1.1 document of circles, polygons, round-capped
// lines and <text> elements (DejaVu Sans, each character at the pen position of the PNG's
// layout), so labels stay text that can be selected, searched and edited. GL-free.

#include <filesystem>
#include <string>

#include "render/draw_list.hpp"

namespace mg::render {

// `dpi` > 0: width and height in points, pixels * 72 / dpi (the viewBox stays in canvas pixels);
// 0: in pixels.
std::string svg_document(const DrawList& list, int width, int height, const Rgba& background, double dpi = 0);

// Writes svg_document() through a temporary file renamed into place (RuntimeFailure naming
// the path when that fails).
void write_svg(const std::filesystem::path& path, const DrawList& list, int width, int height,
               const Rgba& background, double dpi = 0);

}  // namespace mg::render
