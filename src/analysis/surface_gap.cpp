// Surface-to-surface gap between two grains (contact_graph.hpp, docs/analysis.md "Gap"), for
// any pair of disks and convex polygons (scene/shape.hpp: polygons wind counter-clockwise,
// their world vertices from geometry::world_vertices). Every length here is in units of d.

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <limits>

#include "analysis/contact_graph.hpp"

namespace mg::analysis {
namespace {

using geometry::Vec2;
// A polygon's world vertices: v[0..n).
struct Poly {
  std::array<Vec2, kMaxPolygonVertices> v;
  int n = 0;
};

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }

// Distance from p to the segment [a, b].
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = sub(b, a), ap = sub(p, a);
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  const Vec2 q{a.x + t * ab.x - p.x, a.y + t * ab.y - p.y};
  return std::sqrt(dot(q, q));
}

// Unit outward normal of edge (v[i], v[i+1]) of a counter-clockwise polygon.
Vec2 outward_normal(const Poly& p, int i) {
  const Vec2 e = sub(p.v[static_cast<std::size_t>((i + 1) % p.n)], p.v[static_cast<std::size_t>(i)]);
  const double len = std::sqrt(dot(e, e));
  return {e.y / len, -e.x / len};
}

// Signed distance from p to the polygon: positive outside (Euclidean distance to the
// boundary), negative inside (minus the distance to the nearest edge).
double point_polygon_signed_distance(Vec2 p, const Poly& v) {
  double max_edge_offset = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < v.n; ++i)
    max_edge_offset = std::max(max_edge_offset, dot(outward_normal(v, i), sub(p, v.v[static_cast<std::size_t>(i)])));
  if (max_edge_offset <= 0) return max_edge_offset;  // inside: nearest edge line is the boundary
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < v.n; ++i)
    best = std::min(best, point_segment_distance(p, v.v[static_cast<std::size_t>(i)],
                                                 v.v[static_cast<std::size_t>((i + 1) % v.n)]));
  return best;
}

// Separating-axis overlap of two polygons along `axis`: > 0 means the projections overlap
// by that much, <= 0 that the axis separates them by minus that much.
double projection_overlap(const Poly& a, const Poly& b, Vec2 axis) {
  auto extent = [&](const Poly& p) {  // [min, max] of the vertices' projections on axis
    std::pair<double, double> e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (int i = 0; i < p.n; ++i) {
      const double d = dot(p.v[static_cast<std::size_t>(i)], axis);
      e = {std::min(e.first, d), std::max(e.second, d)};
    }
    return e;
  };
  const auto [amin, amax] = extent(a);
  const auto [bmin, bmax] = extent(b);
  return std::min(amax - bmin, bmax - amin);
}

// Gap between two convex polygons: the exact Euclidean distance when they are apart; when
// they intersect, minus the smallest overlap over the edge normals of both (the penetration
// depth of the separating-axis test, which for convex polygons is the minimum translation).
double polygon_polygon_gap(const Poly& a, const Poly& b) {
  double min_overlap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < a.n; ++i) min_overlap = std::min(min_overlap, projection_overlap(a, b, outward_normal(a, i)));
  for (int i = 0; i < b.n; ++i) min_overlap = std::min(min_overlap, projection_overlap(a, b, outward_normal(b, i)));
  if (min_overlap > 0) return -min_overlap;
  // Disjoint convex polygons: the closest pair involves a vertex of one and an edge of the other.
  auto vertex_to_edges = [](const Poly& p, const Poly& q) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < p.n; ++i)
      for (int j = 0; j < q.n; ++j)
        best = std::min(best, point_segment_distance(p.v[static_cast<std::size_t>(i)], q.v[static_cast<std::size_t>(j)],
                                                     q.v[static_cast<std::size_t>((j + 1) % q.n)]));
    return best;
  };
  return std::min(vertex_to_edges(a, b), vertex_to_edges(b, a));
}

Poly vertices(const Grain& g) {
  Poly p;
  p.n = geometry::world_vertices(g.shape, g.x_d, g.y_d, g.angle_rad, p.v);
  return p;
}

}  // namespace

double surface_gap_d(const Grain& a, const Grain& b) {
  const bool a_disk = a.shape.is_disk(), b_disk = b.shape.is_disk();
  if (a_disk && b_disk) {
    return std::hypot(a.x_d - b.x_d, a.y_d - b.y_d) - (a.shape.circumradius_d() + b.shape.circumradius_d());
  }
  if (a_disk != b_disk) {
    const Grain& disk = a_disk ? a : b;
    const Grain& poly = a_disk ? b : a;
    return point_polygon_signed_distance({disk.x_d, disk.y_d}, vertices(poly)) - disk.shape.circumradius_d();
  }
  return polygon_polygon_gap(vertices(a), vertices(b));
}

bool grains_touch(const Grain& a, const Grain& b, double gap_tolerance_d) {
  const double reach = a.shape.circumradius_d() + b.shape.circumradius_d() + gap_tolerance_d;
  const double dx = a.x_d - b.x_d, dy = a.y_d - b.y_d;
  if (dx * dx + dy * dy > reach * reach) return false;
  return surface_gap_d(a, b) <= gap_tolerance_d;
}

}  // namespace mg::analysis
