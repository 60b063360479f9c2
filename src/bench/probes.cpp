#include "bench/probes.hpp"

#include <cmath>

#include "physics/magnetic.hpp"
#include "physics/simulation.hpp"
#include "scene/placement.hpp"

namespace mg::bench {
namespace {
// The settings of `c` (solver, time step, force options) on an empty wide platform.
SceneConfig probe_scene(const SceneConfig& c) {
  SceneConfig p = c;
  p.arena_diameter_d = 200;
  p.impulse_force_fw = 0, p.t_off_s = 0, p.min_time_s = 0, p.ke_threshold_fwd = 0, p.t_max_s = 100;
  p.mixture = "DD";
  p.grains.clear();
  return p;
}
GrainSpec at(int type, double x, double vx = 0) {
  GrainSpec g;
  g.type = type, g.x_d = x, g.vx_dps = vx;
  return g;
}
}  // namespace

double contact_time_error(const SceneConfig& settings) {
  SceneConfig c = probe_scene(settings);
  c.base_friction = BaseFriction::None;
  c.magnetic_prefactor = 1.62, c.dipole_ratio = 1, c.dipole_type2 = 1;
  const double r0 = 3.0;
  c.grains = {at(1, -r0 / 2), at(2, r0 / 2)};
  const double a = 2 * 1.62 * units::kWeight_N / units::kGrainMass_kg;
  double r = r0, v = 0, t = 0;
  const double h = 1e-5;
  auto acc = [&](double rr) { return -a / std::pow(rr, 4); };
  while (r > 1.0) {
    const double k1r = v, k1v = acc(r), k2r = v + 0.5 * h * k1v, k2v = acc(r + 0.5 * h * k1r);
    const double k3r = v + 0.5 * h * k2v, k3v = acc(r + 0.5 * h * k2r), k4r = v + h * k3v, k4v = acc(r + h * k3r);
    r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r), v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v), t += h;
  }
  physics::Simulation sim(c, initial_state(c));
  while (sim.state().time_s < 100) {
    sim.step();
    const auto& g = sim.state().grains;
    if (std::hypot(g[0].x_d - g[1].x_d, g[0].y_d - g[1].y_d) <= 1.0) break;
  }
  return (sim.state().time_s - t) / t;
}

double sliding_distance_error(const SceneConfig& settings) {
  SceneConfig c = probe_scene(settings);
  c.magnetic_prefactor = 0;
  const double v0 = 2.0;
  c.grains = {at(1, 0, v0)};
  physics::Simulation sim(c, initial_state(c));
  while (sim.state().time_s < 100) {
    sim.step();
    const Grain& g = sim.state().grains[0];
    if (std::hypot(g.vx_dps, g.vy_dps) < 1e-9) break;
  }
  const double expected = v0 * v0 / (2 * c.base_friction_coefficient * units::kG_mps2);
  return (sim.state().grains[0].x_d - expected) / expected;
}

double magnetic_force_error(const SceneConfig& settings, const State& s) {
  std::vector<double> x, y, mu, ex, ey, fx, fy;
  for (const Grain& g : s.grains)
    if (g.mu != 0) x.push_back(g.x_d), y.push_back(g.y_d), mu.push_back(g.mu);
  const double k = settings.magnetic_prefactor * units::kWeight_N;
  physics::magnetic_forces({k}, x, y, mu, ex, ey);
  physics::magnetic_forces({k, settings.magnetic_cutoff_d, settings.cell_list, settings.force_precision}, x, y, mu, fx, fy);
  double num = 0, den = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    num += (fx[i] - ex[i]) * (fx[i] - ex[i]) + (fy[i] - ey[i]) * (fy[i] - ey[i]);
    den += ex[i] * ex[i] + ey[i] * ey[i];
  }
  return den > 0 ? std::sqrt(num / den) : 0;
}

}  // namespace mg::bench
