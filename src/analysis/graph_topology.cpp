// Pure graph helpers (graph_topology.hpp).

#include "analysis/graph_topology.hpp"

#include <algorithm>
#include <queue>
#include <unordered_map>

namespace mg::analysis {

Adjacency adjacency(const ContactGraph& g) {
  Adjacency adj(g.n);
  for (const auto& [i, j] : g.edges) {
    adj[i].push_back(j);
    adj[j].push_back(i);
  }
  for (auto& nb : adj) std::sort(nb.begin(), nb.end());
  return adj;
}

std::vector<std::vector<int>> connected_components(const Adjacency& adj) {
  const int n = static_cast<int>(adj.size());
  std::vector<char> seen(n, 0);
  std::vector<std::vector<int>> comps;
  std::vector<int> stack;
  for (int root = 0; root < n; ++root) {
    if (seen[root]) continue;
    std::vector<int> comp;
    seen[root] = 1;
    stack.push_back(root);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      comp.push_back(v);
      for (int w : adj[v]) {
        if (!seen[w]) { seen[w] = 1; stack.push_back(w); }
      }
    }
    std::sort(comp.begin(), comp.end());
    comps.push_back(std::move(comp));
  }
  // Roots are visited in ascending order, so comps are ordered by smallest member already;
  // a stable sort by size keeps that order among equal sizes.
  std::stable_sort(comps.begin(), comps.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return comps;
}

int count_long_arms(const Adjacency& adj, const std::vector<int>& members, int min_arm_grains) {
  int max_deg = 0;
  for (int v : members) max_deg = std::max(max_deg, static_cast<int>(adj[v].size()));
  if (max_deg <= 2) {
    // A path or a ring: a path has two ends, a ring none.
    const bool ring = std::all_of(members.begin(), members.end(), [&](int v) { return adj[v].size() == 2; });
    if (ring || members.size() < 2) return 0;
    return static_cast<int>(members.size()) >= min_arm_grains ? 2 : 0;
  }
  int arms = 0;
  for (int leaf : members) {
    if (adj[leaf].size() != 1) continue;
    // Walk from the leaf through degree-2 nodes; a node of degree >= 3 ends the arm.
    int prev = leaf, cur = adj[leaf][0], length = 1;
    while (adj[cur].size() == 2) {
      const int next = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
      prev = cur;
      cur = next;
      ++length;
    }
    if (length >= min_arm_grains) ++arms;
  }
  return arms;
}

namespace {
// Farthest node from `src` by hop count (smallest index among ties), and the number of
// nodes on a shortest path to it. `dist` maps node -> hops for this component only, so the
// cost is proportional to the component, not to the whole graph.
std::pair<int, int> farthest(const Adjacency& adj, int src) {
  std::unordered_map<int, int> dist{{src, 0}};
  std::queue<int> q;
  q.push(src);
  int far = src;
  while (!q.empty()) {
    const int v = q.front();
    q.pop();
    const int dv = dist[v];
    if (dv > dist[far] || (dv == dist[far] && v < far)) far = v;
    for (int w : adj[v]) {
      if (dist.emplace(w, dv + 1).second) q.push(w);
    }
  }
  return {far, dist[far] + 1};
}
}  // namespace

int backbone_grains(const Adjacency& adj, const std::vector<int>& members) {
  if (members.empty()) return 0;
  return farthest(adj, farthest(adj, members.front()).first).second;
}

}  // namespace mg::analysis
