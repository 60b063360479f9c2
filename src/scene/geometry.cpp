#include "scene/geometry.hpp"

#include <algorithm>
#include <limits>

namespace mg {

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
