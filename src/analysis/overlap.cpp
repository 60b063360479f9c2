#include "analysis/overlap.hpp"

#include <algorithm>

#include "analysis/contact_graph.hpp"

namespace mg::analysis {
double largest_overlap_d(const State& s) {
  double worst = 0;
  for (const auto& [i, j] : geometric_contacts(s, 0.0).edges)
    worst = std::max(worst, -surface_gap_d(s.grains[i], s.grains[j]));
  return worst;
}
}  // namespace mg::analysis
