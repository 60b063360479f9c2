#pragma once
// Scenes for physics tests: a few explicit grains on a wide platform, nothing switched on
// that the test does not ask for.

#include <cmath>
#include <cstdint>

#include "physics/simulation.hpp"
#include "scene/config.hpp"
#include "scene/placement.hpp"

namespace mg::testing {

inline SceneConfig bare_scene(BaseFriction friction = BaseFriction::Coulomb) {
  SceneConfig c;
  c.arena_diameter_d = 200;
  c.base_friction = friction;
  c.impulse_force_fw = 0;
  c.t_off_s = 0;
  c.magnetic_prefactor = 0;
  c.ke_threshold_fwd = 0;
  c.sleep = false;
  return c;
}

inline GrainSpec grain(int type, double x, double y, double vx = 0, double vy = 0, double omega = 0,
                       double angle = 0) {
  GrainSpec g;
  g.type = type, g.x_d = x, g.y_d = y, g.vx_dps = vx, g.vy_dps = vy, g.omega_radps = omega, g.angle_rad = angle;
  return g;
}

// Steps until the first grain is at rest (speed below 1e-9 d/s) or `max_steps` have passed;
// returns that grain.
inline const Grain& step_until_first_grain_rests(physics::Simulation& sim, std::int64_t max_steps = 100000) {
  while (sim.state().step < max_steps) {
    sim.step();
    const Grain& g = sim.state().grains[0];
    if (std::hypot(g.vx_dps, g.vy_dps) < 1e-9) break;
  }
  return sim.state().grains[0];
}

}  // namespace mg::testing
