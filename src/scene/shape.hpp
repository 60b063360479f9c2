#pragma once
// A grain's outline in its body frame (docs/model.md "Shapes"): a disk, or a convex polygon
// of 3 to 8 vertices (Box2D's b2_maxPolygonVertices) wound counter-clockwise about its
// centroid, which is the body origin. Lengths in units of d, areas in d^2.
//
// Shape::disk() and Shape::triangle() are the paper's grains (a unit disk and the
// equilateral triangle of its area, a vertex on body +x); their numbers are the closed forms
// of docs/model.md, bit for bit the constants magrains has always used.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/units.hpp"

namespace mg {

namespace geometry {
struct Vec2 {
  double x = 0, y = 0;
  bool operator==(const Vec2&) const = default;
};
}  // namespace geometry

inline constexpr int kMaxPolygonVertices = 8;  // Box2D 2.4's b2_maxPolygonVertices

class Shape {
 public:
  // The unit disk (diameter d).
  Shape() = default;
  static Shape disk(double diameter_d = 1.0);
  // The regular polygon of `sides` (3..8) whose area is that of a disk of diameter
  // `equal_area_diameter_d` (pi/4 d^2), vertex j at R (cos 2 pi j/n, sin 2 pi j/n).
  static Shape regular(int sides, double equal_area_diameter_d = 1.0);
  // The same polygon given by its circumradius R.
  static Shape regular_circumradius(int sides, double circumradius_d);
  static Shape triangle() { return regular(3); }
  // A convex polygon from counter-clockwise vertices (3..8, validated by the caller:
  // polygon_problem), moved so that its centroid is the body origin; body +x stays the
  // vertices' x axis.
  static Shape polygon(std::span<const geometry::Vec2> ccw_vertices_d);

  bool is_disk() const { return sides_ == 0; }
  bool is_polygon() const { return sides_ > 0; }
  bool is_regular() const { return regular_; }  // a disk, or a regular polygon
  int sides() const { return sides_; }          // 0 for a disk, else the vertex count
  // Vertex j in the body frame (polygons only).
  geometry::Vec2 vertex_d(int j) const { return vertex_[static_cast<std::size_t>(j)]; }
  double area_d2() const { return area_d2_; }
  double circumradius_d() const { return circumradius_d_; }  // of the enclosing circle, from the centroid
  double inradius_d() const { return inradius_d_; }          // smallest centroid-to-edge distance
  double mean_radius_d() const { return mean_radius_d_; }    // area-mean |r| from the centroid
  double inertia_per_mass_d2() const { return inertia_per_mass_d2_; }  // about the centroid
  // Diameter of the disk of the same area, sqrt(4 A / pi).
  double equal_area_diameter_d() const;

  bool operator==(const Shape&) const = default;

 private:
  std::uint8_t sides_ = 0;
  bool regular_ = true;
  std::array<geometry::Vec2, kMaxPolygonVertices> vertex_{};
  double area_d2_ = units::kPi / 4.0;  // the unit disk
  double circumradius_d_ = 0.5, inradius_d_ = 0.5, mean_radius_d_ = 1.0 / 3.0, inertia_per_mass_d2_ = 0.125;
};

// "disk", "triangle", "square", "pentagon", "hexagon", "heptagon", "octagon" (regular), or
// "polygon<n>" for any other polygon of n vertices.
std::string shape_name(const Shape& s);
// The names of the disk and the regular polygons, in that order ("disk", "triangle", ...,
// "octagon"): what a [[types]] shape key and an XYZ shape column accept by name.
const std::vector<std::string>& regular_shape_names();
// The sides the name of a disk (0) or a regular polygon (3 to 8) stands for; -1 for any other.
int sides_of_shape_name(std::string_view name);

// What is wrong with a vertex list as a grain outline, or "" when it is a convex polygon of
// 3..8 distinct vertices wound counter-clockwise with no three in a line.
std::string polygon_problem(std::span<const geometry::Vec2> vertices_d);

namespace geometry {
// The vertices of a polygon in world coordinates for a grain at (x, y) with body angle
// `angle_rad`; returns the count (0 for a disk). A regular polygon's vertex j is computed as
// (x + R cos(angle + 2 pi j / n), y + R sin(angle + 2 pi j / n)).
int world_vertices(const Shape& s, double x_d, double y_d, double angle_rad,
                   std::array<Vec2, kMaxPolygonVertices>& out);
// A polygon's outline moved inward by `by_d` (every edge line shifted by by_d towards the
// centroid), in the body frame; a regular polygon is scaled about its centre by
// (r_in - by) / r_in, which is the same outline. Needs by_d < inradius_d().
std::array<Vec2, kMaxPolygonVertices> inset_vertices(const Shape& s, double by_d);
}  // namespace geometry

}  // namespace mg
