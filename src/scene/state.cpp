#include "scene/state.hpp"

namespace mg {
double kinetic_energy_J(const State& s) {
  double e = 0;
  for (const Grain& g : s.grains) {
    const double m = g.mass_kg();
    const double I = m * g.shape.inertia_per_mass_d2();
    e += 0.5 * m * (g.vx_dps * g.vx_dps + g.vy_dps * g.vy_dps) + 0.5 * I * g.omega_radps * g.omega_radps;
  }
  return e;
}
}  // namespace mg
