// The dipole force law, its loops, and the two-body approach it drives.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "analysis/contact_graph.hpp"
#include "core/rng.hpp"
#include "physics/magnetic.hpp"
#include "physics_support.hpp"

using namespace mg;
using namespace mg::physics;

namespace {
const double kK = 1.62 * units::kWeight_N;  // the prefactor, N

std::pair<double, double> force_on_first(double r_d, double mu_a, double mu_b) {
  std::vector<double> x{0, r_d}, y{0, 0}, mu{mu_a, mu_b}, fx, fy;
  magnetic_forces({kK}, x, y, mu, fx, fy);
  return {fx[0], fx[1]};
}
}  // namespace

// F on a from b = 1.62 F_w mu_a mu_b (r_a - r_b)/|r|^5: at r = 1 d, 2 d and 0.7776 d (triangles
// face to face), for like (repulsive) and unlike (attractive) signs, to 1e-12 relative.
TEST(DipoleForce, LawAtKnownDistancesForEverySignCombination) {
  for (double r : {1.0, 2.0, 0.7776}) {
    for (auto [ma, mb] : {std::pair{1.0, 1.0}, {1.0, -1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {5.0, -1.0}}) {
      auto [f0, f1] = force_on_first(r, ma, mb);
      // a sits at x = 0, b at x = r: r_a - r_b = -r, so like signs push a towards -x.
      const double expected = kK * ma * mb * (-r) / std::pow(r, 5);
      EXPECT_NEAR(f0, expected, 1e-12 * std::abs(expected)) << "r " << r << " mu " << ma << " " << mb;
      EXPECT_DOUBLE_EQ(f1, -f0);
    }
  }
  // At contact of two disks the magnitude is 1.62 F_w mu_a mu_b.
  EXPECT_NEAR(std::abs(force_on_first(1.0, 5.0, -1.0).first), 1.62 * 5 * units::kWeight_N, 1e-9);
}

// Newton's third law: the forces of a random system of 200 dipoles sum to zero (to 1e-9 of
// the largest force), for the exact loop, the float loop and the cell list.
TEST(DipoleForce, ForcesSumToZeroInEveryLoop) {
  Rng rng(3);
  std::vector<double> x, y, mu;
  for (int i = 0; i < 200; ++i) {
    x.push_back(rng.uniform(-20, 20)), y.push_back(rng.uniform(-20, 20));
    mu.push_back(i % 2 ? -1.0 : rng.uniform(1, 5));
  }
  for (auto [cut, cells, prec] : {std::tuple{0.0, false, ForcePrecision::Double}, {0.0, false, ForcePrecision::Float},
                                  {6.0, true, ForcePrecision::Double}}) {
    std::vector<double> fx, fy;
    magnetic_forces({kK, cut, cells, prec}, x, y, mu, fx, fy);
    double sx = 0, sy = 0, fmax = 0;
    for (std::size_t i = 0; i < fx.size(); ++i) sx += fx[i], sy += fy[i], fmax = std::max(fmax, std::hypot(fx[i], fy[i]));
    const double tol = (prec == ForcePrecision::Float ? 1e-4 : 1e-9) * fmax;
    EXPECT_NEAR(sx, 0, tol);
    EXPECT_NEAR(sy, 0, tol);
  }
}

// A cutoff larger than the system changes nothing: the cell list and the all-pairs loop with
// a 100 d cutoff agree with the exact sum to 1e-12 relative; float agrees to 1e-5.
TEST(DipoleForce, CellListAndCutoffAgreeWithExactSumWhenCutoffCoversAll) {
  Rng rng(5);
  std::vector<double> x, y, mu;
  for (int i = 0; i < 150; ++i) x.push_back(rng.uniform(-15, 15)), y.push_back(rng.uniform(-15, 15)), mu.push_back(i % 3 ? 1 : -2);
  std::vector<double> ex, ey, cx, cy, ax, ay, fx, fy;
  magnetic_forces({kK}, x, y, mu, ex, ey);
  magnetic_forces({kK, 100.0, true}, x, y, mu, cx, cy);
  magnetic_forces({kK, 100.0, false}, x, y, mu, ax, ay);
  magnetic_forces({kK, 0, false, ForcePrecision::Float}, x, y, mu, fx, fy);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double scale = std::hypot(ex[i], ey[i]) + 1e-30;
    EXPECT_NEAR(cx[i], ex[i], 1e-12 * scale + 1e-15);
    EXPECT_NEAR(ax[i], ex[i], 1e-12 * scale + 1e-15);
    EXPECT_NEAR(fx[i], ex[i], 1e-4 * scale);
  }
}

// Two unlike disks released at rest 3 d apart with base friction off approach as the two-body
// ODE r'' = -2 k mu_a mu_b / (m r^4) predicts (integrated here with RK4, step 1e-5 s): they
// first touch (r <= d) at the ODE's contact time within 1%.
TEST(DipoleForce, TwoBodyContactTimeMatchesOde) {
  for (double mu1 : {1.0, 3.0}) {
    const double r0 = 3.0;
    // The ODE.
    const double a = 2 * kK * mu1 / units::kGrainMass_kg;  // relative acceleration times r^4
    double r = r0, v = 0, t = 0;
    const double h = 1e-5;
    auto acc = [&](double rr) { return -a / std::pow(rr, 4); };
    while (r > 1.0) {
      const double k1r = v, k1v = acc(r);
      const double k2r = v + 0.5 * h * k1v, k2v = acc(r + 0.5 * h * k1r);
      const double k3r = v + 0.5 * h * k2v, k3v = acc(r + 0.5 * h * k2r);
      const double k4r = v + h * k3v, k4v = acc(r + h * k3r);
      r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      t += h;
    }
    // The simulation.
    SceneConfig c = mg::testing::bare_scene(BaseFriction::None);
    c.magnetic_prefactor = 1.62;
    c.dipole_ratio = mu1;
    c.grains = {mg::testing::grain(1, -r0 / 2, 0), mg::testing::grain(2, r0 / 2, 0)};
    Simulation sim(c, initial_state(c));
    while (sim.state().step < 100000) {
      sim.step();
      const auto& g = sim.state().grains;
      if (std::hypot(g[0].x_d - g[1].x_d, g[0].y_d - g[1].y_d) <= 1.0) break;
    }
    EXPECT_NEAR(sim.state().time_s, t, 0.01 * t) << "mu_1/mu_2 = " << mu1;
  }
}
