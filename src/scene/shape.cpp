// Grain outlines and their closed forms (shape.hpp, docs/model.md "Shapes").

#include "scene/shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mg {
namespace {

using geometry::Vec2;
constexpr double kPi = units::kPi;

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }

// Circumradius of the regular n-gon of area pi/4 (equal-area diameter 1): from
// A = (n/2) R^2 sin(2 pi/n). The triangle's is side/sqrt 3 with side sqrt(pi/sqrt 3), the
// form docs/model.md states (and the constant magrains has always used).
double unit_circumradius(int n) {
  if (n == 3) return std::sqrt(kPi / std::sqrt(3.0)) / std::sqrt(3.0);
  return std::sqrt(2.0 * (kPi / 4.0) / (n * std::sin(2.0 * kPi / n)));
}

// Integral of |r| over the triangle (0, p, q), p to q counter-clockwise about the origin:
// with h the distance from the origin to the line pq and s the signed position along it,
// |r| dA integrates to h^3/6 [tau sqrt(1 + tau^2) + asinh tau] between tau = s_p/h and s_q/h.
double slice_r_moment(Vec2 p, Vec2 q) {
  const Vec2 e = sub(q, p);
  const double len = std::sqrt(dot(e, e));
  const Vec2 u{e.x / len, e.y / len};
  const double h = cross(u, sub(Vec2{}, p));  // distance from the origin (on the left) to the line
  auto G = [](double t) { return t * std::sqrt(1.0 + t * t) + std::asinh(t); };
  const double tp = dot(p, u) / h, tq = dot(q, u) / h;
  return h * h * h / 6.0 * (G(tq) - G(tp));
}

}  // namespace

Shape Shape::disk(double diameter_d) {
  Shape s;
  const double r = diameter_d / 2.0;
  s.area_d2_ = kPi / 4.0 * (diameter_d * diameter_d);
  s.circumradius_d_ = s.inradius_d_ = r;
  s.mean_radius_d_ = diameter_d / 3.0;          // 2r/3
  s.inertia_per_mass_d2_ = r * r / 2.0;
  return s;
}

Shape Shape::regular(int sides, double equal_area_diameter_d) {
  const double d = equal_area_diameter_d;
  Shape s = regular_circumradius(sides, d * unit_circumradius(sides));
  s.area_d2_ = kPi / 4.0 * (d * d);  // by definition: the area of the disk of diameter d
  if (sides == 3) {
    // The triangle's closed forms in its side a (docs/model.md).
    const double a = d * std::sqrt(kPi / std::sqrt(3.0));
    s.inradius_d_ = a / (2.0 * std::sqrt(3.0));
    s.mean_radius_d_ = a * (2.0 * std::sqrt(3.0) + std::log(2.0 + std::sqrt(3.0))) / 18.0;
    s.inertia_per_mass_d2_ = a * a / 12.0;
  }
  return s;
}

Shape Shape::regular_circumradius(int sides, double circumradius_d) {
  Shape s;
  const int n = sides;
  const double R = circumradius_d, t = kPi / n;
  s.sides_ = static_cast<std::uint8_t>(n);
  s.regular_ = true;
  for (int j = 0; j < n; ++j) {
    const double a = 2.0 * kPi * j / n;
    s.vertex_[static_cast<std::size_t>(j)] = {R * std::cos(a), R * std::sin(a)};
  }
  s.circumradius_d_ = R;
  s.area_d2_ = 0.5 * n * R * R * std::sin(2.0 * t);
  const double h = R * std::cos(t);  // apothem
  s.inradius_d_ = h;
  // <|r|> = h [sec t tan t + ln(sec t + tan t)] / (3 tan t), t = pi/n.
  const double sec = 1.0 / std::cos(t), tan = std::tan(t);
  s.mean_radius_d_ = h * (sec * tan + std::log(sec + tan)) / (3.0 * tan);
  // I/m = R^2 (1 + 2 cos^2(pi/n)) / 6: n slices (0, P_j, P_j+1) of equal mass, each
  // (|P|^2 + |Q|^2 + P.Q) / 6 = R^2 (2 + cos(2 pi/n)) / 6 per unit mass.
  s.inertia_per_mass_d2_ = R * R * (1.0 + 2.0 * std::cos(t) * std::cos(t)) / 6.0;
  return s;
}

Shape Shape::polygon(std::span<const Vec2> v) {
  Shape s;
  const int n = static_cast<int>(v.size());
  s.sides_ = static_cast<std::uint8_t>(n);
  s.regular_ = false;
  // Centroid and area from the shoelace sums.
  double a2 = 0, cx = 0, cy = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = v[static_cast<std::size_t>(i)], q = v[static_cast<std::size_t>((i + 1) % n)];
    const double c = cross(p, q);
    a2 += c;
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
  }
  cx /= 3.0 * a2, cy /= 3.0 * a2;
  for (int i = 0; i < n; ++i) s.vertex_[static_cast<std::size_t>(i)] = {v[i].x - cx, v[i].y - cy};
  double j = 0, r_moment = 0, rmax = 0, rin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Vec2 p = s.vertex_[static_cast<std::size_t>(i)], q = s.vertex_[static_cast<std::size_t>((i + 1) % n)];
    // Polar moment of the slice (0, p, q) per unit density: cross (|p|^2 + p.q + |q|^2) / 12.
    j += cross(p, q) * (dot(p, p) + dot(p, q) + dot(q, q)) / 12.0;
    r_moment += slice_r_moment(p, q);
    rmax = std::max(rmax, std::sqrt(dot(p, p)));
    const Vec2 e = sub(q, p);
    rin = std::min(rin, cross(e, sub(Vec2{}, p)) / std::sqrt(dot(e, e)));
  }
  s.area_d2_ = a2 / 2.0;
  s.circumradius_d_ = rmax;
  s.inradius_d_ = rin;
  s.mean_radius_d_ = r_moment / s.area_d2_;
  s.inertia_per_mass_d2_ = j / s.area_d2_;
  return s;
}

double Shape::equal_area_diameter_d() const { return std::sqrt(4.0 * area_d2_ / kPi); }

const std::vector<std::string>& regular_shape_names() {
  static const std::vector<std::string> names = {"disk",    "triangle", "square", "pentagon",
                                                 "hexagon", "heptagon", "octagon"};
  return names;
}

int sides_of_shape_name(std::string_view name) {
  const auto& names = regular_shape_names();
  const auto k = std::find(names.begin(), names.end(), name) - names.begin();
  if (k == static_cast<std::ptrdiff_t>(names.size())) return -1;
  return k == 0 ? 0 : static_cast<int>(k) + 2;  // triangle 3 ... octagon 8
}

std::string shape_name(const Shape& s) {
  if (s.is_disk()) return regular_shape_names().front();
  if (s.is_regular()) return regular_shape_names()[static_cast<std::size_t>(s.sides() - 2)];
  return "polygon" + std::to_string(s.sides());
}

std::string polygon_problem(std::span<const Vec2> v) {
  const int n = static_cast<int>(v.size());
  if (n < 3 || n > kMaxPolygonVertices)
    return "must list 3 to " + std::to_string(kMaxPolygonVertices) + " vertices (Box2D's limit), got " +
           std::to_string(n);
  for (const Vec2& p : v)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return "vertices must be finite numbers";
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n; ++k)
      if (v[static_cast<std::size_t>(i)] == v[static_cast<std::size_t>(k)])
        return "vertices " + std::to_string(i) + " and " + std::to_string(k) + " are the same point";
  // Box2D welds vertices closer than half its linear slop (0.0025 d); keep edges well above it.
  for (int i = 0; i < n; ++i) {
    const Vec2 e = sub(v[static_cast<std::size_t>((i + 1) % n)], v[static_cast<std::size_t>(i)]);
    if (std::sqrt(dot(e, e)) < 0.01)
      return "edge " + std::to_string(i) + "-" + std::to_string((i + 1) % n) + " is shorter than 0.01 d";
  }
  int left = 0, right = 0;
  double turning = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = v[static_cast<std::size_t>(i)], b = v[static_cast<std::size_t>((i + 1) % n)],
               c = v[static_cast<std::size_t>((i + 2) % n)];
    const Vec2 e1 = sub(b, a), e2 = sub(c, b);
    const double cr = cross(e1, e2);
    const double scale = std::sqrt(dot(e1, e1) * dot(e2, e2));
    if (std::abs(cr) <= 1e-9 * scale)
      return "vertices " + std::to_string(i) + ", " + std::to_string((i + 1) % n) + " and " +
             std::to_string((i + 2) % n) + " lie on one line";
    (cr > 0 ? left : right)++;
    turning += std::atan2(cr, dot(e1, e2));
  }
  if (right == n) return "are clockwise (list them counter-clockwise)";
  if (left != n) return "are not convex (the turn at vertex " + std::to_string([&] {
                          for (int i = 0; i < n; ++i) {
                            const Vec2 a = v[static_cast<std::size_t>(i)], b = v[static_cast<std::size_t>((i + 1) % n)],
                                       c = v[static_cast<std::size_t>((i + 2) % n)];
                            if (cross(sub(b, a), sub(c, b)) < 0) return (i + 1) % n;
                          }
                          return 0;
                        }()) + " goes the other way)";
  if (std::abs(turning - 2.0 * kPi) > 1e-6) return "wind around more than once (not a simple convex polygon)";
  return "";
}

namespace geometry {

int world_vertices(const Shape& s, double x_d, double y_d, double angle_rad, std::array<Vec2, kMaxPolygonVertices>& out) {
  const int n = s.sides();
  if (s.is_regular()) {
    const double R = s.circumradius_d();
    for (int j = 0; j < n; ++j) {
      const double a = angle_rad + 2.0 * kPi * j / n;
      out[static_cast<std::size_t>(j)] = {x_d + R * std::cos(a), y_d + R * std::sin(a)};
    }
    return n;
  }
  const double c = std::cos(angle_rad), sn = std::sin(angle_rad);
  for (int j = 0; j < n; ++j) {
    const Vec2 p = s.vertex_d(j);
    out[static_cast<std::size_t>(j)] = {x_d + c * p.x - sn * p.y, y_d + sn * p.x + c * p.y};
  }
  return n;
}

std::array<Vec2, kMaxPolygonVertices> inset_vertices(const Shape& s, double by_d) {
  std::array<Vec2, kMaxPolygonVertices> out{};
  const int n = s.sides();
  if (s.is_regular()) {
    const double scale = (s.inradius_d() - by_d) / s.inradius_d();
    for (int j = 0; j < n; ++j) out[static_cast<std::size_t>(j)] = {scale * s.vertex_d(j).x, scale * s.vertex_d(j).y};
    return out;
  }
  // Vertex j of the inset polygon is where the shifted lines of edges j-1 and j meet.
  auto shifted = [&](int i, Vec2& point, Vec2& dir) {
    const Vec2 p = s.vertex_d(i), q = s.vertex_d((i + 1) % n), e = sub(q, p);
    const double len = std::sqrt(dot(e, e));
    dir = {e.x / len, e.y / len};
    point = {p.x - dir.y * by_d, p.y + dir.x * by_d};  // inward normal of a ccw edge: (-e.y, e.x)
  };
  for (int j = 0; j < n; ++j) {
    Vec2 p0, d0, p1, d1;
    shifted((j + n - 1) % n, p0, d0);
    shifted(j, p1, d1);
    const double t = cross(sub(p1, p0), d1) / cross(d0, d1);
    out[static_cast<std::size_t>(j)] = {p0.x + t * d0.x, p0.y + t * d0.y};
  }
  return out;
}

}  // namespace geometry
}  // namespace mg
