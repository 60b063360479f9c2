// Polygon grains as filled triangles (polygon_grain.hpp).

#include "render/polygon_grain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace mg::render {
namespace {

// The outline in canvas pixels: body-frame vertices turned by the world angle (the screen
// angle negated, y down) and scaled.
std::vector<SolidVertex> canvas_outline(const std::array<geometry::Vec2, kMaxPolygonVertices>& v, int n,
                                        const GrainInstance& g, double px_per_d, const Rgba& color) {
  const double a = -g.angle_rad, c = std::cos(a), s = std::sin(a);
  std::vector<SolidVertex> out;
  for (int j = 0; j < n; ++j) {
    const geometry::Vec2 p = v[static_cast<std::size_t>(j)];
    const double x = c * p.x - s * p.y, y = s * p.x + c * p.y;
    out.push_back({static_cast<float>(g.x_px + x * px_per_d), static_cast<float>(g.y_px - y * px_per_d), color});
  }
  return out;
}

}  // namespace

void add_polygon_grain(DrawList& out, const Shape& shape, const GrainInstance& g, double px_per_d) {
  const int n = shape.sides();
  std::array<geometry::Vec2, kMaxPolygonVertices> v{};
  for (int j = 0; j < n; ++j) v[static_cast<std::size_t>(j)] = shape.vertex_d(j);
  out.add_convex_polygon(canvas_outline(v, n, g, px_per_d, g.outline));
  const double ring_d = std::min(g.outline_px / px_per_d, 0.5 * shape.inradius_d());
  out.add_convex_polygon(canvas_outline(geometry::inset_vertices(shape, ring_d), n, g, px_per_d, g.fill));
  const float luma = 0.299f * g.fill.r + 0.587f * g.fill.g + 0.114f * g.fill.b;
  // White on dark fills, near-black on light ones; opaque even over a transparent fill (the
  // marker-only overlay).
  const Rgba ink = luma > 0.62f ? Rgba{0.12f, 0.12f, 0.12f, 0.92f} : Rgba{1, 1, 1, 0.92f};
  if (g.heading > 0) {
    // The propulsion axis: a dot of radius 0.2 r_in, 0.6 r_in out along body +x (a 12-gon).
    const double r = 0.2 * shape.inradius_d() * px_per_d, out_px = 0.6 * shape.inradius_d() * px_per_d;
    const double cx = g.x_px + out_px * std::cos(g.angle_rad), cy = g.y_px + out_px * std::sin(g.angle_rad);
    std::vector<SolidVertex> dot;
    for (int k = 0; k < 12; ++k)
      dot.push_back({static_cast<float>(cx + r * std::cos(units::kPi * k / 6)),
                     static_cast<float>(cy + r * std::sin(units::kPi * k / 6)), ink});
    out.add_convex_polygon(dot);
  }
  if (g.marker == 0) return;
  // The sign, as the grain shader draws it: a bar of half length 0.5 r_in, 0.17 of it thick.
  const float half = static_cast<float>(0.5 * shape.inradius_d() * px_per_d);
  const float thick = std::max(0.17f * half, 0.6f);
  out.add_rect({g.x_px - half, g.y_px - thick, 2 * half, 2 * thick}, ink);
  if (g.marker > 0) out.add_rect({g.x_px - thick, g.y_px - half, 2 * thick, 2 * half}, ink);
}

}  // namespace mg::render
