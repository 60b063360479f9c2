// Geometric contact graph (contact_graph.hpp, docs/analysis.md "Touching").
// Pairs are found with a uniform cell grid: a grain can only touch grains in its own or the
// eight neighbouring cells, so the search is O(N) for any spatially bounded state.

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/contact_graph.hpp"
#include "core/error.hpp"

namespace mg::analysis {

ContactGraph graph_from_edges(int n, std::vector<std::pair<int, int>> edges) {
  for (auto& [i, j] : edges) {
    if (i < 0 || j < 0 || i >= n || j >= n || i == j) {
      throw InputError("contact edge (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") is not a pair of distinct grains in [0, " + std::to_string(n) + ")");
    }
    if (i > j) std::swap(i, j);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return ContactGraph{n, std::move(edges)};
}

ContactGraph geometric_contacts(const State& s, double gap_tolerance_d) {
  const int n = static_cast<int>(s.grains.size());
  if (!std::isfinite(gap_tolerance_d) || gap_tolerance_d < 0) {
    throw InputError("contact gap tolerance must be a finite number >= 0 d, got " + std::to_string(gap_tolerance_d));
  }
  if (n == 0) return ContactGraph{0, {}};
  double xmin = s.grains[0].x_d, xmax = xmin, ymin = s.grains[0].y_d, ymax = ymin, rmax = 0;
  for (int i = 0; i < n; ++i) {
    const Grain& g = s.grains[i];
    if (!std::isfinite(g.x_d) || !std::isfinite(g.y_d) || !std::isfinite(g.angle_rad)) {
      throw InputError("grain " + std::to_string(i) + " has a non-finite position or angle");
    }
    xmin = std::min(xmin, g.x_d); xmax = std::max(xmax, g.x_d);
    ymin = std::min(ymin, g.y_d); ymax = std::max(ymax, g.y_d);
    rmax = std::max(rmax, g.shape.circumradius_d());
  }
  // Two grains closer than the tolerance have centres less than 2 rmax + tol apart, so they
  // sit in the same or adjacent cells. The cell grows when the state is spread out, so
  // that the grid never holds many more cells than grains (4 N + 16 at most).
  double cell_d = 2.0 * rmax + gap_tolerance_d;
  const double width = xmax - xmin, height = ymax - ymin;
  if (!std::isfinite(width) || !std::isfinite(height)) {
    throw InputError("grain positions span more than the range of a double");
  }
  const double max_cells = 4.0 * n + 16.0;
  while ((std::floor(width / cell_d) + 1) * (std::floor(height / cell_d) + 1) > max_cells) cell_d *= 1.5;
  const int nx = static_cast<int>(std::floor(width / cell_d)) + 1;
  const int ny = static_cast<int>(std::floor(height / cell_d)) + 1;
  auto cell_of = [&](const Grain& g) {
    const int cx = std::min(nx - 1, static_cast<int>((g.x_d - xmin) / cell_d));
    const int cy = std::min(ny - 1, static_cast<int>((g.y_d - ymin) / cell_d));
    return std::pair<int, int>{cx, cy};
  };
  // Counting sort of grains by cell: cell c holds order[start[c] .. start[c + 1]).
  std::vector<int> start(static_cast<std::size_t>(nx) * ny + 1, 0), order(n);
  for (const Grain& g : s.grains) {
    const auto [cx, cy] = cell_of(g);
    ++start[static_cast<std::size_t>(cy) * nx + cx + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) {
      const auto [cx, cy] = cell_of(s.grains[i]);
      order[fill[static_cast<std::size_t>(cy) * nx + cx]++] = i;
    }
  }
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < n; ++i) {
    const Grain& a = s.grains[i];
    const auto [cx, cy] = cell_of(a);
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y) {
      for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1); ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx + x;
        for (int k = start[c]; k < start[c + 1]; ++k) {
          const int j = order[k];
          if (j <= i) continue;
          if (grains_touch(a, s.grains[j], gap_tolerance_d)) edges.emplace_back(i, j);
        }
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  return ContactGraph{n, std::move(edges)};
}

}  // namespace mg::analysis
