// Numerical stability on hard cases. Each must end with no NaN or Inf, every grain
// inside the arena, the largest overlap under 2% of d, and bounded energy: at every step the
// kinetic plus magnetic energy KE + U, U = sum k mu_a mu_b / (3 r^3), stays below its start
// value plus the work the impulses can have done (sum of J.v + J^2/2m over impulses), plus 2%
// of the magnetic energy scale and 1 J: friction and restitution only take energy out, so an
// excess would be energy made by the solver. (Grains started overlapping are pushed apart by
// Box2D's position correction, which does work against the dipoles: there the energy account
// starts once the overlap is under 2% of d.)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/contact_graph.hpp"
#include "analysis/overlap.hpp"
#include "physics/guard.hpp"
#include "physics/runner.hpp"
#include "physics_support.hpp"

using namespace mg;

namespace {
struct Outcome {
  physics::StopReason reason;
  double max_overlap_d = 0, final_overlap_d = 0;
  double worst_energy_excess_J = 0;  // max over steps of H(t) - (H(0) + W(t) + slack)
  bool all_inside = true;
};

double magnetic_energy_J(const SceneConfig& c, const State& s, double* scale = nullptr) {
  const double k = c.magnetic_prefactor * units::kWeight_N;
  double u = 0, a = 0;
  for (std::size_t i = 0; i < s.grains.size(); ++i)
    for (std::size_t j = i + 1; j < s.grains.size(); ++j) {
      const double r = std::hypot(s.grains[i].x_d - s.grains[j].x_d, s.grains[i].y_d - s.grains[j].y_d);
      const double e = k * s.grains[i].mu * s.grains[j].mu / (3 * r * r * r);
      u += e, a += std::abs(e);
    }
  if (scale) *scale = a;
  return u;
}

Outcome run_hard(const SceneConfig& c) {
  physics::Simulation sim(c, initial_state(c));
  Outcome o;
  double scale0 = 0, h0 = 0;
  bool baseline = false;
  auto start_account = [&](const State& st) {
    if (baseline || analysis::largest_overlap_d(st) >= 0.02) return;
    h0 = kinetic_energy_J(st) + magnetic_energy_J(c, st, &scale0);
    baseline = true;
  };
  start_account(sim.state());
  const double j_Ns = c.impulse_force_fw * units::kWeight_N * c.dt_s, m = units::kGrainMass_kg;
  double work_J = 0;
  State prev = sim.state();
  auto outcome = physics::run_until_stop(sim, [&](const physics::Simulation& s) {
    start_account(s.state());
    if (baseline && prev.step % c.period_steps == 0 && prev.time_s < c.t_off_s)
      for (const Grain& g : prev.grains) {
        const double a = c.frame == PropulsionFrame::Body ? g.angle_rad : c.lab_direction_rad;
        work_J += std::abs(j_Ns * (std::cos(a) * g.vx_dps + std::sin(a) * g.vy_dps)) + j_Ns * j_Ns / (2 * m);
      }
    const double h = s.kinetic_energy_J() + magnetic_energy_J(c, s.state());
    if (baseline) o.worst_energy_excess_J = std::max(o.worst_energy_excess_J, h - (h0 + work_J + 0.02 * scale0 + 1.0));
    if (s.state().step % 250 == 0) o.max_overlap_d = std::max(o.max_overlap_d, analysis::largest_overlap_d(s.state()));
    prev = s.state();
  });
  o.reason = outcome.reason;
  EXPECT_TRUE(baseline) << "the overlap never fell under 2% of d";
  for (const Grain& g : sim.state().grains) o.all_inside &= sim.state().arena.distance_inside_d(g.x_d, g.y_d) > 0;
  o.final_overlap_d = analysis::largest_overlap_d(sim.state());
  o.max_overlap_d = std::max(o.max_overlap_d, o.final_overlap_d);
  return o;
}

// 100 grains at the paper's packing fraction, propelled for 3 s.
SceneConfig small_scene(const char* mixture, double mu1, double ratio = 1.0) {
  SceneConfig c;
  c.mixture = mixture;
  c.n_grains = 100;
  c.arena_diameter_d = 26;
  c.t_off_s = 3;
  c.t_max_s = 30;
  c.dipole_ratio = mu1;
  c.mix_ratio = ratio;
  c.seed = 3;
  return c;
}

void expect_stable(const Outcome& o, const std::string& what) {
  EXPECT_NE(o.reason, physics::StopReason::Unstable) << what;
  EXPECT_TRUE(o.all_inside) << what;
  EXPECT_LT(o.final_overlap_d, 0.02) << what;
  EXPECT_LT(o.max_overlap_d, 0.02) << what;
  EXPECT_LE(o.worst_energy_excess_J, 0.0) << what;
}
}  // namespace

// mu_1/mu_2 = 20 at phi_1/phi_2 = 1, disks and triangles: strong attraction and repulsion.
TEST(HardCases, DipoleRatioTwentyStaysStable) {
  for (const char* m : {"DD", "TT", "TD"}) expect_stable(run_hard(small_scene(m, 20)), m);
}

// Two triangles with mu_1/mu_2 = 20 released tip to tip and tip to face, 0.01 d apart.
TEST(HardCases, TrianglesTipToTipAndTipToFaceStayStable) {
  const double R = geometry::kTriangleCircumradius_d, r = geometry::kTriangleInradius_d;
  for (bool tip_to_face : {false, true}) {
    SceneConfig c = mg::testing::bare_scene();
    c.mixture = "TT";
    c.magnetic_prefactor = 1.62;
    c.dipole_ratio = 20;
    c.t_max_s = 5;
    // Grain 0's vertex 0 points at +x; grain 1 shows its vertex (angle pi) or its face (angle 0).
    const double x1 = R + (tip_to_face ? r : R) + 0.01;
    c.grains = {mg::testing::grain(1, 0, 0), mg::testing::grain(2, x1, 0, 0, 0, 0, tip_to_face ? 0.0 : units::kPi)};
    expect_stable(run_hard(c), tip_to_face ? "tip to face" : "tip to tip");
  }
}

// Every grain propelled the same way in the lab frame (+x), pressed against the wall for 3 s.
TEST(HardCases, EveryGrainDrivenAgainstTheWallStaysStable) {
  for (const char* m : {"DD", "TT"}) {
    SceneConfig c = small_scene(m, 5);
    c.frame = PropulsionFrame::Lab;
    expect_stable(run_hard(c), m);
  }
}

// Two unlike disks (and a disk and a triangle) started overlapping by 0.2 d are pushed apart
// and end touching, overlap under 2% of d.
TEST(HardCases, GrainsStartedOverlappingByPointTwoSeparate) {
  for (const char* m : {"DD", "DT"}) {
    SceneConfig c = mg::testing::bare_scene();
    c.mixture = m;
    c.magnetic_prefactor = 1.62;
    c.t_max_s = 3;
    const double contact = m[1] == 'D' ? 1.0 : 0.5 + geometry::kTriangleInradius_d;
    // The triangle (type 2) shows its face (angle pi puts vertex 0 away from the disk at -x).
    c.grains = {mg::testing::grain(1, 0, 0), mg::testing::grain(2, contact - 0.2, 0, 0, 0, 0, 0)};
    const Outcome o = run_hard(c);
    expect_stable(o, m);
  }
}

// dt four times larger (4 ms) on the 100-grain scene at mu_1/mu_2 = 5 stays stable.
TEST(HardCases, FourTimesLargerTimeStepStaysStable) {
  for (const char* m : {"DD", "TT"}) {
    SceneConfig c = small_scene(m, 5);
    c.dt_s = 0.004;
    expect_stable(run_hard(c), m);
  }
}

// The run-time guard: two dipoles at the very same point make a 0/0 force, a NaN; the run
// stops with a message naming the step and the grain, and state() is the last good state.
TEST(HardCases, GuardStopsOnNanAndKeepsLastGoodState) {
  SceneConfig c = mg::testing::bare_scene();
  c.arena_diameter_d = 45;
  c.magnetic_prefactor = 1.62;
  c.grains = {mg::testing::grain(1, 0, 0), mg::testing::grain(2, 0, 0)};
  physics::Simulation sim(c, initial_state(c));
  const auto out = physics::run_until_stop(sim);
  ASSERT_EQ(out.reason, physics::StopReason::Unstable);
  EXPECT_NE(out.message.find("step "), std::string::npos) << out.message;
  EXPECT_NE(out.message.find("grain 0 has a NaN or Inf"), std::string::npos) << out.message;
  for (const Grain& g : sim.state().grains) {
    EXPECT_TRUE(std::isfinite(g.x_d) && std::isfinite(g.vx_dps));
    EXPECT_LT(std::hypot(g.x_d, g.y_d), sim.state().arena.circumradius_d);
  }
}

// The guard's test itself: a centroid outside the arena's circumcircle, or any NaN or Inf in
// a grain, is named with the step and the grain; a state with every grain inside passes.
TEST(HardCases, GuardNamesTheStepAndTheGrainThatLeftTheArenaOrWentNonFinite) {
  SceneConfig c = mg::testing::bare_scene();
  c.arena_diameter_d = 10;
  c.grains = {mg::testing::grain(1, 0, 0), mg::testing::grain(2, 2, 0)};
  State s = initial_state(c);
  EXPECT_EQ(physics::guard_message(s, 7), "");
  const double R_d = s.arena.circumradius_d;
  s.grains[1].x_d = R_d + 0.01;
  EXPECT_EQ(physics::guard_message(s, 7).rfind("step 7: grain 1 left the arena at (", 0), 0u) << physics::guard_message(s, 7);
  s.grains[1].x_d = 2;
  s.grains[0].omega_radps = std::numeric_limits<double>::infinity();
  EXPECT_EQ(physics::guard_message(s, 8), "step 8: grain 0 has a NaN or Inf at (0, 0)");
}

// Sleeping changes nothing it should not: 60 grains propelled for 2 s then relaxing until
// min_time 30 s. With sleeping the run stops "at_rest" once every grain sleeps (about 4 s);
// without, it steps to 30 s. The contact graphs agree exactly, and final positions within
// 0.05 d: a grain moves at most 0.005 d below Box2D's sleep tolerance (0.01 d/s) in the
// 0.5 s before its island sleeps, but without sleeping the grains creep on below it; over
// seeds 1 to 8 of this scene the largest difference was 0.030 d (seed 2, run here), the
// others 0.0001 to 0.0096 d, and every contact graph was the same.
TEST(Sleeping, StoppingAtRestGivesTheStateOfTheFullRelaxation) {
  SceneConfig c;
  c.seed = 2;
  c.n_grains = 60, c.arena_diameter_d = 20, c.t_off_s = 2, c.dipole_ratio = 3, c.min_time_s = 30;
  physics::Simulation with(c, initial_state(c));
  EXPECT_EQ(physics::run_until_stop(with).reason, physics::StopReason::AtRest);
  EXPECT_LT(with.state().time_s, 10.0);
  c.sleep = false;
  physics::Simulation without(c, initial_state(c));
  EXPECT_EQ(physics::run_until_stop(without).reason, physics::StopReason::KineticEnergy);
  EXPECT_GE(without.state().time_s, 30.0);
  ASSERT_EQ(with.state().grains.size(), 60u);
  for (std::size_t i = 0; i < with.state().grains.size(); ++i) {
    const Grain &a = with.state().grains[i], &b = without.state().grains[i];
    EXPECT_LT(std::hypot(a.x_d - b.x_d, a.y_d - b.y_d), 0.05) << i;
  }
  EXPECT_EQ(analysis::geometric_contacts(with.state()).edges, analysis::geometric_contacts(without.state()).edges);
}
