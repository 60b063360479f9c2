#pragma once
// Cluster colours that tell neighbours apart (docs/rendering.md, "Colour modes"): clusters
// whose grains come within a reach of each other are neighbours, and a greedy colouring of
// that proximity graph gives neighbours different palette slots. GL-free.

#include <vector>

#include "analysis/analysis.hpp"
#include "scene/state.hpp"

namespace mg::render {

// Clusters closer than this (surface to surface, in d) are neighbours: 3 d, a gap a reader
// sees as "next to".
inline constexpr double kNeighbourReach_d = 3.0;

// For each cluster of `a` (index into a.clusters), the other clusters of two or more
// grains with a grain whose centre lies within 1 + reach_d of one of its grains (a grain
// is at most 1 d across); empty for monomers. Sorted, no duplicates.
std::vector<std::vector<int>> cluster_neighbours(const State& s, const analysis::Analysis& a,
                                                 double reach_d = kNeighbourReach_d);

// A slot of 0..n_slots-1 for a cluster whose neighbours hold `neighbour_slots` (-1: none):
// the one fewest neighbours hold (none, while one is free); among those the one least used
// overall by `use` (optional, per slot); ties: the lowest.
int free_slot(const std::vector<int>& neighbour_slots, int n_slots, const std::vector<int>& use = {});

// Palette slot per grain for cluster colouring (RenderOptions::color_slot): -1 for
// monomers; clusters in order of size (largest first, ties by index) take free_slot().
std::vector<int> greedy_cluster_slots(const State& s, const analysis::Analysis& a, int n_slots);

}  // namespace mg::render
