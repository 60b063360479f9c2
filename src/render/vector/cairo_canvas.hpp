#pragma once
// The Cairo backend: a draw list as PDF (vector shapes, embedded DejaVu subsets, real
// text that can be selected and searched) or as pixels from Cairo's own rasteriser (what
// the tests compare with the GL picture). One canvas pixel is one PDF point unless a DPI is given.

#include <filesystem>

#include "render/draw_list.hpp"
#include "render/font_atlas.hpp"
#include "render/image/image.hpp"

namespace mg::render {

// Writes `list` on a width x height canvas to `path` as PDF, through a temporary file
// renamed into place. Throws RuntimeFailure naming the path when it cannot be written.
// `dpi` > 0: the page is width / dpi by height / dpi inches; 0: one canvas pixel per point.
void write_pdf(const std::filesystem::path& path, const DrawList& list, int width, int height,
               const Rgba& background, const FontAtlas& fonts, double dpi = 0);

// The same drawing rasterised by Cairo (8-bit RGBA, straight alpha, rows top-down).
Image rasterise_with_cairo(const DrawList& list, int width, int height, const Rgba& background,
                           const FontAtlas& fonts);

}  // namespace mg::render
