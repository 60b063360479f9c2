#pragma once
// Pure graph helpers for the analysis: adjacency lists, connected components and the
// topological features the shape classes use (docs/analysis.md "Shape classes").

#include <vector>

#include "analysis/contact_graph.hpp"

namespace mg::analysis {

// Neighbour lists, ascending, one per node.
using Adjacency = std::vector<std::vector<int>>;
Adjacency adjacency(const ContactGraph& g);

// Connected components sorted by size (largest first), ties by smallest member; members
// ascending. Every node is in exactly one component (isolated nodes are singletons).
std::vector<std::vector<int>> connected_components(const Adjacency& adj);

// Long arms of a connected component: chains that start at a degree-1 node and run through
// degree-2 nodes up to (not including) a node of degree >= 3, holding at least
// `min_arm_grains` nodes. A bare path (no node of degree >= 3) has 2 arms when it has at
// least `min_arm_grains` nodes, else 0.
int count_long_arms(const Adjacency& adj, const std::vector<int>& members, int min_arm_grains);

// Nodes on the longest shortest path found by a double breadth-first search from the
// first member (exact for trees; a lower bound for graphs with cycles).
int backbone_grains(const Adjacency& adj, const std::vector<int>& members);

}  // namespace mg::analysis
