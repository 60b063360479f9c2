#pragma once
// The 2D gyration tensor of a set of grain centroids (docs/analysis.md "Size and shape").

#include <vector>

#include "scene/state.hpp"

namespace mg::analysis {

struct Gyration {
  double l1_d2 = 0, l2_d2 = 0;   // eigenvalues of S = <(r - r_c)(r - r_c)^T>, l1 >= l2, in d^2
  double radius_of_gyration_d = 0;  // sqrt(l1 + l2)
  double asphericity = 0;        // (l1 - l2)^2 / (l1 + l2)^2 in [0, 1]; 0 for a single grain
};

// Gyration of the centroids of s.grains[m] for m in members (grains as points).
Gyration gyration(const State& s, const std::vector<int>& members);

}  // namespace mg::analysis
