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
// Breadth-first search from `src` over its component: hop counts and the parent of each
// node on a shortest path back to `src` (the first neighbour, in ascending order, to reach
// it). `dist` and `parent` are keyed by node, so the cost is proportional to the
// component, not to the whole graph.
struct Sweep {
  std::unordered_map<int, int> dist, parent;
  int far = 0;  // farthest node from src, smallest index among ties
};

Sweep sweep_from(const Adjacency& adj, int src) {
  Sweep s;
  s.dist[src] = 0;
  s.far = src;
  std::queue<int> q;
  q.push(src);
  while (!q.empty()) {
    const int v = q.front();
    q.pop();
    const int dv = s.dist[v];
    if (dv > s.dist[s.far] || (dv == s.dist[s.far] && v < s.far)) s.far = v;
    for (int w : adj[v]) {
      if (s.dist.emplace(w, dv + 1).second) {
        s.parent[w] = v;
        q.push(w);
      }
    }
  }
  return s;
}
}  // namespace

std::vector<int> backbone_path(const Adjacency& adj, const std::vector<int>& members) {
  if (members.empty()) return {};
  const int a = sweep_from(adj, members.front()).far;
  const Sweep s = sweep_from(adj, a);
  std::vector<int> path{s.far};
  while (path.back() != a) path.push_back(s.parent.at(path.back()));
  return path;
}

int backbone_grains(const Adjacency& adj, const std::vector<int>& members) {
  return static_cast<int>(backbone_path(adj, members).size());
}

int count_side_branches(const Adjacency& adj, const std::vector<int>& members, const std::vector<int>& path,
                        int min_depth, int max_span) {
  std::unordered_map<int, int> pos;  // node -> position along the path
  for (std::size_t k = 0; k < path.size(); ++k) pos[path[k]] = static_cast<int>(k);
  // Hops from the path (multi-source breadth-first search).
  std::unordered_map<int, int> depth;
  std::queue<int> q;
  for (int v : path) depth[v] = 0, q.push(v);
  while (!q.empty()) {
    const int v = q.front();
    q.pop();
    for (int w : adj[v])
      if (depth.emplace(w, depth[v] + 1).second) q.push(w);
  }
  int branches = 0;
  std::unordered_map<int, char> seen;
  std::vector<int> stack;
  for (int root : members) {
    if (pos.count(root) || seen.count(root)) continue;
    int deepest = 0, first = static_cast<int>(path.size()), last = -1;
    seen[root] = 1;
    stack.push_back(root);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      deepest = std::max(deepest, depth.at(v));
      for (int w : adj[v]) {
        if (const auto p = pos.find(w); p != pos.end()) {
          first = std::min(first, p->second);
          last = std::max(last, p->second);
        } else if (seen.emplace(w, 1).second) {
          stack.push_back(w);
        }
      }
    }
    // A junction between two stretches of the path of min_depth grains at least: in a tree
    // always so (the path is its longest), in a cluster with cycles it keeps a bump beside
    // the end of an estimated path from counting as a third arm.
    const int path_end = static_cast<int>(path.size()) - 1;
    if (deepest >= min_depth && last - first <= max_span && first >= min_depth && path_end - last >= min_depth)
      ++branches;
  }
  return branches;
}

}  // namespace mg::analysis
