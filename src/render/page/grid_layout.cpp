#include "render/page/grid_layout.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "render/legend.hpp"
#include "render/page/text_fit.hpp"
#include "render/scene_layout.hpp"

namespace mg::render {
namespace {
constexpr float kFill = 0.9f;       // the most of a cell's width a label or caption takes
constexpr float kMinTextPx = 8.0f;  // labels shrink to fit their cell, not below this (nor below min_text_px)
}  // namespace

float page_label_px(int cell_px, const RenderOptions& cell_options) {
  const float scaled =
      std::max(12.0f, 0.05f * static_cast<float>(cell_px)) * static_cast<float>(cell_options.font_scale);
  return std::max(scaled, cell_options.min_text_px);
}

Canvas layout_panel(FontAtlas& fonts, const PanelSpec& spec, const std::vector<PanelCell>& cells) {
  const int rows = static_cast<int>(spec.row_labels.size());
  const int cols = static_cast<int>(spec.column_labels.size());
  if (rows == 0 || cols == 0 || static_cast<int>(cells.size()) != rows * cols)
    throw InputError("panel: " + std::to_string(cells.size()) + " cells for " + std::to_string(rows) +
                     " rows x " + std::to_string(cols) + " columns");
  const float cell = static_cast<float>(spec.cell_px);
  const float min_text = std::max(kMinTextPx, spec.cell_options.min_text_px);
  const float label_px = page_label_px(spec.cell_px, spec.cell_options);
  const float pad = std::round(0.6f * label_px);

  TextStyle title;
  title.size_px = 1.35f * label_px;
  title.face = FontFace::Bold;
  title.align = Align::Center;
  TextStyle col_style;
  col_style.size_px = label_px;
  col_style.align = Align::Center;
  // Column labels as long as "base friction = coulomb" shrink to fit their cells.
  float widest = 0;
  for (const auto& l : spec.column_labels) widest = std::max(widest, fonts.measure(l, col_style));
  if (widest > kFill * cell) col_style.size_px = std::max(min_text, label_px * kFill * cell / widest);
  TextStyle row_style;
  row_style.size_px = 1.1f * label_px;
  row_style.face = FontFace::Bold;
  row_style.align = Align::Right;

  float row_label_w = 0;
  for (const auto& l : spec.row_labels) row_label_w = std::max(row_label_w, fonts.measure(l, row_style));
  const float left = std::round(pad + row_label_w + pad);
  const float title_h = spec.title.empty() ? 0.0f : std::round(fonts.line_height(title) + pad);
  const float col_h = std::round(fonts.line_height(col_style) + 0.3f * pad);
  const float top = std::round(pad + title_h + col_h);
  const float legend_text = std::max(0.85f * label_px, spec.cell_options.min_text_px);
  RenderOptions key = spec.cell_options;
  // The shared key shows each type in the shapes it has in some cell: a grain of each
  // (type, shape) that occurs, from all cells (a disks-only panel shows no triangles).
  State shapes_present;
  for (const auto& c : cells)
    if (c.state)
      for (const Grain& g : c.state->grains) add_key_grain(shapes_present, g);
  const BoxSize legend = add_legend(nullptr, fonts, shapes_present, nullptr, key, 0, 0, legend_text, false);
  const float bottom = std::round(pad + std::max(legend.h, 2.2f * legend_text) + pad);

  Canvas canvas;
  // A title wider than the grid widens the canvas.
  const float title_w = spec.title.empty() ? 0.0f : fonts.measure(spec.title, title) + 2 * pad;
  canvas.width = static_cast<int>(std::max(left + cols * cell + pad, std::round(title_w)));
  canvas.height = static_cast<int>(top + rows * cell + bottom);
  DrawList& out = canvas.list;
  const float grid_center_x = left + 0.5f * cols * cell;

  if (!spec.title.empty())
    fonts.add_text(out, spec.title, std::max(grid_center_x, 0.5f * title_w), pad + fonts.cap_height(title), title);
  for (int c = 0; c < cols; ++c)
    fonts.add_text(out, spec.column_labels[static_cast<std::size_t>(c)], left + (c + 0.5f) * cell,
                   top - 0.45f * col_h, col_style);
  for (int r = 0; r < rows; ++r)
    fonts.add_text(out, spec.row_labels[static_cast<std::size_t>(r)], left - pad,
                   top + (r + 0.5f) * cell + 0.5f * fonts.cap_height(row_style), row_style);

  RenderOptions cell_options = spec.cell_options;
  cell_options.legend = false;
  cell_options.scale_bar = false;
  cell_options.title.clear();
  cell_options.window.reset();
  double px_per_d = 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const PanelCell& pc = cells[static_cast<std::size_t>(r * cols + c)];
      const Rect box{left + c * cell, top + r * cell, cell, cell};
      if (!pc.state) {
        TextStyle missing = col_style;
        missing.color = palette::muted_ink();
        fonts.add_text(out, pc.caption.empty() ? "no state" : pc.caption, box.x + 0.5f * box.w,
                       box.y + 0.5f * box.h, missing);
        continue;
      }
      RenderOptions o = cell_options;
      o.caption = pc.caption;
      o.font_scale = cell_options.font_scale * spec.cell_caption_scale;
      // A caption wider than its cell (small cells of a large grid) is set smaller to fit,
      // and broken into lines when it is still too wide at the smallest size.
      TextStyle caption;
      caption.size_px = std::max(cell_text_px(box, o.font_scale), o.min_text_px);  // as add_scene sets it
      const float caption_w = fonts.measure(o.caption, caption);
      if (caption_w > kFill * cell) {
        const float shrink = std::max(min_text / caption.size_px, kFill * cell / caption_w);
        o.font_scale *= shrink;
        caption.size_px = std::max(cell_text_px(box, o.font_scale), o.min_text_px);
        o.caption = joined_lines(wrap_text(fonts, o.caption, caption, kFill * cell));
      }
      const WorldView v = add_scene(out, fonts, *pc.state, pc.analysis, o, box);
      px_per_d = v.px_per_d;
    }

  // Shared key (left) and scale bar (right) beneath the grid.
  add_legend(&out, fonts, shapes_present, nullptr, key, left, top + rows * cell + pad, legend_text, false);
  if (px_per_d > 0) {
    const BoxSize bar = add_scale_bar(nullptr, fonts, px_per_d, 0, 0, legend_text);
    add_scale_bar(&out, fonts, px_per_d, left + cols * cell - bar.w, top + rows * cell + pad + bar.h,
                  legend_text);
  }
  return canvas;
}

Image render_panel(Renderer& renderer, const PanelSpec& spec, const std::vector<PanelCell>& cells) {
  const Canvas canvas = layout_panel(renderer.fonts(), spec, cells);
  return renderer.draw(canvas.list, canvas.width, canvas.height, spec.cell_options.background);
}

}  // namespace mg::render
