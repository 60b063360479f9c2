#pragma once
// The contact graph of a state: a node per grain, an edge per touching pair (walls excluded).
//
// "Touching" (docs/analysis.md): two grains touch when the gap between their surfaces is at
// most `gap_tolerance_d`. Box2D's own touching contacts (physics layer) are the other
// source of edges; a test checks that the two agree on the shipped scenes.

#include <utility>
#include <vector>

#include "scene/state.hpp"

namespace mg::analysis {

// Default surface-gap tolerance, in d. Box2D counts two polygons as touching up to a gap of
// two skins (2 b2_polygonRadius = 0.02 d) and leaves resting triangle contacts right at that
// gap, so the tolerance must sit clearly above it: two skins plus two linear slops, 0.03 d
// (docs/analysis.md "Touching" has the measurements).
inline constexpr double kDefaultGapTolerance_d = 0.03;

struct ContactGraph {
  int n = 0;                                  // number of grains (nodes)
  std::vector<std::pair<int, int>> edges;     // i < j, sorted, no duplicates
};

// Surface gap between two grains in d (negative when they overlap).
double surface_gap_d(const Grain& a, const Grain& b);

// surface_gap_d(a, b) <= gap_tolerance_d, skipping the exact gap when the bounding circles
// are already further apart than the tolerance.
bool grains_touch(const Grain& a, const Grain& b, double gap_tolerance_d = kDefaultGapTolerance_d);

// Edges between grains whose surface gap is <= gap_tolerance_d.
ContactGraph geometric_contacts(const State& s, double gap_tolerance_d = kDefaultGapTolerance_d);

// A graph from an edge list (sorted and deduplicated here).
ContactGraph graph_from_edges(int n, std::vector<std::pair<int, int>> edges);

}  // namespace mg::analysis
