// Grain outlines (scene/shape.hpp, docs/model.md "Shapes"): each regular polygon's area,
// moment of inertia and mean radius against its closed form, the vertex-list polygon's
// numbers against the same forms, and the paper's two shapes bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "scene/geometry.hpp"

using namespace mg;
using geometry::Vec2;

namespace {
constexpr double kPi = units::kPi;

std::vector<Vec2> regular_vertices(int n, double R, double phase = 0) {
  std::vector<Vec2> v;
  for (int j = 0; j < n; ++j) v.push_back({R * std::cos(phase + 2 * kPi * j / n), R * std::sin(phase + 2 * kPi * j / n)});
  return v;
}
}  // namespace

// The paper's grains keep the numbers magrains has always used, bit for bit.
TEST(Shapes, DiskAndTriangleAreThePapersGrainsBitForBit) {
  const Shape d = Shape::disk(), t = Shape::triangle();
  EXPECT_EQ(d.area_d2(), units::kGrainArea_m2);
  EXPECT_EQ(d.circumradius_d(), geometry::kDiskRadius_d);
  EXPECT_EQ(d.mean_radius_d(), geometry::kDiskMeanRadius_d);
  EXPECT_EQ(d.inertia_per_mass_d2(), geometry::kDiskInertiaPerMass_d2);
  EXPECT_EQ(t.area_d2(), units::kGrainArea_m2);
  EXPECT_EQ(t.circumradius_d(), geometry::kTriangleCircumradius_d);
  EXPECT_EQ(t.inradius_d(), geometry::kTriangleInradius_d);
  EXPECT_EQ(t.mean_radius_d(), geometry::kTriangleMeanRadius_d);
  EXPECT_EQ(t.inertia_per_mass_d2(), geometry::kTriangleInertiaPerMass_d2);
  EXPECT_EQ(Shape(), d);
  EXPECT_EQ(shape_name(d), "disk");
  EXPECT_EQ(shape_name(t), "triangle");
}

// A regular n-gon of circumradius R: area (n/2) R^2 sin(2 pi/n), moment of inertia per mass
// R^2 (1 + 2 cos^2(pi/n)) / 6 (n slices (0, P, Q) of equal mass, each (|P|^2 + |Q|^2 + P.Q)/6),
// mean distance from the centre h [sec t tan t + ln(sec t + tan t)] / (3 tan t) with t = pi/n
// and h = R cos t. The general polygon formulas (shoelace sums over its vertices) agree with
// these closed forms within 1e-12 relative, for n = 3..8 and three sizes.
TEST(Shapes, RegularPolygonAreaInertiaAndMeanRadiusMatchTheClosedForms) {
  for (int n = 3; n <= 8; ++n) {
    for (double R : {0.3, 0.77, 2.5}) {
      const double t = kPi / n, h = R * std::cos(t);
      const double area = 0.5 * n * R * R * std::sin(2 * t);
      const double i_per_m = R * R * (1 + 2 * std::cos(t) * std::cos(t)) / 6;
      const double mean_r = h * (std::tan(t) / std::cos(t) + std::log(1 / std::cos(t) + std::tan(t))) / (3 * std::tan(t));
      const Shape poly = Shape::polygon(regular_vertices(n, R, 0.4));  // a vertex list, turned
      for (const Shape& s : {Shape::regular_circumradius(n, R), poly}) {
        EXPECT_NEAR(s.area_d2(), area, 1e-12 * area) << n << " " << R;
        EXPECT_NEAR(s.inertia_per_mass_d2(), i_per_m, 1e-12 * i_per_m) << n << " " << R;
        EXPECT_NEAR(s.mean_radius_d(), mean_r, 1e-12 * mean_r) << n << " " << R;
        EXPECT_NEAR(s.circumradius_d(), R, 1e-12 * R);
        EXPECT_NEAR(s.inradius_d(), h, 1e-12 * h);
        // Mass from density x area, inertia m I/m: at density 2.5 kg/m^2.
        const double m = 2.5 * s.area_d2();
        EXPECT_NEAR(m * s.inertia_per_mass_d2(), 2.5 * area * i_per_m, 1e-12 * 2.5 * area * i_per_m);
      }
    }
  }
  // The square's I/m is its side^2/6, the hexagon's 5 R^2/12.
  EXPECT_NEAR(Shape::regular_circumradius(4, 1).inertia_per_mass_d2(), 2.0 / 6.0, 1e-15);
  EXPECT_NEAR(Shape::regular_circumradius(6, 1).inertia_per_mass_d2(), 5.0 / 12.0, 1e-15);
}

// Shape::regular(n, d) has the area of the disk of diameter d, pi/4 d^2.
TEST(Shapes, EqualAreaDiameterGivesTheDisksArea) {
  for (int n = 3; n <= 8; ++n)
    for (double d : {1.0, 1.4}) {
      const Shape s = Shape::regular(n, d);
      const double from_vertices = 0.5 * n * s.circumradius_d() * s.circumradius_d() * std::sin(2 * kPi / n);
      EXPECT_NEAR(from_vertices, kPi / 4 * d * d, 1e-12 * d * d) << n;
      EXPECT_NEAR(s.equal_area_diameter_d(), d, 1e-12 * d);
    }
}

// Mean radius of an irregular convex polygon against a Monte Carlo estimate over 400000
// uniform points of its bounding box (statistical error about 0.1%; tolerance 0.5%).
TEST(Shapes, IrregularPolygonMeanRadiusMatchesSampling) {
  const std::vector<Vec2> v = {{0, 0}, {1.2, 0.1}, {1.0, 0.8}, {0.3, 1.1}, {-0.2, 0.5}};
  ASSERT_EQ(polygon_problem(v), "");
  const Shape s = Shape::polygon(v);
  Rng rng(7);
  double sum = 0, sum_r2 = 0;
  int inside = 0;
  for (int k = 0; k < 400000; ++k) {
    const double x = rng.uniform(-1.5, 1.5), y = rng.uniform(-1.5, 1.5);
    bool in = true;
    for (int i = 0; i < s.sides() && in; ++i) {
      const Vec2 p = s.vertex_d(i), q = s.vertex_d((i + 1) % s.sides());
      in = (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x) >= 0;
    }
    if (!in) continue;
    ++inside;
    sum += std::hypot(x, y);
    sum_r2 += x * x + y * y;
  }
  EXPECT_NEAR(sum / inside, s.mean_radius_d(), 0.005 * s.mean_radius_d());
  EXPECT_NEAR(sum_r2 / inside, s.inertia_per_mass_d2(), 0.005 * s.inertia_per_mass_d2());
  EXPECT_NEAR(9.0 * inside / 400000, s.area_d2(), 0.005 * s.area_d2());
}

// polygon_problem names what is wrong with a vertex list.
TEST(Shapes, PolygonProblemsAreNamed) {
  EXPECT_EQ(polygon_problem(std::vector<Vec2>{{0, 0}, {1, 0}, {0, 1}}), "");
  EXPECT_NE(polygon_problem(std::vector<Vec2>{{0, 0}, {0, 1}, {1, 0}}).find("clockwise"), std::string::npos);
  EXPECT_NE(polygon_problem(std::vector<Vec2>{{0, 0}, {2, 0}, {0.5, 0.5}, {0, 2}}).find("not convex"), std::string::npos);
  EXPECT_NE(polygon_problem(std::vector<Vec2>{{0, 0}, {1, 0}, {1, 0}, {0, 1}}).find("same point"), std::string::npos);
  EXPECT_NE(polygon_problem(std::vector<Vec2>{{0, 0}, {1, 0}, {2, 0}, {0, 1}}).find("one line"), std::string::npos);
  EXPECT_NE(polygon_problem(regular_vertices(9, 1)).find("3 to 8"), std::string::npos);
  // A pentagram: every turn to the left, but it winds twice.
  std::vector<Vec2> star;
  for (int j = 0; j < 5; ++j) star.push_back({std::cos(4 * kPi * j / 5), std::sin(4 * kPi * j / 5)});
  EXPECT_NE(polygon_problem(star).find("more than once"), std::string::npos);
}

// The inset outline of an irregular polygon lies by_d inside every edge line.
TEST(Shapes, InsetMovesEveryEdgeInwardByTheSkin) {
  const std::vector<Vec2> v = {{0, 0}, {1.2, 0.1}, {1.0, 0.8}, {0.3, 1.1}, {-0.2, 0.5}};
  const Shape s = Shape::polygon(v);
  const auto in = geometry::inset_vertices(s, 0.01);
  for (int i = 0; i < s.sides(); ++i) {
    const Vec2 p = s.vertex_d(i), q = s.vertex_d((i + 1) % s.sides());
    const Vec2 a = in[static_cast<std::size_t>(i)], b = in[static_cast<std::size_t>((i + 1) % s.sides())];
    const double len = std::hypot(q.x - p.x, q.y - p.y);
    auto offset = [&](Vec2 r) { return ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x)) / len; };
    EXPECT_NEAR(offset(a), 0.01, 1e-12);
    EXPECT_NEAR(offset(b), 0.01, 1e-12);
  }
  // A regular polygon's inset is its scaled copy: the same outline.
  const Shape sq = Shape::regular(4);
  const auto sq_in = geometry::inset_vertices(sq, 0.01);
  EXPECT_NEAR(std::hypot(sq_in[0].x, sq_in[0].y), (sq.inradius_d() - 0.01) / std::cos(kPi / 4), 1e-12);
}
