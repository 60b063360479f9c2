#include "scene/geometry.hpp"

#include <algorithm>
#include <limits>

namespace mg {

std::string_view shape_name(Shape s) { return s == Shape::Disk ? "disk" : "triangle"; }

namespace geometry {
std::array<Vec2, 3> triangle_vertices(double x_d, double y_d, double angle_rad) {
  std::array<Vec2, 3> v;
  for (int j = 0; j < 3; ++j) {
    const double a = angle_rad + 2.0 * units::kPi * j / 3.0;
    v[j] = {x_d + kTriangleCircumradius_d * std::cos(a), y_d + kTriangleCircumradius_d * std::sin(a)};
  }
  return v;
}
}  // namespace geometry

geometry::Vec2 Arena::vertex(int i) const {
  const double a = 2.0 * units::kPi * i / sides;
  return {circumradius_d * std::cos(a), circumradius_d * std::sin(a)};
}

double Arena::distance_inside_d(double x_d, double y_d) const {
  // The polygon is convex: the distance inside is the smallest distance to an edge line.
  double best = std::numeric_limits<double>::infinity();
  const double apothem = inradius_d();
  for (int i = 0; i < sides; ++i) {
    const double mid = 2.0 * units::kPi * (i + 0.5) / sides;  // outward normal of edge i
    best = std::min(best, apothem - (x_d * std::cos(mid) + y_d * std::sin(mid)));
  }
  return best;
}

}  // namespace mg
