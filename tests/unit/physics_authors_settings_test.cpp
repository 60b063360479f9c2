// The settings that reproduce the authors' program (docs/model.md, "The authors' program"):
// their start, the settle steps, g, the order of work in a step, the energy test every K
// steps and the polygon skin. Each test states the law it checks and its tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/contact_graph.hpp"
#include "physics/runner.hpp"
#include "physics_support.hpp"

using namespace mg;
using mg::testing::bare_scene;
using mg::testing::grain;

namespace {
SceneConfig authors_start(std::uint64_t seed) {
  SceneConfig c;
  c.placement = Placement::Authors;
  c.seed = seed;
  c.mix_ratio = 0.053;
  return c;
}
int overlapping_pairs(const State& s) {
  int n = 0;
  for (std::size_t i = 0; i < s.grains.size(); ++i)
    for (std::size_t j = i + 1; j < s.grains.size(); ++j) n += analysis::surface_gap_d(s.grains[i], s.grains[j]) < 0;
  return n;
}
// One grain at rest, kicked once along +x by J = F_imp dt (F_imp = 5.41 F_w): its speed in
// d/s after the first step.
double speed_after_one_kick(SceneConfig c) {
  c.impulse_force_fw = 5.41;
  c.t_off_s = 10;
  c.period_steps = 1000;
  c.grains = {grain(1, 0, 0)};
  physics::Simulation sim(c, initial_state(c));
  sim.step();
  return sim.state().grains[0].vx_dps;
}
}  // namespace

// The authors' start: every centre in the square |x|, |y| <= 0.707107 R (R = 22.5 d), the
// first N_1 grains type 1, angles in [-pi, pi), overlaps allowed (300 grains in a square of
// 1012 d^2 overlap: we require at least one pair), and the same seed gives the same start.
TEST(AuthorsPlacement, SquareStartWithTypesInOrderAndOverlaps) {
  const SceneConfig c = authors_start(3);
  const State s = initial_state(c);
  ASSERT_EQ(s.grains.size(), 300u);
  const double h = kAuthorsSquareHalfSide_R * 22.5;
  double max_abs = 0;
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    const Grain& g = s.grains[i];
    max_abs = std::max({max_abs, std::abs(g.x_d), std::abs(g.y_d)});
    EXPECT_EQ(g.type, static_cast<int>(i) < c.n_type1() ? 1 : 2);
    EXPECT_GE(g.angle_rad, -units::kPi);
    EXPECT_LT(g.angle_rad, units::kPi);
  }
  EXPECT_LE(max_abs, h);
  EXPECT_GT(max_abs, 0.95 * h);  // the square is filled to its edges, not only the arena's middle
  EXPECT_GT(overlapping_pairs(s), 0);
  const State again = initial_state(c);
  for (std::size_t i = 0; i < s.grains.size(); ++i) EXPECT_EQ(s.grains[i].x_d, again.grains[i].x_d);
}

// Settle steps push overlaps apart before t = 0: two disks overlapping by 0.3 d end at a gap
// above -0.01 d (Box2D's resting overlap is its linear slop, 0.005 d) after 10 steps at 50/50
// iterations, and the clock still reads t = 0, step 0.
TEST(SettleSteps, PushOverlapsApartBeforeTimeZero) {
  SceneConfig c = bare_scene();
  c.velocity_iterations = c.position_iterations = 50;
  c.settle_steps = 10;
  c.grains = {grain(1, 0, 0), grain(2, 0.7, 0)};
  physics::Simulation sim(c, initial_state(c));
  EXPECT_EQ(sim.state().step, 0);
  EXPECT_EQ(sim.state().time_s, 0.0);
  EXPECT_GT(analysis::surface_gap_d(sim.state().grains[0], sim.state().grains[1]), -0.01);
}

// Settle steps apply no magnetic force, no impulse and no base friction: two attracting
// disks 3 d apart, both with a forward impulse due, have not moved at all after 10 steps;
// then the first real step moves them.
TEST(SettleSteps, ApplyNoMagneticForceNoImpulse) {
  SceneConfig c = bare_scene();
  c.magnetic_prefactor = 1.62;
  c.dipole_ratio = 5;
  c.impulse_force_fw = 5.41;
  c.t_off_s = 10;
  c.settle_steps = 10;
  c.grains = {grain(1, 0, 0, 0, 0, 0, 1.0), grain(2, 3, 0, 0, 0, 0, 2.0)};
  physics::Simulation sim(c, initial_state(c));
  EXPECT_EQ(sim.state().grains[0].x_d, 0.0);
  EXPECT_EQ(sim.state().grains[1].x_d, 3.0f);
  EXPECT_EQ(sim.state().grains[0].vx_dps, 0.0);
  sim.step();
  EXPECT_NE(sim.state().grains[0].vx_dps, 0.0);
}

// g is a setting: with g = 9.8 a disk sliding at v0 = 2 m/s under Coulomb friction stops
// after v0^2 / (2 nu g) = 0.4082 d (not 0.4077 d as with 9.81), within 0.5%.
TEST(Gravity, CoulombSlideUsesTheConfiguredG) {
  for (double g : {9.8, 4.9}) {
    SceneConfig c = bare_scene();
    c.gravity_mps2 = g;
    c.grains = {grain(1, 0, 0, 2.0, 0)};
    physics::Simulation sim(c, initial_state(c));
    while (sim.state().grains[0].vx_dps > 1e-9 && sim.state().step < 100000) sim.step();
    const double expected = 4.0 / (2 * 0.5 * g);
    EXPECT_NEAR(sim.state().grains[0].x_d, expected, 0.005 * expected) << "g = " << g;
  }
}

// The authors' order of work: the impulse first, then the seed friction from the velocity it
// left. A disk at rest kicked by J = F_imp dt leaves the first step at J/m - nu g dt
// (friction already acts in the kick's step), within 1e-5 m/s.
TEST(StepOrder, SeedFrictionSeesTheVelocityAfterTheImpulse) {
  SceneConfig c = bare_scene(BaseFriction::Seed);
  const double expected = 5.41 * units::kG_mps2 * c.dt_s - 0.5 * units::kG_mps2 * c.dt_s;
  EXPECT_NEAR(speed_after_one_kick(c), expected, 1e-5);
}

// stop.check_every_steps = K: the energy test runs only on multiples of K, so a scene at rest
// whose energy test may start after step 11 (t_off = 10.5 ms) stops at the first multiple of
// K from there: step 14 for K = 7, step 50 for K = 50 (not step 11).
TEST(EnergyCheck, RunsEveryKSteps) {
  for (int k : {50, 7}) {
    SceneConfig c = bare_scene();
    c.ke_threshold_fwd = 0.135;
    c.t_off_s = 0.0105;
    c.check_every_steps = k;
    c.grains = {grain(1, 0, 0)};
    physics::Simulation sim(c, initial_state(c));
    const auto out = physics::run_until_stop(sim, nullptr, nullptr);
    EXPECT_EQ(out.reason, physics::StopReason::KineticEnergy);
    EXPECT_EQ(sim.state().step, k == 7 ? 14 : 50);
  }
}

namespace {
// Centre distance at which two attracting triangles, face to face, come to rest.
double face_to_face_rest_distance(PolygonSkin skin) {
  SceneConfig c = bare_scene();
  c.mixture = "TT";
  c.magnetic_prefactor = 1.62;
  c.polygon_skin = skin;
  // Vertex 0 on +x: the face opposite it faces -x. Grain 1 turned by pi shows its face to +x.
  c.grains = {grain(1, 0, 0, 0, 0, 0, units::kPi), grain(2, 1.2, 0)};
  physics::Simulation sim(c, initial_state(c));
  for (int i = 0; i < 3000; ++i) sim.step();
  const auto& g = sim.state().grains;
  return std::hypot(g[1].x_d - g[0].x_d, g[1].y_d - g[0].y_d);
}
}  // namespace

// Box2D's polygon skin (0.01 m): face-to-face triangles rest at 2 r_in + 0.02 = 0.7976 d; with
// polygon_skin = "shrunk" at the geometric 2 r_in = 0.7776 d. Within 0.006 d (the linear slop
// 0.005 d that Box2D leaves as resting overlap).
TEST(PolygonSkin, ShrunkTrianglesTouchAtTheirGeometricFaces) {
  const double two_rin = 2 * geometry::kTriangleInradius_d;
  EXPECT_NEAR(face_to_face_rest_distance(PolygonSkin::Box2D), two_rin + 0.02, 0.006);
  EXPECT_NEAR(face_to_face_rest_distance(PolygonSkin::Shrunk), two_rin, 0.006);
}

// A shrunk triangle keeps the true mass: the impulse J = F_imp dt gives it v = J/m with
// m = pi/4 kg, within 1e-5 relative (no base friction).
TEST(PolygonSkin, ShrunkTriangleKeepsItsMass) {
  SceneConfig c = bare_scene(BaseFriction::None);
  c.mixture = "TT";
  c.polygon_skin = PolygonSkin::Shrunk;
  const double expected = 5.41 * units::kG_mps2 * c.dt_s;
  EXPECT_NEAR(speed_after_one_kick(c), expected, 1e-5 * expected);
}
