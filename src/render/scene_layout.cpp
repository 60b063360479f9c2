#include "render/scene_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/grain_colors.hpp"
#include "render/legend.hpp"
#include "render/polygon_grain.hpp"
#include "scene/geometry.hpp"

namespace mg::render {
namespace {

// Outline ring of a grain: its fill darkened to 50 %, 0.07 d wide (0.9 to 3.5 px), so that
// touching grains of one colour keep a visible seam of two rings.
constexpr double kOutlineWidth_d = 0.07;
constexpr float kOutlineDarkening = 0.5f;

// Distance from a point to an axis-aligned box (0 inside).
double distance_to_box(double px, double py, const Rect& r) {
  const double dx = std::max({r.x - px, 0.0, px - r.right()});
  const double dy = std::max({r.y - py, 0.0, py - r.bottom()});
  return std::hypot(dx, dy);
}

std::vector<int> visible_grains(const State& s, const RenderOptions& o) {
  std::vector<int> ids;
  if (o.subset.empty()) {
    ids.resize(s.grains.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
    return ids;
  }
  for (int i : o.subset)
    if (i < 0 || static_cast<std::size_t>(i) >= s.grains.size())
      throw std::invalid_argument("RenderOptions::subset names grain " + std::to_string(i) +
                                  " of " + std::to_string(s.grains.size()));
  return o.subset;
}

void add_arena(DrawList& out, const Arena& arena, const WorldView& view, float min_line_px) {
  std::vector<SolidVertex> floor;
  const Rgba floor_color = palette::arena_floor();
  for (int i = 0; i < arena.sides; ++i) {
    const auto v = arena.vertex(i);
    floor.push_back({static_cast<float>(view.to_x_px(v.x)), static_cast<float>(view.to_y_px(v.y)), floor_color});
  }
  out.add_convex_polygon(floor);
  const float hw = std::max(static_cast<float>(std::clamp(0.07 * view.px_per_d, 0.8, 4.0)), 0.5f * min_line_px);
  for (int i = 0; i < arena.sides; ++i) {
    const SolidVertex& a = floor[static_cast<std::size_t>(i)];
    const SolidVertex& b = floor[static_cast<std::size_t>((i + 1) % arena.sides)];
    out.add_segment({a.x_px, a.y_px, b.x_px, b.y_px, palette::arena_wall(), hw});
  }
}

// Grain bodies, or (markers_only) just their dipole signs over a transparent body: the
// overlay that keeps the signs readable above the contact network.
struct Marks {
  bool signs = false, headings = false;
};

void add_grains(DrawList& out, const State& s, const std::vector<int>& ids,
                const std::vector<Rgba>& fills, Marks marks, bool markers_only, const WorldView& view) {
  const double scale = view.px_per_d;
  const float outline_px = static_cast<float>(std::clamp(kOutlineWidth_d * scale, 0.9, 3.5));
  for (int i : ids) {
    const Grain& g = s.grains[static_cast<std::size_t>(i)];
    GrainInstance inst;
    inst.x_px = static_cast<float>(view.to_x_px(g.x_d));
    inst.y_px = static_cast<float>(view.to_y_px(g.y_d));
    inst.angle_rad = static_cast<float>(WorldView::to_screen_angle(g.angle_rad));
    inst.fill = fills[static_cast<std::size_t>(i)];
    inst.outline = darker(inst.fill, kOutlineDarkening);
    if (markers_only) inst.fill.a = inst.outline.a = 0;
    inst.outline_px = outline_px;
    inst.marker = marks.signs ? static_cast<float>(g.mu > 0 ? 1 : g.mu < 0 ? -1 : 0) : 0.0f;
    inst.heading = marks.headings ? 1.0f : 0.0f;
    if (g.shape.is_disk()) {
      inst.size_px = static_cast<float>(g.shape.circumradius_d() * scale);
      out.add_disk(inst);
    } else if (g.shape.is_regular() && g.shape.sides() == 3) {
      inst.size_px = static_cast<float>(g.shape.circumradius_d() * scale);
      out.add_triangle(inst);
    } else {
      add_polygon_grain(out, g.shape, inst, scale);
    }
  }
}

void add_contacts(DrawList& out, const State& s, const analysis::Analysis& a,
                  const std::vector<int>& ids, const WorldView& view, float min_line_px) {
  std::vector<char> shown(s.grains.size(), 0);
  for (int i : ids) shown[static_cast<std::size_t>(i)] = 1;
  const float hw = std::max(static_cast<float>(std::clamp(0.045 * view.px_per_d, 0.6, 1.8)), 0.5f * min_line_px);
  const Rgba ink = with_alpha(palette::ink(), 0.85f);
  for (auto [i, j] : a.graph.edges) {
    if (!shown[static_cast<std::size_t>(i)] || !shown[static_cast<std::size_t>(j)]) continue;
    const Grain& p = s.grains[static_cast<std::size_t>(i)];
    const Grain& q = s.grains[static_cast<std::size_t>(j)];
    out.add_segment({static_cast<float>(view.to_x_px(p.x_d)), static_cast<float>(view.to_y_px(p.y_d)),
                     static_cast<float>(view.to_x_px(q.x_d)), static_cast<float>(view.to_y_px(q.y_d)),
                     ink, hw});
  }
}

}  // namespace

std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(text.substr(start, nl - start));
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

float cell_text_px(const Rect& cell, double font_scale) {
  return static_cast<float>(std::max(11.0, 0.026 * std::min(cell.w, cell.h)) * font_scale);
}

WorldView add_scene(DrawList& out, FontAtlas& fonts, const State& s, const analysis::Analysis* a,
                    const RenderOptions& o, const Rect& cell) {
  if (o.contacts && !a) throw std::invalid_argument("the contact overlay needs an Analysis");
  const float text_px = std::max(cell_text_px(cell, o.font_scale), o.min_text_px);
  const float margin = std::max(4.0f, 0.03f * std::min(cell.w, cell.h));

  // Title band at the top.
  TextStyle title;
  title.size_px = 1.2f * text_px;
  title.face = FontFace::Bold;
  float title_band = 0;
  if (!o.title.empty()) title_band = std::round(fonts.line_height(title));

  // A caption of several lines (one broken to fit a small cell) is set in a band beneath the
  // world, across the cell; a caption of one line takes the bottom-right corner.
  TextStyle caption;
  caption.size_px = text_px;
  caption.color = palette::muted_ink();
  caption.align = Align::Right;
  const std::vector<std::string> caption_lines = text_lines(o.caption);
  const float caption_band =
      caption_lines.size() > 1 ? std::round(static_cast<float>(caption_lines.size()) * fonts.line_height(caption)) : 0;

  // What is shown: the window or the whole arena (wall included).
  double cx_d = 0, cy_d = 0, half_d = s.arena.circumradius_d + 0.15;
  if (o.window) cx_d = o.window->center_x_d, cy_d = o.window->center_y_d, half_d = o.window->half_extent_d;
  const Rect avail{cell.x + margin, cell.y + margin + title_band, cell.w - 2 * margin,
                   cell.h - 2 * margin - title_band - caption_band};
  WorldView view = fit_view(avail, cx_d, cy_d, half_d);

  // Corner boxes: legend top right, scale bar bottom left, caption bottom right.
  std::vector<Rect> corners;
  BoxSize legend{};
  float legend_y = cell.y + margin;
  if (o.legend) {
    legend = add_legend(nullptr, fonts, s, a, o, 0, 0, text_px);
    // Beside the title when both fit on the top line, else beneath it.
    if (!o.title.empty() && fonts.measure(o.title, title) + legend.w + 3 * margin > cell.w) legend_y += title_band;
    corners.push_back({cell.right() - margin - legend.w, legend_y, legend.w, legend.h});
  }
  if (caption_lines.size() == 1) {
    const float w = fonts.measure(caption_lines[0], caption), h = fonts.line_height(caption);
    corners.push_back({cell.right() - margin - w, cell.bottom() - margin - h, w, h});
  }
  // Shrink the view until the arena's circle clears every corner box.
  if (o.scale_bar) {
    const BoxSize bar = add_scale_bar(nullptr, fonts, view.px_per_d, 0, 0, text_px);
    corners.push_back({cell.x + margin, cell.bottom() - margin - bar.h, bar.w, bar.h});
  }
  const double gap = 0.5 * text_px;
  for (int iter = 0; iter < 40; ++iter) {
    const double radius_px = (o.window ? half_d : s.arena.circumradius_d) * view.px_per_d;
    bool clear = true;
    for (const Rect& r : corners)
      if (distance_to_box(view.center_x_px, view.center_y_px, r) < radius_px + gap) clear = false;
    if (clear) break;
    view.px_per_d *= 0.97;
  }

  // The world is clipped to the available box (a zoomed window cuts grains at its edge).
  out.set_clip(o.window ? avail : cell);
  if (o.arena) add_arena(out, s.arena, view, o.min_line_px);
  const std::vector<int> ids = visible_grains(s, o);
  const std::vector<Rgba> fills = grain_fill_colors(s, a, o);
  // Marks need a disk of at least 5 px radius to be read.
  const bool big_enough = geometry::kDiskRadius_d * view.px_per_d >= 5.0;
  const Marks marks{o.dipole_markers && big_enough, o.headings && big_enough};
  const bool any_marks = marks.signs || marks.headings;
  add_grains(out, s, ids, fills, o.contacts ? Marks{} : marks, false, view);
  if (o.contacts) {
    add_contacts(out, s, *a, ids, view, o.min_line_px);
    if (any_marks) add_grains(out, s, ids, fills, marks, true, view);
  }
  out.reset_clip();

  if (!o.title.empty())
    fonts.add_text(out, o.title, cell.x + margin, cell.y + margin + fonts.cap_height(title), title);
  if (o.legend) add_legend(&out, fonts, s, a, o, cell.right() - margin - legend.w, legend_y, text_px);
  // One line bottom right; several centred beneath the world, the last at the bottom.
  if (caption_lines.size() > 1) caption.align = Align::Center;
  const float caption_x = caption_lines.size() > 1 ? static_cast<float>(view.center_x_px) : cell.right() - margin;
  for (std::size_t k = 0; k < caption_lines.size(); ++k)
    fonts.add_text(out, caption_lines[k], caption_x,
                   cell.bottom() - margin - static_cast<float>(caption_lines.size() - 1 - k) * fonts.line_height(caption),
                   caption);
  if (o.scale_bar) add_scale_bar(&out, fonts, view.px_per_d, cell.x + margin, cell.bottom() - margin, text_px);
  return view;
}

}  // namespace mg::render
