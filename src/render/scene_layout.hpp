#pragma once
// A state drawn into one cell of a canvas: the arena (floor and wall), the grains, the
// contact network, the legend, the scale bar, the title and the caption. GL-free.

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "render/draw_list.hpp"
#include "render/font_atlas.hpp"
#include "render/render_options.hpp"
#include "render/world_view.hpp"
#include "scene/state.hpp"

namespace mg::render {

// The lines of a text, split at '\n' (none for "").
std::vector<std::string> text_lines(const std::string& text);

// Text size of a cell's labels: 2.6 % of its smaller side, at least 11 px, times font_scale.
float cell_text_px(const Rect& cell, double font_scale);

// Appends the drawing of `s` inside `cell` to `out` and returns the world-to-pixel map used.
// `a` is needed for contacts and the cluster/degree modes (std::invalid_argument without).
WorldView add_scene(DrawList& out, FontAtlas& fonts, const State& s, const analysis::Analysis* a,
                    const RenderOptions& options, const Rect& cell);

}  // namespace mg::render
