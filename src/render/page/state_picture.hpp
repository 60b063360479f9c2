#pragma once
// One state as a whole picture, as `magrains render` draws it and the Python module's
// render() returns or writes it: the scene filling a width x height canvas, to a PNG, SVG or
// PDF file or into an RGBA image.

#include <filesystem>
#include <memory>
#include <string>

#include "analysis/analysis.hpp"
#include "render/draw_list.hpp"
#include "render/gl/renderer.hpp"
#include "render/image/image.hpp"
#include "render/render_options.hpp"
#include "scene/state.hpp"

namespace mg::render {

// What `magrains render`'s flags ask for (--color, --contacts, --no-markers, --no-headings,
// --transparent), as render options; an unknown colour mode is an InputError naming it.
struct PictureFlags {
  std::string color = "type";  // type, cluster or degree
  bool contacts = false, markers = true, headings = true, transparent = false;
};
RenderOptions render_options_of(const PictureFlags& flags);

struct StatePicture {
  RenderOptions options;      // what is shown, the title and caption included
  int width = 1600, height = 1200;  // pixels (PDF/SVG: points at 72 dpi, or pixels / dpi inches)
  double dpi = 0;             // > 0: PNG pHYs, the PDF/SVG page size; 0: none
  bool transparent = false;   // keep the alpha of a transparent background (options.background)
  // At print size (render/page/print_fit.hpp; needs dpi): every text at least 7 pt and every
  // line at least 0.5 pt at dpi (`magrains render --width`).
  bool print = false;
};

// A renderer of `msaa` samples whose canvas of width x height is made now: a size GL cannot
// draw fails before any work, as InputError "--size <size_text>: <why>".
std::unique_ptr<Renderer> picture_renderer(int width, int height, int msaa, const std::string& size_text);

// The picture written to `out` in the format its extension names; a file that cannot be
// written is an InputError "--out: <why>" (the path was the user's choice).
void write_state_picture(const std::filesystem::path& out, Renderer& renderer, const State& s,
                         const analysis::Analysis& a, const StatePicture& picture);
// The same picture as 8-bit RGBA pixels, rows top-down (straight alpha).
Image state_image(Renderer& renderer, const State& s, const analysis::Analysis& a, const StatePicture& picture);

}  // namespace mg::render
