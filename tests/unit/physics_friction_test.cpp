// Base friction: the coulomb model against Coulomb's law, the seed model against the authors' rule (docs/model.md).
#include <gtest/gtest.h>

#include <cmath>

#include "physics_support.hpp"

using namespace mg;
using mg::testing::bare_scene;
using mg::testing::grain;
using mg::testing::step_until_first_grain_rests;

namespace {
constexpr double kNu = 0.5;
const double kA = kNu * units::kG_mps2;  // deceleration nu g

struct Slide {
  double distance_d, time_s;
};
// Runs one grain until it stops (speed 0) and returns how far and how long it slid.
Slide slide(const Shape& shape, double v0) {
  SceneConfig c = bare_scene();
  c.mixture = shape == Shape::disk() ? "DD" : "TT";
  c.grains = {grain(1, 0, 0, v0, 0)};
  physics::Simulation sim(c, initial_state(c));
  const Grain& g = step_until_first_grain_rests(sim);
  return {std::hypot(g.x_d, g.y_d), sim.state().time_s};
}
}  // namespace

// A disk sliding at v0 on the base stops after v0^2/(2 nu g) and v0/(nu g), within 1%.
TEST(CoulombFriction, DiskSlidesV0SquaredOver2NuG) {
  for (double v0 : {1.0, 3.0}) {
    const Slide s = slide(Shape::disk(), v0);
    EXPECT_NEAR(s.distance_d, v0 * v0 / (2 * kA), 0.01 * v0 * v0 / (2 * kA)) << "v0 = " << v0;
    EXPECT_NEAR(s.time_s, v0 / kA, 0.01 * v0 / kA) << "v0 = " << v0;
  }
}

// A triangle sliding at v0 stops after v0^2/(2 nu g) and v0/(nu g), within 1%.
TEST(CoulombFriction, TriangleSlidesV0SquaredOver2NuG) {
  const double v0 = 2.0;
  const Slide s = slide(Shape::triangle(), v0);
  EXPECT_NEAR(s.distance_d, v0 * v0 / (2 * kA), 0.01 * v0 * v0 / (2 * kA));
  EXPECT_NEAR(s.time_s, v0 / kA, 0.01 * v0 / kA);
}

// A disk spinning at omega0 stops after I omega0 / (nu m g d/3) = 3 omega0 / (8 nu g), within 1%;
// a triangle after I omega0 / (nu m g <|r|>) with I = m a^2/12, within 1%.
TEST(CoulombFriction, SpinStopsAfterIOmegaOverFrictionTorque) {
  for (const Shape& shape : {Shape::disk(), Shape::triangle()}) {
    SceneConfig c = bare_scene();
    c.mixture = shape == Shape::disk() ? "DD" : "TT";
    const double w0 = 10.0;
    c.grains = {grain(1, 0, 0, 0, 0, w0)};
    physics::Simulation sim(c, initial_state(c));
    while (std::abs(sim.state().grains[0].omega_radps) > 1e-9 && sim.state().step < 100000) sim.step();
    const double m = units::kGrainMass_kg;
    const double I = m * shape.inertia_per_mass_d2();
    const double expected = I * w0 / (kNu * m * units::kG_mps2 * shape.mean_radius_d());
    EXPECT_NEAR(sim.state().time_s, expected, 0.01 * expected) << shape_name(shape);
    EXPECT_NEAR(std::hypot(sim.state().grains[0].x_d, sim.state().grains[0].y_d), 0.0, 1e-6);
  }
}

namespace {
// Two unlike disks r0 apart feel the steady attraction F = 1.62 F_w / r0^4 (r0 = 3 d: 0.04 nu m g;
// r0 = 1.4 d: 0.84 nu m g), below the friction cap nu m g. Returns how far grain 0 moved.
double drift_under_small_force(BaseFriction model, double r0, int steps) {
  SceneConfig c = bare_scene(model);
  c.magnetic_prefactor = 1.62;
  c.grains = {grain(1, -r0 / 2, 0), grain(2, r0 / 2, 0)};
  physics::Simulation sim(c, initial_state(c));
  for (int i = 0; i < steps; ++i) sim.step();
  return std::hypot(sim.state().grains[0].x_d + r0 / 2, sim.state().grains[0].y_d);
}
}  // namespace

// Coulomb's law: a grain under a steady force below nu m g does not move (less than 1e-6 d
// in 10 s), at 0.04 and at 0.84 of the cap.
TEST(CoulombFriction, SteadyForceBelowCapDoesNotMove) {
  EXPECT_LT(drift_under_small_force(BaseFriction::Coulomb, 3.0, 10000), 1e-6);
  EXPECT_LT(drift_under_small_force(BaseFriction::Coulomb, 1.4, 10000), 1e-6);
}

// The seed model's artifact (docs/model.md): under a steady force F below nu m g a grain still
// creeps by F dt^2 / m per step, because its velocity is zeroed before the step integrates
// the force again. F = 0.84 nu m g over 200 steps, within 2% (the force grows by 0.5% as the
// grains close in; Box2D's float positions round each step's 4e-6 d move by up to 0.7%).
TEST(SeedFriction, SteadyForceBelowCapCreepsFdt2OverMPerStep) {
  const double r0 = 1.4, dt = 0.001;
  const int steps = 200;
  const double F = 1.62 * units::kWeight_N / std::pow(r0, 4);
  ASSERT_LT(F, 0.5 * units::kWeight_N);
  const double expected = steps * F * dt * dt / units::kGrainMass_kg;
  EXPECT_NEAR(drift_under_small_force(BaseFriction::Seed, r0, steps), expected, 0.02 * expected);
}

// The seed model: a grain faster than nu g dt decelerates at nu g (the explicit force), so it
// stops after v0/(nu g) within 1%, and its spin decays by 0.95 per step.
TEST(SeedFriction, SlidingGrainDeceleratesAtNuGAndSpinDecays) {
  SceneConfig c = bare_scene(BaseFriction::Seed);
  const double v0 = 2.0;
  c.grains = {grain(1, 0, 0, v0, 0, 1.0)};
  physics::Simulation sim(c, initial_state(c));
  sim.step();
  EXPECT_NEAR(sim.state().grains[0].omega_radps, 0.95, 1e-6);
  while (sim.state().grains[0].vx_dps > 0 && sim.state().step < 100000) sim.step();
  EXPECT_NEAR(sim.state().time_s, v0 / kA, 0.01 * v0 / kA);
}
