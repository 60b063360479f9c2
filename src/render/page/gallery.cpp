#include "render/page/gallery.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "render/legend.hpp"
#include "render/page/text_fit.hpp"
#include "render/scene_layout.hpp"
#include "scene/geometry.hpp"

namespace mg::render {

ViewWindow cluster_window(const State& s, const analysis::Cluster& c) {
  ViewWindow w;
  if (c.members.empty()) return w;
  double cx = 0, cy = 0;
  for (int i : c.members) {
    cx += s.grains[static_cast<std::size_t>(i)].x_d;
    cy += s.grains[static_cast<std::size_t>(i)].y_d;
  }
  cx /= static_cast<double>(c.members.size());
  cy /= static_cast<double>(c.members.size());
  double half = 0;
  for (int i : c.members) {
    const Grain& g = s.grains[static_cast<std::size_t>(i)];
    const double reach = g.shape.circumradius_d();
    half = std::max({half, std::abs(g.x_d - cx) + reach, std::abs(g.y_d - cy) + reach});
  }
  w.center_x_d = cx;
  w.center_y_d = cy;
  w.half_extent_d = half + 1.0;
  return w;
}

Canvas layout_gallery(FontAtlas& fonts, const GallerySpec& spec, const std::vector<GalleryItem>& items) {
  if (items.empty()) throw InputError("gallery: no clusters to show");
  const int cols = std::max(1, std::min(spec.columns, static_cast<int>(items.size())));
  const int rows = (static_cast<int>(items.size()) + cols - 1) / cols;
  const float cell = static_cast<float>(spec.cell_px);
  const float min_text = spec.cell_options.min_text_px;  // at print size; 0: none
  const float label_px = page_label_px(spec.cell_px, spec.cell_options);
  const float pad = std::round(0.8f * label_px);
  TextStyle title;
  title.size_px = 1.35f * label_px;
  title.face = FontFace::Bold;
  title.align = Align::Center;
  TextStyle caption;
  caption.size_px = label_px;
  caption.face = FontFace::Bold;
  caption.align = Align::Center;
  TextStyle detail;
  detail.size_px = std::max(0.85f * label_px, min_text);
  detail.color = palette::muted_ink();
  detail.align = Align::Center;

  // Captions and detail lines broken to fit their cell; the most lines any item has.
  const float fit_w = 0.95f * cell;
  std::vector<std::vector<std::string>> caption_lines, detail_lines;
  std::size_t most_captions = 1, most_details = 0;
  // The key beneath the grid shows each type in the shapes the clusters drawn have.
  State shapes_drawn;
  for (const GalleryItem& it : items) {
    caption_lines.push_back(wrap_text(fonts, it.caption, caption, fit_w));
    detail_lines.push_back(wrap_text(fonts, it.detail, detail, fit_w));
    most_captions = std::max(most_captions, caption_lines.back().size());
    most_details = std::max(most_details, detail_lines.back().size());
    if (!it.state || !it.analysis || it.cluster < 0) continue;
    if (static_cast<std::size_t>(it.cluster) >= it.analysis->clusters.size())
      throw InputError("gallery: an item names cluster " + std::to_string(it.cluster) + " of " +
                       std::to_string(it.analysis->clusters.size()));
    for (int i : it.analysis->clusters[static_cast<std::size_t>(it.cluster)].members)
      add_key_grain(shapes_drawn, it.state->grains[static_cast<std::size_t>(i)]);
  }
  if (shapes_drawn.grains.empty()) throw InputError("gallery: no clusters to show");
  const float title_h = spec.title.empty() ? 0.0f : std::round(fonts.line_height(title) + pad);
  const float caption_h = std::round(static_cast<float>(most_captions) * fonts.line_height(caption) +
                                     static_cast<float>(most_details) * fonts.line_height(detail) + 0.5f * pad);
  const float pitch_x = cell + pad, pitch_y = cell + caption_h + pad;
  RenderOptions key = spec.cell_options;
  const float key_text = detail.size_px;
  const BoxSize legend = add_legend(nullptr, fonts, shapes_drawn, nullptr, key, 0, 0, key_text, false);
  Canvas canvas;
  canvas.width = static_cast<int>(pad + cols * pitch_x);
  canvas.height = static_cast<int>(pad + title_h + rows * pitch_y + legend.h + pad);
  DrawList& out = canvas.list;
  if (!spec.title.empty()) fonts.add_text(out, spec.title, 0.5f * canvas.width, pad + fonts.cap_height(title), title);

  for (std::size_t k = 0; k < items.size(); ++k) {
    const GalleryItem& it = items[k];
    const int r = static_cast<int>(k) / cols, c = static_cast<int>(k) % cols;
    const Rect box{pad + c * pitch_x, pad + title_h + r * pitch_y, cell, cell};
    out.add_rect(box, palette::arena_floor());
    float base = box.bottom() + 0.4f * pad + fonts.cap_height(caption);
    for (std::size_t l = 0; l < caption_lines[k].size(); ++l)
      fonts.add_text(out, caption_lines[k][l], box.x + 0.5f * cell, base += (l ? fonts.line_height(caption) : 0), caption);
    if (!it.state || !it.analysis || it.cluster < 0) {  // none found: the cell says so
      float y = box.y + 0.5f * cell;
      for (const std::string& line : detail_lines[k]) {
        fonts.add_text(out, line, box.x + 0.5f * cell, y, detail);
        y += fonts.line_height(detail);
      }
      continue;
    }
    const analysis::Cluster& cl = it.analysis->clusters[static_cast<std::size_t>(it.cluster)];
    RenderOptions o = spec.cell_options;
    o.legend = false;
    o.arena = false;
    o.title.clear();
    o.caption.clear();
    o.scale_bar = true;
    o.subset = cl.members;
    o.window = cluster_window(*it.state, cl);  // each cluster zoomed to its cell
    add_scene(out, fonts, *it.state, it.analysis, o, box);
    float y = base;
    for (const std::string& line : detail_lines[k])
      fonts.add_text(out, line, box.x + 0.5f * cell, y += fonts.line_height(detail), detail);
  }
  add_legend(&out, fonts, shapes_drawn, nullptr, key, pad, pad + title_h + rows * pitch_y, key_text, false);
  return canvas;
}

Image render_gallery(Renderer& renderer, const GallerySpec& spec, const std::vector<GalleryItem>& items) {
  const Canvas canvas = layout_gallery(renderer.fonts(), spec, items);
  return renderer.draw(canvas.list, canvas.width, canvas.height, spec.cell_options.background);
}

}  // namespace mg::render
