// Bond-orientational order (bond_order.hpp).

#include "analysis/bond_order.hpp"

#include <cmath>

namespace mg::analysis {

std::vector<std::complex<double>> local_bond_order(const State& s, const Adjacency& adj, int n_fold) {
  std::vector<std::complex<double>> psi(adj.size(), {0.0, 0.0});
  for (std::size_t i = 0; i < adj.size(); ++i) {
    if (adj[i].empty()) continue;
    std::complex<double> sum{0.0, 0.0};
    for (int j : adj[i]) {
      const double theta = std::atan2(s.grains[j].y_d - s.grains[i].y_d, s.grains[j].x_d - s.grains[i].x_d);
      sum += std::polar(1.0, n_fold * theta);
    }
    psi[i] = sum / static_cast<double>(adj[i].size());
  }
  return psi;
}

BondOrder average_bond_order(const std::vector<std::complex<double>>& psi, const Adjacency& adj,
                             const std::vector<int>& members) {
  BondOrder out;
  std::complex<double> sum{0.0, 0.0};
  double sum_abs = 0;
  for (int m : members) {
    if (adj[m].empty()) continue;
    sum += psi[m];
    sum_abs += std::abs(psi[m]);
    ++out.n_bonded;
  }
  if (out.n_bonded > 0) {
    out.coherent = std::abs(sum) / out.n_bonded;
    out.local = sum_abs / out.n_bonded;
  }
  return out;
}

}  // namespace mg::analysis
