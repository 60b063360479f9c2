// Everything measured on one state (analysis.hpp, docs/analysis.md).

#include "analysis/analysis.hpp"

#include <algorithm>
#include <string>

#include "analysis/bond_order.hpp"
#include "analysis/graph_topology.hpp"
#include "analysis/gyration.hpp"
#include "analysis/shape_class.hpp"
#include "core/error.hpp"

namespace mg::analysis {
namespace {

double mean_or_zero(long sum, int count) { return count > 0 ? static_cast<double>(sum) / count : 0.0; }

// Composition, shape and order of one connected component.
Cluster describe_cluster(const State& s, const Adjacency& adj, std::vector<int> members,
                         const std::vector<std::complex<double>>& psi4,
                         const std::vector<std::complex<double>>& psi6, int n_types) {
  Cluster c;
  c.n_by_type.assign(static_cast<std::size_t>(n_types), 0);
  int degree_sum = 0;
  for (int m : members) {
    const int k = static_cast<int>(adj[m].size());
    degree_sum += k;
    c.max_degree = std::max(c.max_degree, k);
    if (k >= 3) ++c.n_branch_points;
    if (s.grains[m].type == 1) ++c.n_type1;
    if (s.grains[m].type == 2) ++c.n_type2;
    ++c.n_by_type[static_cast<std::size_t>(s.grains[m].type - 1)];
  }
  c.n_contacts = degree_sum / 2;
  const Gyration gy = gyration(s, members);
  c.radius_of_gyration_d = gy.radius_of_gyration_d;
  c.asphericity = gy.asphericity;
  const std::vector<int> backbone = backbone_path(adj, members);
  c.backbone_grains = static_cast<int>(backbone.size());
  const int arm = min_arm_grains(c.backbone_grains);
  c.n_long_arms = count_long_arms(adj, members, arm);
  c.n_side_branches = count_side_branches(adj, members, backbone, arm, kBranchMaxAttachSpan);
  c.shape = classify_shape({static_cast<int>(members.size()), c.n_contacts, c.n_long_arms,
                            c.backbone_grains, c.asphericity, c.n_side_branches, c.radius_of_gyration_d});
  const BondOrder b4 = average_bond_order(psi4, adj, members);
  const BondOrder b6 = average_bond_order(psi6, adj, members);
  c.psi4 = b4.coherent;
  c.psi6 = b6.coherent;
  c.psi4_local = b4.local;
  c.psi6_local = b6.local;
  c.members = std::move(members);
  return c;
}

}  // namespace

Analysis analyse(const State& s, const ContactGraph& g) {
  const int n = static_cast<int>(s.grains.size());
  if (g.n != n) {
    throw InputError("contact graph has " + std::to_string(g.n) + " nodes but the state has " +
                     std::to_string(n) + " grains");
  }
  for (int i = 0; i < n; ++i)
    if (s.grains[i].type < 1 || s.grains[i].type > 8)
      throw InputError("grain " + std::to_string(i) + " has type " + std::to_string(s.grains[i].type) +
                       "; types are 1 to 8");
  Analysis a;
  a.graph = g;
  const Adjacency adj = adjacency(g);

  a.degree.resize(n);
  long sum_all = 0, sum1 = 0, sum2 = 0;
  int max_degree = 0;
  for (int i = 0; i < n; ++i) {
    const int k = static_cast<int>(adj[i].size());
    a.degree[i] = k;
    max_degree = std::max(max_degree, k);
    sum_all += k;
    if (s.grains[i].type == 1) { ++a.n_type1; sum1 += k; }
    if (s.grains[i].type == 2) { ++a.n_type2; sum2 += k; }
  }
  a.mean_degree = mean_or_zero(sum_all, n);
  a.mean_degree_type1 = mean_or_zero(sum1, a.n_type1);
  a.mean_degree_type2 = mean_or_zero(sum2, a.n_type2);
  // Per type: 1 .. max(2, the largest type), so that the paper's scenes always show two.
  int n_types = 2;
  for (const Grain& gr : s.grains) n_types = std::max(n_types, gr.type);
  const auto types = static_cast<std::size_t>(n_types);
  a.n_by_type.assign(types, 0);
  std::vector<long> degree_sum(types, 0);
  for (int i = 0; i < n; ++i) {
    const auto t = static_cast<std::size_t>(s.grains[i].type - 1);
    ++a.n_by_type[t];
    degree_sum[t] += a.degree[i];
  }
  a.mean_degree_by_type.assign(types, 0.0);
  for (std::size_t t = 0; t < types; ++t) a.mean_degree_by_type[t] = mean_or_zero(degree_sum[t], a.n_by_type[t]);
  a.contact_matrix.assign(types, std::vector<int>(types, 0));
  for (const auto& [i, j] : g.edges) {
    const auto ti = static_cast<std::size_t>(s.grains[i].type - 1), tj = static_cast<std::size_t>(s.grains[j].type - 1);
    ++a.contact_matrix[ti][tj];
    if (ti != tj) ++a.contact_matrix[tj][ti];
  }
  a.degree_histogram.assign(n > 0 ? max_degree + 1 : 0, 0);
  for (int k : a.degree) ++a.degree_histogram[k];

  for (const auto& [i, j] : g.edges) {
    if (s.grains[i].type == s.grains[j].type) ++a.same_type_contacts;
    else ++a.mixed_contacts;
  }

  a.mean_strength = n > 0 ? 2.0 * (a.same_type_contacts - a.mixed_contacts) / n : 0.0;

  const auto psi4 = local_bond_order(s, adj, 4);
  const auto psi6 = local_bond_order(s, adj, 6);
  std::vector<std::vector<int>> comps = connected_components(adj);
  a.cluster.assign(n, -1);
  a.clusters.reserve(comps.size());
  for (auto& comp : comps) {
    Cluster c = describe_cluster(s, adj, std::move(comp), psi4, psi6, n_types);
    c.id = static_cast<int>(a.clusters.size());
    for (int m : c.members) a.cluster[m] = c.id;
    ++a.shape_counts[static_cast<int>(c.shape)];
    a.clusters.push_back(std::move(c));
  }
  a.cluster_count = static_cast<int>(a.clusters.size());
  a.largest_cluster = a.clusters.empty() ? 0 : static_cast<int>(a.clusters.front().members.size());
  a.size_histogram.assign(a.clusters.empty() ? 0 : a.largest_cluster + 1, 0);
  for (const Cluster& c : a.clusters) ++a.size_histogram[c.members.size()];
  if (a.cluster_count > 0) {
    a.monomer_fraction = static_cast<double>(a.size_histogram[1]) / a.cluster_count;
    a.dimer_fraction = a.size_histogram.size() > 2 ? static_cast<double>(a.size_histogram[2]) / a.cluster_count : 0.0;
  }

  std::vector<int> everyone(n);
  for (int i = 0; i < n; ++i) everyone[i] = i;
  const BondOrder b4 = average_bond_order(psi4, adj, everyone);
  const BondOrder b6 = average_bond_order(psi6, adj, everyone);
  a.psi4 = b4.coherent;
  a.psi6 = b6.coherent;
  a.psi4_local = b4.local;
  a.psi6_local = b6.local;
  return a;
}

}  // namespace mg::analysis
