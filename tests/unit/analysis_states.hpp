#pragma once
// Hand-built states for the analysis tests: grains placed exactly touching on lattices and
// chains (no physics). Lengths in d; disks touch at centre distance 1.0 d.

#include <cmath>
#include <vector>

#include "scene/state.hpp"

namespace mg::analysis::test {

inline Grain disk(double x, double y, int type = 1) {
  Grain g;
  g.type = type;
  g.shape = Shape::disk();
  g.mu = type == 1 ? 1.0 : -1.0;
  g.x_d = x;
  g.y_d = y;
  return g;
}

inline Grain triangle(double x, double y, double angle, int type = 1) {
  Grain g = disk(x, y, type);
  g.shape = Shape::triangle();
  g.angle_rad = angle;
  return g;
}

inline State state_of(std::vector<Grain> grains) {
  State s;
  s.grains = std::move(grains);
  return s;
}

// nx by ny disks on a square lattice of spacing 1 d; grain (i, j) has index j * nx + i.
inline State square_patch(int nx, int ny) {
  std::vector<Grain> g;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) g.push_back(disk(i, j, (i + j) % 2 == 0 ? 1 : 2));
  return state_of(g);
}

// Disks on a triangular lattice of spacing 1 d inside a hexagon of `rings` rings around a
// centre grain (index 0): 1 + 3 rings (rings + 1) grains.
inline State hex_patch(int rings) {
  std::vector<Grain> g{disk(0, 0)};
  for (int q = -rings; q <= rings; ++q)
    for (int r = -rings; r <= rings; ++r) {
      if (std::abs(q + r) > rings || (q == 0 && r == 0)) continue;
      g.push_back(disk(q + 0.5 * r, r * std::sqrt(3.0) / 2.0, 2));
    }
  return state_of(g);
}

// A straight chain of n disks along x starting at (x0, y0).
inline std::vector<Grain> chain(int n, double x0 = 0, double y0 = 0) {
  std::vector<Grain> g;
  for (int i = 0; i < n; ++i) g.push_back(disk(x0 + i, y0, i % 2 == 0 ? 1 : 2));
  return g;
}

// Arms of `length` disks leaving the point (x0, y0) at the given angles (radians), touching
// each other along each arm; the centre grain itself is not included.
inline std::vector<Grain> arms(double x0, double y0, const std::vector<double>& angles, int length) {
  std::vector<Grain> g;
  for (double a : angles)
    for (int k = 1; k <= length; ++k) g.push_back(disk(x0 + k * std::cos(a), y0 + k * std::sin(a), 2));
  return g;
}

// The cluster the classifier once called globular: 17 disks of the final state of a
// mu_1/mu_2 = 5 run of the default scene (DD, seed 1, 300 grains, the clean start of 0.02 d
// then in use), as written to its final.xyz: a chain of 12 on its backbone with a small
// compact lobe at each end (21 contacts, 5 independent cycles, asphericity 0.631, R_g 2.83 d).
// Shared by the shape tests (docs/analysis.md) and the gallery's (docs/rendering.md).
inline State lobed_chain_of_a_mu5_run() {
  struct At {
    double x_d, y_d;
    int type;
  };
  const At at[] = {
      {15.583532333374023, 15.506899833679199, 1},
      {13.107425689697266, 14.958985328674316, 1},
      {13.603294372558594, 13.023895263671875, 1},
      {13.870439529418945, 16.5076904296875, 1},
      {13.287873268127441, 11.086031913757324, 1},
      {15.207944869995117, 10.801342964172363, 1},
      {15.628830909729004, 9.1221246719360352, 1},
      {13.257929801940918, 12.085440635681152, 2},
      {15.902727127075195, 10.083844184875488, 2},
      {13.037777900695801, 15.953937530517578, 2},
      {13.314127922058105, 13.980606079101562, 2},
      {13.23176383972168, 17.271337509155273, 2},
      {12.135502815246582, 15.193398475646973, 2},
      {14.932864189147949, 9.8401594161987305, 2},
      {14.212646484375, 10.705587387084961, 2},
      {14.781618118286133, 16.100521087646484, 2},
      {13.937768936157227, 15.510128021240234, 2},
  };
  std::vector<Grain> g;
  for (const At& a : at) g.push_back(disk(a.x_d, a.y_d, a.type));
  return state_of(g);
}

inline State rotated(State s, double angle) {
  const double c = std::cos(angle), sn = std::sin(angle);
  for (Grain& g : s.grains) {
    const double x = g.x_d, y = g.y_d;
    g.x_d = c * x - sn * y;
    g.y_d = sn * x + c * y;
    g.angle_rad += angle;
  }
  return s;
}

}  // namespace mg::analysis::test
