// Surface-to-surface gap between two grains (contact_graph.hpp, docs/analysis.md "Gap").
// Disks have radius 0.5 d; triangles are the equilateral triangles of
// mg::geometry::triangle_vertices. Every length here is in units of d.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "analysis/contact_graph.hpp"

namespace mg::analysis {
namespace {

using geometry::Vec2;
using Tri = std::array<Vec2, 3>;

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

// Unit outward normal of edge (v[i], v[i+1]); triangle_vertices winds counter-clockwise.
Vec2 outward_normal(const Tri& v, int i) {
  const Vec2 e = sub(v[(i + 1) % 3], v[i]);
  const double len = std::sqrt(dot(e, e));
  return {e.y / len, -e.x / len};
}

// Signed distance from p to the triangle: positive outside (Euclidean distance to the
// boundary), negative inside (minus the distance to the nearest edge).
double point_triangle_signed_distance(Vec2 p, const Tri& v) {
  double max_edge_offset = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) max_edge_offset = std::max(max_edge_offset, dot(outward_normal(v, i), sub(p, v[i])));
  if (max_edge_offset <= 0) return max_edge_offset;  // inside: nearest edge line is the boundary
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) best = std::min(best, point_segment_distance(p, v[i], v[(i + 1) % 3]));
  return best;
}

// Separating-axis overlap of two triangles along `axis`: > 0 means the projections overlap
// by that much, <= 0 that the axis separates them by minus that much.
double projection_overlap(const Tri& a, const Tri& b, Vec2 axis) {
  double amin = std::numeric_limits<double>::infinity(), amax = -amin, bmin = amin, bmax = -amin;
  for (const Vec2& p : a) { amin = std::min(amin, dot(p, axis)); amax = std::max(amax, dot(p, axis)); }
  for (const Vec2& p : b) { bmin = std::min(bmin, dot(p, axis)); bmax = std::max(bmax, dot(p, axis)); }
  return std::min(amax - bmin, bmax - amin);
}

// Gap between two triangles: the exact Euclidean distance when they are apart; when they
// intersect, minus the smallest overlap over the six edge normals (the penetration depth
// of the separating-axis test, which for convex polygons is the minimum translation).
double triangle_triangle_gap(const Tri& a, const Tri& b) {
  double min_overlap = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    min_overlap = std::min(min_overlap, projection_overlap(a, b, outward_normal(a, i)));
    min_overlap = std::min(min_overlap, projection_overlap(a, b, outward_normal(b, i)));
  }
  if (min_overlap > 0) return -min_overlap;
  // Disjoint convex polygons: the closest pair involves a vertex of one and an edge of the other.
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      best = std::min(best, point_segment_distance(a[i], b[j], b[(j + 1) % 3]));
      best = std::min(best, point_segment_distance(b[i], a[j], a[(j + 1) % 3]));
    }
  }
  return best;
}

Tri vertices(const Grain& g) { return geometry::triangle_vertices(g.x_d, g.y_d, g.angle_rad); }

}  // namespace

double surface_gap_d(const Grain& a, const Grain& b) {
  const bool a_disk = a.shape == Shape::Disk, b_disk = b.shape == Shape::Disk;
  if (a_disk && b_disk) {
    return std::hypot(a.x_d - b.x_d, a.y_d - b.y_d) - 2.0 * geometry::kDiskRadius_d;
  }
  if (a_disk != b_disk) {
    const Grain& disk = a_disk ? a : b;
    const Grain& tri = a_disk ? b : a;
    return point_triangle_signed_distance({disk.x_d, disk.y_d}, vertices(tri)) - geometry::kDiskRadius_d;
  }
  return triangle_triangle_gap(vertices(a), vertices(b));
}

bool grains_touch(const Grain& a, const Grain& b, double gap_tolerance_d) {
  const double reach = geometry::bounding_radius_d(a.shape) + geometry::bounding_radius_d(b.shape) + gap_tolerance_d;
  const double dx = a.x_d - b.x_d, dy = a.y_d - b.y_d;
  if (dx * dx + dy * dy > reach * reach) return false;
  return surface_gap_d(a, b) <= gap_tolerance_d;
}

}  // namespace mg::analysis
