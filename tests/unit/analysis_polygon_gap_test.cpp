// Surface gaps between any two convex grains (analysis/surface_gap.cpp) against an
// independent computation: the Minkowski difference A - B as the convex hull (Andrew's
// monotone chain) of all vertex differences. Its signed distance from the origin is the
// gap: the distance to the hull when the origin lies outside (the grains are apart), minus
// the distance to the nearest hull edge when inside (the penetration depth). A disk of
// radius r subtracts r. Random pairs of disks, regular and irregular polygons of random
// sizes, placed near contact; agreement within 1e-9 d.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/contact_graph.hpp"
#include "core/rng.hpp"

using namespace mg;
using geometry::Vec2;

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;  // counter-clockwise
}

// Signed distance from the origin to a convex counter-clockwise polygon: + outside, - inside.
double signed_distance_to_origin(const std::vector<Vec2>& h) {
  const std::size_t n = h.size();
  bool inside = true;
  double edge_min = 1e300, boundary = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = h[i], b = h[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const double left = cross(a, b, Vec2{}) / len;  // distance of the origin to the left of the edge line
    if (left < 0) inside = false;
    edge_min = std::min(edge_min, left);
    const double t = std::clamp(-((a.x) * (b.x - a.x) + (a.y) * (b.y - a.y)) / (len * len), 0.0, 1.0);
    boundary = std::min(boundary, std::hypot(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)));
  }
  return inside ? -edge_min : boundary;
}

// The grain's outline as points: its world vertices, or for a disk its centre alone.
std::vector<Vec2> outline(const Grain& g) {
  std::array<Vec2, kMaxPolygonVertices> v{};
  const int n = geometry::world_vertices(g.shape, g.x_d, g.y_d, g.angle_rad, v);
  if (n == 0) return {Vec2{g.x_d, g.y_d}};
  return {v.begin(), v.begin() + n};
}

double independent_gap(const Grain& a, const Grain& b) {
  const std::vector<Vec2> pa = outline(a), pb = outline(b);
  const double radii = (a.shape.is_disk() ? a.shape.circumradius_d() : 0) + (b.shape.is_disk() ? b.shape.circumradius_d() : 0);
  if (pa.size() == 1 && pb.size() == 1) return std::hypot(pa[0].x - pb[0].x, pa[0].y - pb[0].y) - radii;
  std::vector<Vec2> diff;
  for (const Vec2& p : pa)
    for (const Vec2& q : pb) diff.push_back({p.x - q.x, p.y - q.y});
  return signed_distance_to_origin(convex_hull(diff)) - radii;
}

Shape random_shape(Rng& rng) {
  const int kind = static_cast<int>(rng.uniform(0, 3));
  const double size = rng.uniform(0.5, 1.6);
  if (kind == 0) return Shape::disk(size);
  if (kind == 1) return Shape::regular(3 + static_cast<int>(rng.uniform(0, 6)), size);
  // An irregular convex polygon: 3 to 8 sorted angles on an ellipse.
  const int n = 3 + static_cast<int>(rng.uniform(0, 6));
  while (true) {
    std::vector<double> angle;
    for (int j = 0; j < n; ++j) angle.push_back(rng.uniform(0, 2 * units::kPi));
    std::sort(angle.begin(), angle.end());
    std::vector<Vec2> v;
    for (double t : angle) v.push_back({size * 0.6 * std::cos(t), size * 0.4 * std::sin(t)});
    if (polygon_problem(v).empty()) {
      const Shape s = Shape::polygon(v);
      if (s.inradius_d() > 0.05) return s;
    }
  }
}

}  // namespace

// 4000 random pairs at centre distances around contact (apart, touching, overlapping).
TEST(PolygonGaps, AnyPairOfConvexGrainsMatchesTheMinkowskiDifferenceWithin1e9) {
  Rng rng(2024);
  int apart = 0, overlapping = 0;
  for (int k = 0; k < 4000; ++k) {
    Grain a, b;
    a.shape = random_shape(rng);
    b.shape = random_shape(rng);
    a.angle_rad = rng.uniform(-units::kPi, units::kPi);
    b.angle_rad = rng.uniform(-units::kPi, units::kPi);
    a.x_d = rng.uniform(-1, 1), a.y_d = rng.uniform(-1, 1);
    const double reach = a.shape.circumradius_d() + b.shape.circumradius_d();
    const double dir = rng.uniform(0, 2 * units::kPi), dist = rng.uniform(0.3, 1.1) * reach;
    b.x_d = a.x_d + dist * std::cos(dir), b.y_d = a.y_d + dist * std::sin(dir);
    const double gap = analysis::surface_gap_d(a, b), expected = independent_gap(a, b);
    ASSERT_NEAR(gap, expected, 1e-9) << shape_name(a.shape) << " / " << shape_name(b.shape) << " pair " << k;
    EXPECT_NEAR(analysis::surface_gap_d(b, a), gap, 1e-12);
    (gap > 0 ? apart : overlapping)++;
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(overlapping, 500);
}
