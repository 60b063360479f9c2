#pragma once
// Bond-orientational order psi_n (docs/analysis.md "Bond-orientational order").
// For grain i with k_i >= 1 contacts: psi_n(i) = (1/k_i) sum_j exp(i n theta_ij), theta_ij
// the angle of r_j - r_i. Square arrangements give |psi_4| = 1, triangular |psi_6| = 1.

#include <complex>
#include <vector>

#include "analysis/graph_topology.hpp"
#include "scene/state.hpp"

namespace mg::analysis {

// psi_n(i) for every grain; 0 for isolated grains.
std::vector<std::complex<double>> local_bond_order(const State& s, const Adjacency& adj, int n_fold);

struct BondOrder {
  double coherent = 0;  // |(1/N_b) sum_i psi_n(i)| over grains with degree >= 1 (one lattice orientation)
  double local = 0;     // (1/N_b) sum_i |psi_n(i)|, blind to the orientation of each patch
  int n_bonded = 0;     // N_b
};

// Averages psi_n(i) over `members` with degree >= 1; zeros when none has a contact.
BondOrder average_bond_order(const std::vector<std::complex<double>>& psi, const Adjacency& adj,
                             const std::vector<int>& members);

}  // namespace mg::analysis
