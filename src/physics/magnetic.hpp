#pragma once
// Magnetic forces on all grains that carry a dipole, from flat arrays of positions.

#include <vector>

#include "scene/config.hpp"

namespace mg::physics {

struct MagneticOptions {
  double k_N = 0;            // prefactor k = magnetic_prefactor * F_w, newtons
  double cutoff_d = 0;       // 0: every pair; > 0: pairs farther apart than this are skipped
  bool cell_list = false;    // find the pairs within the cutoff through a cell list
  ForcePrecision precision = ForcePrecision::Double;
};

// Positions (d) and signed dipoles of the grains that have one; forces out in newtons.
// Sizes of x, y, mu must agree; fx, fy are resized and overwritten.
void magnetic_forces(const MagneticOptions& opt, const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& mu, std::vector<double>& fx, std::vector<double>& fy);

}  // namespace mg::physics
