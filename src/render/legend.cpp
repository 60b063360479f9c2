#include "render/legend.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/number_text.hpp"
#include "render/grain_colors.hpp"
#include "render/polygon_grain.hpp"
#include "scene/geometry.hpp"

namespace mg::render {
namespace {

TextStyle label_style(float text_px) {
  TextStyle t;
  t.size_px = text_px;
  t.color = palette::ink();
  return t;
}

// A grain-shaped swatch centred at (cx, cy) with the given diameter-ish size.
void add_swatch(DrawList& out, const Shape& shape, const Rgba& fill, float cx, float cy, float size_px,
                float marker, bool heading = false) {
  GrainInstance g;
  g.x_px = cx;
  g.y_px = cy;
  g.fill = fill;
  g.outline = darker(fill, 0.5f);
  g.outline_px = std::max(0.8f, 0.06f * size_px);
  g.marker = size_px >= 10 ? marker : 0;
  g.heading = size_px >= 10 && heading ? 1.0f : 0.0f;
  if (shape.is_disk()) {
    g.size_px = 0.5f * size_px;
    out.add_disk(g);
  } else if (shape.sides() > 3 || !shape.is_regular()) {
    // Vertex 0 up, at the size of a unit grain of its area.
    g.angle_rad = static_cast<float>(-units::kPi / 2);
    add_polygon_grain(out, shape, g, size_px / shape.equal_area_diameter_d());
  } else {
    // Vertex 0 up; the triangle's circumradius matches its area to a disk of size_px.
    g.size_px = static_cast<float>(geometry::kTriangleCircumradius_d) * size_px;
    g.y_px += 0.12f * size_px;
    g.angle_rad = static_cast<float>(-units::kPi / 2);
    out.add_triangle(g);
  }
}

// "type 1  +μ₁" and "type 2  −μ₂" for the paper's two types (type 1 not negative, type 2 not
// positive: dipoles switched off keep the paper's key); otherwise the type's moment in units
// of mu_2 ("type 3  +2μ₂", "type 4  no dipole").
bool papers_sign(int type, double mu) { return (type == 1 && mu >= 0) || (type == 2 && mu <= 0); }
std::string type_label(int type, double mu) {
  if (papers_sign(type, mu)) return type == 1 ? "type 1  +μ₁" : "type 2  −μ₂";
  const std::string t = "type " + std::to_string(type) + "  ";
  if (mu == 0) return t + "no dipole";
  return t + (mu > 0 ? "+" : "−") + (std::abs(mu) == 1 ? std::string() : ratio_text(std::abs(mu))) + "μ₂";
}

std::string count_text(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

void add_key_grain(State& key, const Grain& g) {
  if (std::none_of(key.grains.begin(), key.grains.end(),
                   [&](const Grain& h) { return h.type == g.type && h.shape == g.shape; }))
    key.grains.push_back(g);
}

BoxSize add_legend(DrawList* out, FontAtlas& fonts, const State& s, const analysis::Analysis* a,
                   const RenderOptions& options, float x, float y, float text_px, bool with_counts) {
  const TextStyle text = label_style(text_px);
  const float row_h = std::round(1.55f * text_px);
  const float swatch = std::round(1.05f * text_px);
  const float cap = fonts.cap_height(text);
  float width = 0, height = 0;
  // One row: a swatch area of `swatch_w` then a label, vertically centred on the row.
  auto row = [&](float swatch_w, const std::string& label, auto&& draw_swatch) {
    const float cy = y + height + 0.5f * row_h;
    if (out) {
      draw_swatch(x, cy);
      fonts.add_text(*out, label, x + swatch_w + 0.5f * text_px, cy + 0.5f * cap, text);
    }
    width = std::max(width, swatch_w + 0.5f * text_px + fonts.measure(label, text));
    height += row_h;
  };

  switch (options.color) {
    case ColorMode::Type: {
      int n_types = 2;
      for (const Grain& g : s.grains) n_types = std::max(n_types, g.type);
      for (int type = 1; type <= n_types; ++type) {
        // The shapes of this type, each with its count, disks first (then by sides and size).
        std::vector<std::pair<Shape, int>> shapes;
        double mu = 0;
        for (const Grain& g : s.grains) {
          if (g.type != type) continue;
          if (mu == 0) mu = g.mu;
          auto it = std::find_if(shapes.begin(), shapes.end(), [&](const auto& e) { return e.first == g.shape; });
          if (it == shapes.end()) shapes.push_back({g.shape, 1});
          else ++it->second;
        }
        // Without counts (a panel's shared key, given a grain of each type and shape present)
        // the shapes are shown, not numbered.
        if (shapes.empty()) continue;
        std::stable_sort(shapes.begin(), shapes.end(), [](const auto& a, const auto& b) {
          return a.first.sides() != b.first.sides() ? a.first.sides() < b.first.sides()
                                                    : a.first.circumradius_d() < b.first.circumradius_d();
        });
        std::string label = type_label(type, mu);
        if (with_counts) {
          label += "   ";
          for (std::size_t k = 0; k < shapes.size(); ++k) {
            const std::string name = shape_name(shapes[k].first);
            const bool named = name.rfind("polygon", 0) != 0;
            label += (k ? ", " : "") + std::to_string(shapes[k].second) + " " +
                     (named ? name : std::string("polygon")) + (shapes[k].second == 1 ? "" : "s");
          }
        }
        const Rgba fill = palette::type_color(type);
        const float sign = papers_sign(type, mu) ? (type == 1 ? 1.0f : -1.0f) : mu > 0 ? 1.0f : mu < 0 ? -1.0f : 0.0f;
        const float pitch = std::round(1.25f * swatch);
        row(pitch * static_cast<float>(shapes.size() - 1) + swatch, label, [&](float sx, float cy) {
          for (std::size_t k = 0; k < shapes.size(); ++k)
            add_swatch(*out, shapes[k].first, fill, sx + static_cast<float>(k) * pitch + 0.5f * swatch, cy, swatch,
                       options.dipole_markers ? sign : 0.0f,
                       options.headings);
        });
      }
      break;
    }
    case ColorMode::Cluster: {
      const analysis::ClusterCounts counts = a && with_counts ? analysis::cluster_counts(*a) : analysis::ClusterCounts{};
      const int clusters = counts.clusters, monomers = counts.monomers;
      const float dot = std::round(0.8f * swatch);
      const bool counted = a && with_counts;
      row(4 * dot, counted ? count_text(clusters, "cluster", "clusters") : std::string("clusters"),
          [&](float sx, float cy) {
            for (int k = 0; k < 4; ++k)
              add_swatch(*out, Shape::disk(), palette::cluster_color(k), sx + (k + 0.5f) * dot, cy,
                         0.92f * dot, 0);
          });
      row(4 * dot, counted ? count_text(monomers, "monomer", "monomers") : std::string("monomers"),
          [&](float sx, float cy) {
            add_swatch(*out, Shape::disk(), palette::monomer_color(), sx + 0.5f * dot, cy, 0.92f * dot, 0);
          });
      break;
    }
    case ColorMode::Degree: {
      // Title, then a bar of one box per degree 0..kMaxLegendDegree, numbers beneath.
      TextStyle title = text;
      const std::string heading = "contacts per grain";
      if (out) fonts.add_text(*out, heading, x, y + cap, title);
      width = fonts.measure(heading, title);
      height = std::round(cap + 0.6f * text_px);
      const int n = palette::kMaxLegendDegree + 1;
      const float box = std::round(1.5f * text_px);
      const float bar_h = std::round(0.9f * text_px);
      TextStyle num = text;
      num.size_px = std::max(0.85f * text_px, options.min_text_px);
      num.align = Align::Center;
      num.color = palette::muted_ink();
      for (int k = 0; k < n && out; ++k) {
        out->add_rect({x + k * box, y + height, box, bar_h}, palette::degree_color(k));
        const std::string label = k == n - 1 ? std::to_string(k) + "+" : std::to_string(k);
        fonts.add_text(*out, label, x + (k + 0.5f) * box, y + height + bar_h + 1.3f * fonts.cap_height(num) + 2,
                       num);
      }
      width = std::max(width, n * box);
      height += bar_h + 1.3f * fonts.cap_height(num) + 0.5f * text_px;
      break;
    }
  }
  return {width, height};
}

BoxSize add_scale_bar(DrawList* out, FontAtlas& fonts, double px_per_d, float x, float y,
                      float text_px) {
  int n = 1;
  for (int candidate : {1, 2, 5, 10}) {
    n = candidate;
    if (candidate * px_per_d >= 12) break;
  }
  const float len = static_cast<float>(n * px_per_d);
  TextStyle t = label_style(text_px);
  t.align = Align::Center;
  t.face = FontFace::Oblique;
  const std::string label = n == 1 ? "d" : std::to_string(n) + " d";
  const float cap = fonts.cap_height(t);
  const float tick = std::round(0.35f * text_px);
  const float hw = std::max(0.75f, 0.08f * text_px);
  const float label_w = fonts.measure(label, t);
  const float w = std::max(len, label_w);
  // Bar on top, label below it; the box's bottom at y.
  const float bar_y = y - cap - 0.5f * text_px - hw;
  if (out) {
    const float x0 = x + 0.5f * (w - len), x1 = x0 + len;
    const Rgba ink = palette::ink();
    out->add_segment({x0, bar_y, x1, bar_y, ink, hw});
    out->add_segment({x0, bar_y - tick, x0, bar_y + tick, ink, hw});
    out->add_segment({x1, bar_y - tick, x1, bar_y + tick, ink, hw});
    fonts.add_text(*out, label, x + 0.5f * w, y, t);
  }
  return {w, y - (bar_y - tick)};
}

}  // namespace mg::render
