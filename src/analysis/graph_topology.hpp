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

// The longest shortest path found by a double breadth-first search from the first member
// (exact for trees; a lower bound for graphs with cycles), its nodes in order along it.
// Ties go to the smallest node index, so the path is a function of the graph alone.
std::vector<int> backbone_path(const Adjacency& adj, const std::vector<int>& members);
// Nodes on that path.
int backbone_grains(const Adjacency& adj, const std::vector<int>& members);

// Side branches of a connected component off its backbone `path`: the connected pieces left
// when the path is removed that reach at least `min_depth` hops from the path (an arm of
// that many grains) and touch it only locally, at path positions at most `max_span` apart
// (one junction grain, or two or three neighbours of a kink), with at least `min_depth`
// path grains on either side of the junction. A piece touching the path over a longer
// stretch is a loop or a second strand beside the path, not a branch.
int count_side_branches(const Adjacency& adj, const std::vector<int>& members, const std::vector<int>& path,
                        int min_depth, int max_span);

}  // namespace mg::analysis
