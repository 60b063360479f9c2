#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "analysis/contact_graph.hpp"
#include "analysis_states.hpp"
#include "core/rng.hpp"

namespace {
using namespace mg;
using namespace mg::analysis;
using namespace mg::analysis::test;
const double kPi = units::kPi;
const double kRin = geometry::kTriangleInradius_d;
const double kRc = geometry::kTriangleCircumradius_d;

// Two disks of radius 0.5 d with centres 1.5 d apart have a gap of 0.5 d (to 1e-12 d).
TEST(AnalysisSurfaceGap, DisksOnePointFiveApartHaveGapOneHalfWithin1e12) {
  EXPECT_NEAR(surface_gap_d(disk(0, 0), disk(1.5, 0)), 0.5, 1e-12);
  EXPECT_NEAR(surface_gap_d(disk(0, 0), disk(0.6, 0.8)), 0.0, 1e-12);
  EXPECT_NEAR(surface_gap_d(disk(0, 0), disk(0.8, 0)), -0.2, 1e-12);  // overlap: minus depth
}

// Triangle with angle pi has a face at x = +r_in; with angle 0 a face at x = -r_in and a
// vertex at x = +R_c (geometry.hpp). Face to face at 2 r_in: gap 0 (to 1e-12 d), also
// when one slides along the other by less than half a side.
TEST(AnalysisSurfaceGap, TrianglesFaceToFaceAtTwiceInradiusTouchWithin1e12) {
  EXPECT_NEAR(surface_gap_d(triangle(0, 0, kPi), triangle(2 * kRin, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(surface_gap_d(triangle(0, 0, kPi), triangle(2 * kRin, 0.3, 0)), 0.0, 1e-12);
  EXPECT_NEAR(surface_gap_d(triangle(0, 0, kPi), triangle(2 * kRin + 0.25, 0, 0)), 0.25, 1e-12);
}

// Vertex of one triangle towards the face of another at centre distance D: gap D - R_c - r_in;
// vertex to vertex: D - 2 R_c (1e-12 d).
TEST(AnalysisSurfaceGap, TriangleVertexToFaceAndVertexToVertexMatchGeometryWithin1e12) {
  const double D = 1.8;
  EXPECT_NEAR(surface_gap_d(triangle(0, 0, 0), triangle(D, 0, 0)), D - kRc - kRin, 1e-12);
  EXPECT_NEAR(surface_gap_d(triangle(0, 0, 0), triangle(D, 0, kPi)), D - 2 * kRc, 1e-12);
  EXPECT_NEAR(surface_gap_d(triangle(0, 0, 0), triangle(D, 0.2, kPi)), std::hypot(D - 2 * kRc, 0.2), 1e-12);
  // Rotating the whole pair about the origin changes nothing.
  const State s = rotated(state_of({triangle(0, 0, 0), triangle(D, 0, 0)}), 0.7);
  EXPECT_NEAR(surface_gap_d(s.grains[0], s.grains[1]), D - kRc - kRin, 1e-12);
}

// Disk against a triangle face: gap D - r_in - 0.5 (docs/model.md: touching at 0.8888 d);
// against a vertex: D - R_c - 0.5 (1e-12 d). Order of the arguments does not matter.
TEST(AnalysisSurfaceGap, DiskToTriangleFaceAndVertexMatchGeometryWithin1e12) {
  EXPECT_NEAR(surface_gap_d(disk(1.2, 0), triangle(0, 0, kPi)), 1.2 - kRin - 0.5, 1e-12);
  EXPECT_NEAR(surface_gap_d(triangle(0, 0, kPi), disk(1.2, 0)), 1.2 - kRin - 0.5, 1e-12);
  EXPECT_NEAR(surface_gap_d(disk(kRin + 0.5, 0), triangle(0, 0, kPi)), 0.0, 1e-12);
  EXPECT_NEAR(surface_gap_d(disk(1.6, 0), triangle(0, 0, 0)), 1.6 - kRc - 0.5, 1e-12);
}

// Overlaps give minus the penetration depth (the shortest translation that separates):
// a disk centred inside a triangle at its centroid needs r_in + 0.5; triangles pushed 0.1 d
// into each other face to face need 0.1 (1e-12 d).
TEST(AnalysisSurfaceGap, OverlapsGiveMinusPenetrationDepthWithin1e12) {
  EXPECT_NEAR(surface_gap_d(disk(0, 0), triangle(0, 0, 0.3)), -(kRin + 0.5), 1e-12);
  EXPECT_NEAR(surface_gap_d(disk(0.2, 0), triangle(0, 0, kPi)), -(kRin - 0.2 + 0.5), 1e-12);
  EXPECT_NEAR(surface_gap_d(triangle(0, 0, kPi), triangle(2 * kRin - 0.1, 0, 0)), -0.1, 1e-12);
  EXPECT_LT(surface_gap_d(triangle(0, 0, 0.2), triangle(0.1, 0.05, 1.9)), 0.0);
}

// Independent check: for separated pairs the gap equals the distance between the boundaries
// sampled every 3.4e-3 d along triangle edges (vertices included) and 3.1e-3 d around disks:
// the closest points then sit within half a spacing of a sample along a boundary tangent, so
// the sampling error is second order, below 1e-3 d. The gap is
// symmetric in its arguments to 1e-12 d. 150 random pairs from mg::Rng(11).
TEST(AnalysisSurfaceGap, MatchesSampledBoundaryDistanceWithin1e3OnRandomPairs) {
  auto boundary = [](const Grain& g) {
    std::vector<geometry::Vec2> pts;
    if (g.shape == Shape::disk()) {
      const int m = 1000;
      for (int k = 0; k < m; ++k) {
        const double a = 2 * kPi * k / m;
        pts.push_back({g.x_d + 0.5 * std::cos(a), g.y_d + 0.5 * std::sin(a)});
      }
    } else {
      const int m = 400;
      std::array<geometry::Vec2, kMaxPolygonVertices> v{};
      geometry::world_vertices(g.shape, g.x_d, g.y_d, g.angle_rad, v);
      for (int e = 0; e < 3; ++e)
        for (int k = 0; k < m; ++k) {
          const double t = static_cast<double>(k) / m;
          const auto& p = v[e];
          const auto& q = v[(e + 1) % 3];
          pts.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
        }
    }
    return pts;
  };
  Rng rng(11);
  int separated = 0;
  for (int trial = 0; trial < 150; ++trial) {
    auto random_grain = [&] {
      const double x = rng.uniform(-1.2, 1.2), y = rng.uniform(-1.2, 1.2), a = rng.uniform(-kPi, kPi);
      return rng.below(2) == 0 ? disk(x, y) : triangle(x, y, a);
    };
    const Grain a = random_grain(), b = random_grain();
    const double gap = surface_gap_d(a, b);
    EXPECT_NEAR(gap, surface_gap_d(b, a), 1e-12);
    if (gap <= 0.01) continue;  // sampled distance only checks separated pairs
    ++separated;
    const auto pa = boundary(a), pb = boundary(b);
    // The closest point of b to a sampled point of a: distance to b's boundary.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < pa.size(); ++i)
      for (std::size_t j = 0; j < pb.size(); ++j)
        best = std::min(best, std::hypot(pa[i].x - pb[j].x, pa[i].y - pb[j].y));
    EXPECT_NEAR(gap, best, 1e-3) << "trial " << trial;
    EXPECT_LE(gap, best + 1e-12);  // the exact distance is never above a sampled one
  }
  EXPECT_GT(separated, 30);
}

}  // namespace
