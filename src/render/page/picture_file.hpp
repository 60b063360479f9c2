#pragma once
// One picture, three file formats: PNG (the GL renderer), PDF (Cairo) and SVG, chosen by
// the file name's extension, all from the same draw list (docs/rendering.md, "Vector output").

#include <filesystem>
#include <optional>

#include "render/draw_list.hpp"
#include "render/image/image.hpp"
#include "render/gl/renderer.hpp"

namespace mg::render {

enum class PictureFormat { Png, Svg, Pdf };

// From the extension of `path` (.png, .svg, .pdf, any case); nullopt for anything else.
std::optional<PictureFormat> picture_format(const std::filesystem::path& path);

// Draws `list` (a width x height canvas) into `path` in the format its extension names,
// through a temporary file renamed into place. Throws RuntimeFailure naming the path.
// png.dpi > 0: the PNG's pHYs, and the PDF/SVG page of width / dpi by height / dpi inches.
void write_picture(const std::filesystem::path& path, Renderer& renderer, const DrawList& list, int width,
                   int height, const Rgba& background, const PngOptions& png = {});

}  // namespace mg::render
