#pragma once
// The state of a scene at one instant: what physics produces, analysis reads, render draws
// and io saves. Plain data, no Box2D.

#include <cstdint>
#include <vector>

#include "scene/geometry.hpp"

namespace mg {

struct Grain {
  int type = 1;              // grain type, 1..8 (the paper's: 1 with dipole +mu_1 z, 2 with -mu_2 z)
  Shape shape;               // outline in the body frame (default: the unit disk)
  double density_kgpm2 = 1;  // areal density: mass = density x shape area
  double mu = 1.0;           // signed dipole in units of mu_2: +mu_1/mu_2 for type 1, -1 for type 2
  double x_d = 0, y_d = 0;   // centroid position, in d
  double angle_rad = 0;      // angle of the body +x axis (propulsion direction, vertex 0)
  double vx_dps = 0, vy_dps = 0;  // centroid velocity, in d/s
  double omega_radps = 0;    // angular velocity, in rad/s
  double mass_kg() const { return density_kgpm2 * shape.area_d2(); }
};

struct State {
  Arena arena;
  std::vector<Grain> grains;
  double time_s = 0;         // simulated time
  std::int64_t step = 0;     // steps taken
};

// Kinetic energy (translation + rotation) of all grains, in joules (F_w d = 7.705 J).
double kinetic_energy_J(const State& s);

}  // namespace mg
