// Contacts: restitution that Box2D really applies, and what the restitution threshold does.
#include <gtest/gtest.h>

#include <cmath>

#include "physics_support.hpp"

using namespace mg;

namespace {
// Two disks approach head-on at +-v each, no base friction, no magnetism; returns the ratio of
// separation speed to approach speed once they have parted.
double measured_restitution(double v, double threshold_mps, double e = 0.1) {
  SceneConfig c = mg::testing::bare_scene(BaseFriction::None);
  c.grain_restitution = e;
  c.restitution_threshold_mps = threshold_mps;
  c.grains = {mg::testing::grain(1, -0.55, 0, v, 0), mg::testing::grain(2, 0.55, 0, -v, 0)};
  physics::Simulation sim(c, initial_state(c));
  for (int i = 0; i < 2000; ++i) sim.step();
  const auto& g = sim.state().grains;
  return (g[1].vx_dps - g[0].vx_dps) / (2 * v);
}
}  // namespace

// A head-on collision at 0.1 to 0.5 m/s bounces with the configured restitution 0.1, within 0.02,
// because the threshold is set to 0.01 m/s (restitution_threshold_mps).
TEST(Restitution, HeadOnCollisionBouncesWithPointOne) {
  for (double v : {0.05, 0.2, 0.5}) EXPECT_NEAR(measured_restitution(v, 0.01), 0.1, 0.02) << "v = " << v;
}

// With Box2D's default threshold of 1 m/s the same slow impacts do not bounce at all
// (docs/model.md): restitution below 0.005.
TEST(Restitution, BoxDefaultThresholdSilencesSlowImpacts) {
  EXPECT_LT(std::abs(measured_restitution(0.2, 1.0)), 0.005);
}

// A disk hitting the middle of a wall edge head-on at 2 m/s rebounds at 0.1 of its speed,
// within 0.02.
TEST(Restitution, WallBouncesWithPointOne) {
  SceneConfig c = mg::testing::bare_scene(BaseFriction::None);
  c.arena_diameter_d = 45;
  const double normal = units::kPi / 40;  // outward normal of the first edge of the 40-gon
  const double ux = std::cos(normal), uy = std::sin(normal);
  c.grains = {mg::testing::grain(1, 20.0 * ux, 20.0 * uy, 2.0 * ux, 2.0 * uy)};
  physics::Simulation sim(c, initial_state(c));
  for (int i = 0; i < 2000; ++i) sim.step();
  const auto& g = sim.state().grains[0];
  EXPECT_NEAR(-(g.vx_dps * ux + g.vy_dps * uy) / 2.0, 0.1, 0.02);
}
