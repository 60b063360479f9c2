#pragma once
// The colour key of a colour mode (type swatches, cluster palette, degree colour bar) and
// the scale bar, as draw-list items. GL-free.

#include "analysis/analysis.hpp"
#include "render/draw_list.hpp"
#include "render/font_atlas.hpp"
#include "render/render_options.hpp"
#include "scene/state.hpp"

namespace mg::render {

struct BoxSize {
  float w = 0, h = 0;
};


// Draws the legend of options.color with its top-left corner at (x, y), text of `text_px`,
// into `out` (nullptr: only measures). Returns its size. Without counts (panels, where
// cells differ), the type key reads "type 1  +μ₁" with a disk and a triangle swatch and
// the cluster key gives no numbers.
BoxSize add_legend(DrawList* out, FontAtlas& fonts, const State& s, const analysis::Analysis* a,
                   const RenderOptions& options, float x_px, float y_px, float text_px,
                   bool with_counts = true);
// Adds `g` to `key` unless a grain of its type and shape is there already: the state a key
// without counts is given (a panel's or a gallery's), one grain of each (type, shape) drawn,
// so that it shows each type in the shapes present and no other.
void add_key_grain(State& key, const Grain& g);

// A scale bar of the largest of 1, 2, 5, 10 d that stays short (1 d whenever d is at least
// 12 px), labelled "d" or "5 d" beneath; its bottom-left corner at (x, y).
BoxSize add_scale_bar(DrawList* out, FontAtlas& fonts, double px_per_d, float x_px, float y_px,
                      float text_px);

}  // namespace mg::render
