// Polygon grains in the physics (docs/model.md "Shapes"): Box2D's mass and inertia from
// density x area, Coulomb base friction on sliding polygons, the polygon skin face to face,
// and per-type materials and propulsion.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "physics_support.hpp"

using namespace mg;
using mg::testing::step_until_first_grain_rests;

namespace {
constexpr double kNu = 0.5;
const double kA = kNu * units::kG_mps2;  // deceleration nu g

// A scene of explicit grains of the given [[types]] tables, nothing switched on.
SceneConfig typed_scene(const std::string& types, const std::string& grains, const std::string& extra = "") {
  const std::string text = "[scene]\narena_diameter_d = 200\n[physics]\nmagnetic_prefactor = 0\nsleep = false\n" + extra +
                           "[propulsion]\nimpulse_force_fw = 0\nt_off_s = 0\n[stop]\nke_threshold_fwd = 0\n" + types + grains;
  return parse_config(text, "test");
}

std::string grain(int type, double x, double y, double vx = 0, double angle = 0) {
  return "[[grains]]\ntype = " + std::to_string(type) + "\nx_d = " + std::to_string(x) + "\ny_d = " + std::to_string(y) +
         "\nvx_dps = " + std::to_string(vx) + "\nangle_rad = " + std::to_string(angle) + "\n";
}
}  // namespace

// A square, a hexagon and an irregular quadrilateral sliding at v0 = 2 d/s stop after
// v0^2/(2 nu g) = 0.4077 d, within 1% (Coulomb base friction, nu = 0.5).
TEST(PolygonPhysics, SlidingPolygonStopsAfterV0SquaredOver2NuG) {
  const double v0 = 2.0;
  for (const std::string shape :
       {"sides = 4", "sides = 6\ndiameter_d = 1.5", "vertices = [[0, 0], [1, 0], [1.2, 0.6], [0, 0.8]]"}) {
    const SceneConfig c = typed_scene("[[types]]\n" + shape + "\n", grain(1, 0, 0, v0, 0.3));
    physics::Simulation sim(c, initial_state(c));
    const Grain& g = step_until_first_grain_rests(sim);
    const double expected = v0 * v0 / (2 * kA);
    EXPECT_NEAR(std::hypot(g.x_d, g.y_d), expected, 0.01 * expected) << shape;
    EXPECT_NEAR(sim.state().time_s, v0 / kA, 0.01 * v0 / kA) << shape;
  }
}

namespace {
// Centre distance at which two attracting polygons, face to face along x, come to rest.
double rest_distance(const std::string& shape, double face_angle, const std::string& skin) {
  // Moments +-1.5: at 1.3 d the pull (1.62 x 2.25 / 1.3^4 = 1.28 F_w for unit grains) beats the
  // base friction's cap nu m g, also for the heavier octagon (0.85 F_w).
  const std::string types = "[[types]]\n" + shape + "\nmoment = 1.5\n[[types]]\n" + shape + "\nmoment = -1.5\n";
  SceneConfig c = typed_scene(types, grain(1, 0, 0, 0, face_angle) + grain(2, 1.3, 0, 0, face_angle),
                              "polygon_skin = \"" + skin + "\"\n");
  c.magnetic_prefactor = 1.62;
  physics::Simulation sim(c, initial_state(c));
  for (int i = 0; i < 3000; ++i) sim.step();
  const auto& g = sim.state().grains;
  return std::hypot(g[1].x_d - g[0].x_d, g[1].y_d - g[0].y_d);
}
}  // namespace

// Squares (turned by pi/4 so that a face looks along x), hexagons (turned by pi/6) and
// octagons (by pi/8) face to face rest at 2 r_in + 0.02 d with Box2D's skin and at the geometric 2 r_in with
// polygon_skin = "shrunk", within 0.006 d (Box2D's linear slop, 0.005 d, left as overlap).
TEST(PolygonPhysics, FaceToFacePolygonsRestAtTheirGeometricOrSkinDistance) {
  struct Case {
    std::string shape;
    double angle, inradius;
  };
  const double pi = units::kPi;
  for (const Case& k : {Case{"sides = 4", pi / 4, Shape::regular(4).inradius_d()},
                        Case{"sides = 6", pi / 6, Shape::regular(6).inradius_d()},
                        Case{"sides = 8\ndiameter_d = 1.3", pi / 8, Shape::regular(8, 1.3).inradius_d()}}) {
    EXPECT_NEAR(rest_distance(k.shape, k.angle, "box2d"), 2 * k.inradius + 0.02, 0.006) << k.shape;
    EXPECT_NEAR(rest_distance(k.shape, k.angle, "shrunk"), 2 * k.inradius, 0.006) << k.shape;
  }
  // A vertex list (a 1 x 0.6 rectangle, not regular: its skin is moved in edge by edge) rests
  // with its short faces together at 1.02 d, or 1.0 d with the shrunk skin.
  const std::string rect = "vertices = [[0, 0], [1, 0], [1, 0.6], [0, 0.6]]";
  EXPECT_NEAR(rest_distance(rect, 0, "box2d"), 1.02, 0.006);
  EXPECT_NEAR(rest_distance(rect, 0, "shrunk"), 1.0, 0.006);
}

namespace {
// Speed after one impulse J = F_imp F_w dt on a lone grain without base friction: J / m.
double speed_after_one_kick(const std::string& type, const std::string& skin, double* vx = nullptr) {
  SceneConfig c = typed_scene("[[types]]\n" + type + "\n", grain(1, 0, 0), "polygon_skin = \"" + skin + "\"\n");
  c.base_friction = BaseFriction::None;
  c.impulse_force_fw = 5.41;
  c.t_off_s = 1;
  physics::Simulation sim(c, initial_state(c));
  sim.step();
  const Grain& g = sim.state().grains[0];
  if (vx) *vx = g.vx_dps;
  return std::hypot(g.vx_dps, g.vy_dps);
}
}  // namespace

// Box2D's body mass is density x area: one impulse gives v = J / (rho A), within 1e-5
// relative (Box2D computes in float), for each skin; a backward type moves along -x.
TEST(PolygonPhysics, BodyMassIsDensityTimesArea) {
  const double j = 5.41 * units::kWeight_N * 0.001;
  for (const std::string skin : {"box2d", "shrunk"}) {
    for (const std::string type :
         {"sides = 5\ndensity_kgpm2 = 2", "sides = 4\ndiameter_d = 1.5", "shape = \"disk\"\ndiameter_d = 2"}) {
      const SceneConfig c = typed_scene("[[types]]\n" + type + "\n", grain(1, 0, 0));
      const double m = c.grain_types()[0].mass_kg();
      // Box2D's polygon mass ignores the skin only in the box2d option: its outline is the polygon.
      EXPECT_NEAR(speed_after_one_kick(type, skin), j / m, 1e-5 * j / m) << type << " " << skin;
    }
  }
  double vx = 0;
  speed_after_one_kick("sides = 4\npropulsion = \"backward\"", "box2d", &vx);
  EXPECT_LT(vx, 0);
  EXPECT_EQ(speed_after_one_kick("sides = 4\npropulsion = \"off\"", "box2d"), 0.0);
}

namespace {
// Two squares, faces along x, meet head-on at +-0.5 d/s with no base friction: the ratio of
// separation to approach speed once they have parted.
double square_restitution(double e1, double e2) {
  const auto type = [](double e) { return "[[types]]\nsides = 4\nrestitution = " + std::to_string(e) + "\n"; };
  SceneConfig c = typed_scene(type(e1) + type(e2),
                              grain(1, -0.6, 0, 0.5, units::kPi / 4) + grain(2, 0.6, 0, -0.5, units::kPi / 4));
  c.base_friction = BaseFriction::None;
  physics::Simulation sim(c, initial_state(c));
  for (int i = 0; i < 2000; ++i) sim.step();
  const auto& g = sim.state().grains;
  return (g[1].vx_dps - g[0].vx_dps) / 1.0;
}
}  // namespace

// Restitution is the type's: two squares of restitution 0.6 bounce with 0.6, of 0.2 with 0.2,
// and a 0.2 square against a 0.6 one with the larger (Box2D's mixing), within 0.03.
TEST(PolygonPhysics, RestitutionIsPerTypeAndMixesAsTheMaximum) {
  EXPECT_NEAR(square_restitution(0.6, 0.6), 0.6, 0.03);
  EXPECT_NEAR(square_restitution(0.2, 0.2), 0.2, 0.03);
  EXPECT_NEAR(square_restitution(0.2, 0.6), 0.6, 0.03);
}
