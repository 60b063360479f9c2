#pragma once
// The picture a check compares: the final state drawn square, coloured by dipole type, with
// the arena and nothing else: no dipole markers (thin strokes that any cosmetic change of
// the renderer moves, and redundant with the type colour), no text (font rasterisation differs
// between FreeType versions), no legend, no scale bar (docs/check.md "The picture").

#include "analysis/analysis.hpp"
#include "core/units.hpp"
#include "render/image/image.hpp"
#include "render/render_options.hpp"
#include "render/gl/renderer.hpp"
#include "scene/state.hpp"

namespace mg::check {

// 4x multisampling, as the renderer's default: smooth edges that anti-aliasing detection
// recognises.
inline constexpr int kCheckMsaaSamples = 4;

render::RenderOptions check_render_options();

struct CheckPicture {
  render::Image image;
  double px_per_d = 0;           // the picture's scale
  double grain_area_px() const;  // pi/4 (px per d)^2: one grain, disk or triangle (same area)
};

// The scale at which `s` is drawn on a size x size picture.
double check_px_per_d(render::Renderer& r, const State& s, int size);

// `r` must be square (image_size_px on a side).
CheckPicture render_for_check(render::Renderer& r, const State& s, const analysis::Analysis& a);

}  // namespace mg::check
