#include "render/cluster_coloring.hpp"

#include <algorithm>
#include <numeric>

namespace mg::render {

std::vector<std::vector<int>> cluster_neighbours(const State& s, const analysis::Analysis& a, double reach_d) {
  const std::size_t n = s.grains.size();
  std::vector<std::vector<int>> out(a.clusters.size());
  auto big = [&](int c) { return a.clusters[static_cast<std::size_t>(c)].members.size() >= 2; };
  const double limit = (1.0 + reach_d) * (1.0 + reach_d);
  for (std::size_t i = 0; i < n; ++i) {
    const int ci = a.cluster[i];
    if (!big(ci)) continue;
    for (std::size_t j = i + 1; j < n; ++j) {
      const int cj = a.cluster[j];
      if (cj == ci || !big(cj)) continue;
      const double dx = s.grains[i].x_d - s.grains[j].x_d, dy = s.grains[i].y_d - s.grains[j].y_d;
      if (dx * dx + dy * dy > limit) continue;
      out[static_cast<std::size_t>(ci)].push_back(cj);
      out[static_cast<std::size_t>(cj)].push_back(ci);
    }
  }
  for (auto& v : out) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  return out;
}

int free_slot(const std::vector<int>& neighbour_slots, int n_slots, const std::vector<int>& use) {
  std::vector<int> taken(static_cast<std::size_t>(n_slots), 0);
  for (int slot : neighbour_slots)
    if (slot >= 0 && slot < n_slots) ++taken[static_cast<std::size_t>(slot)];
  int best = 0;
  auto key = [&](int k) {
    const auto i = static_cast<std::size_t>(k);
    return std::pair{taken[i], use.empty() ? 0 : use[i]};
  };
  for (int k = 1; k < n_slots; ++k)
    if (key(k) < key(best)) best = k;
  return best;
}

std::vector<int> greedy_cluster_slots(const State& s, const analysis::Analysis& a, int n_slots) {
  const auto neighbours = cluster_neighbours(s, a);
  std::vector<int> order(a.clusters.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return a.clusters[static_cast<std::size_t>(x)].members.size() > a.clusters[static_cast<std::size_t>(y)].members.size();
  });
  std::vector<int> slot(a.clusters.size(), -1), use(static_cast<std::size_t>(n_slots), 0);
  for (int c : order) {
    if (a.clusters[static_cast<std::size_t>(c)].members.size() < 2) continue;
    std::vector<int> around;
    for (int m : neighbours[static_cast<std::size_t>(c)]) around.push_back(slot[static_cast<std::size_t>(m)]);
    slot[static_cast<std::size_t>(c)] = free_slot(around, n_slots, use);
    ++use[static_cast<std::size_t>(slot[static_cast<std::size_t>(c)])];
  }
  std::vector<int> per_grain(s.grains.size(), -1);
  for (std::size_t g = 0; g < per_grain.size(); ++g) per_grain[g] = slot[static_cast<std::size_t>(a.cluster[g])];
  return per_grain;
}

}  // namespace mg::render
