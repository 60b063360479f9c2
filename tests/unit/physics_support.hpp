#pragma once
// Scenes for physics tests: a few explicit grains on a wide platform, nothing switched on
// that the test does not ask for.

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

}  // namespace mg::testing
