#pragma once
// Grain and arena shapes (docs/model.md "The facts"). Lengths in units of d (= metres).

#include <array>
#include <cmath>
#include "core/units.hpp"
#include "scene/shape.hpp"

namespace mg {

namespace geometry {
// The paper's grains (docs/model.md "The facts"); Shape::disk() and Shape::triangle() carry
// these numbers.
inline constexpr double kDiskRadius_d = 0.5;
// Equilateral triangle of the disk's area pi/4: side a = sqrt(pi / sqrt 3).
inline const double kTriangleSide_d = std::sqrt(units::kPi / std::sqrt(3.0));      // 1.34677
inline const double kTriangleCircumradius_d = kTriangleSide_d / std::sqrt(3.0);    // 0.77756
inline const double kTriangleInradius_d = kTriangleSide_d / (2.0 * std::sqrt(3.0));  // 0.38878
// Area-mean distance from the centroid <|r|>: d/3 for a disk, a (2 sqrt3 + ln(2+sqrt3))/18
// for the triangle (0.35772 d). The Coulomb base-friction torque cap is nu m g <|r|>.
inline constexpr double kDiskMeanRadius_d = 1.0 / 3.0;
inline const double kTriangleMeanRadius_d =
    kTriangleSide_d * (2.0 * std::sqrt(3.0) + std::log(2.0 + std::sqrt(3.0))) / 18.0;
// Moment of inertia per unit mass about the centroid, in d^2: disk r^2/2, triangle a^2/12.
inline constexpr double kDiskInertiaPerMass_d2 = kDiskRadius_d * kDiskRadius_d / 2.0;
inline const double kTriangleInertiaPerMass_d2 = kTriangleSide_d * kTriangleSide_d / 12.0;
}  // namespace geometry

// The platform: a regular polygon inscribed in a circle (docs/model.md: 40 sides, D = 45 d).
struct Arena {
  int sides = 40;
  double circumradius_d = 22.5;
  double inradius_d() const { return circumradius_d * std::cos(units::kPi / sides); }
  double area_d2() const {
    return 0.5 * sides * circumradius_d * circumradius_d * std::sin(2.0 * units::kPi / sides);
  }
  // Vertex i at circumradius (cos 2 pi i / sides, sin 2 pi i / sides).
  geometry::Vec2 vertex(int i) const;
  // Signed distance from the point to the wall, positive inside, in d.
  double distance_inside_d(double x_d, double y_d) const;
};

}  // namespace mg
