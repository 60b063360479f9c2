#pragma once
// Labelled grids of states, like the paper's Figs. 1 and 2: a title, column labels on top,
// row labels on the left, one rendered state per cell, a shared colour key and a scale bar.
// All cells are drawn in one pass into one canvas.

#include <string>
#include <vector>

#include "analysis/analysis.hpp"
#include "render/draw_list.hpp"
#include "render/gl/renderer.hpp"

namespace mg::render {

struct PanelSpec {
  std::string title;                        // e.g. "μ₁/μ₂ = 1"
  std::vector<std::string> row_labels;      // e.g. DD, TT, DT, TD
  std::vector<std::string> column_labels;   // e.g. "φ₁/φ₂ = 0.053"
  int cell_px = 440;                        // side of a square cell
  // Text of the cells' captions relative to a lone picture of the cell's size (readable
  // at print size: 1.5 gives 17 px at cell_px 440); labels and key scale with
  // cell_options.font_scale.
  double cell_caption_scale = 1.5;
  RenderOptions cell_options;               // colour mode, contacts, markers (legend, title ignored)
};

struct PanelCell {
  const State* state = nullptr;             // null: the cell says its caption ("not run"), or "no state"
  const analysis::Analysis* analysis = nullptr;
  std::string caption;                      // bottom right of the cell, e.g. "t = 600 s"
};

// Text size of a page's labels (panel and gallery): 5 % of a cell's side, at least 12 px,
// times the options' font_scale, and never below their min_text_px (print size); titles are
// 1.35 times it.
float page_label_px(int cell_px, const RenderOptions& cell_options);

struct Canvas {
  DrawList list;
  int width = 0, height = 0;
};

// The panel's draw list; `cells` row-major, rows x columns of the labels (InputError when
// the counts disagree).
Canvas layout_panel(FontAtlas& fonts, const PanelSpec& spec, const std::vector<PanelCell>& cells);
Image render_panel(Renderer& renderer, const PanelSpec& spec, const std::vector<PanelCell>& cells);

}  // namespace mg::render
