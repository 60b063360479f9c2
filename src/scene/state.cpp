#include "scene/state.hpp"

namespace mg {
double kinetic_energy_J(const State& s) {
  double e = 0;
  for (const Grain& g : s.grains) {
    const double m = units::kGrainMass_kg;
    const double I = m * geometry::inertia_per_mass_d2(g.shape);
    e += 0.5 * m * (g.vx_dps * g.vx_dps + g.vy_dps * g.vy_dps) + 0.5 * I * g.omega_radps * g.omega_radps;
  }
  return e;
}
}  // namespace mg
