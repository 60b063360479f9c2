#pragma once
// Everything measured on one state (docs/analysis.md gives each definition).

#include <string>
#include <vector>

#include "analysis/contact_graph.hpp"

namespace mg::analysis {

enum class ShapeClass { Monomer, Dimer, Globular, Linear, Branched };
std::string shape_class_name(ShapeClass c);  // "monomer", "dimer", "globular", "linear", "branched"

struct Cluster {
  int id = 0;                  // index into Analysis::clusters; clusters sorted by size, largest first
  std::vector<int> members;    // grain indices, ascending
  int n_type1 = 0, n_type2 = 0;
  std::vector<int> n_by_type;  // members of type t at [t - 1], for every type of the state
  double radius_of_gyration_d = 0;
  double asphericity = 0;      // (l1 - l2)^2 / (l1 + l2)^2 of the 2D gyration tensor, in [0, 1]
  ShapeClass shape = ShapeClass::Monomer;
  int max_degree = 0;          // largest degree inside the cluster
  int n_branch_points = 0;     // grains of degree >= 3 inside the cluster
  double psi4 = 0, psi6 = 0;   // |mean bond-orientational order| over members with degree >= 1
  // Added by the analysis layer (docs/analysis.md):
  int n_contacts = 0;          // edges inside the cluster
  int n_long_arms = 0;         // chain ends of >= min_arm_grains(backbone) grains (shape_class.hpp)
  int backbone_grains = 0;     // grains on the longest path (exact for trees)
  int n_side_branches = 0;     // arms of >= min_arm_grains leaving the backbone locally (shape_class.hpp)
  double psi4_local = 0, psi6_local = 0;  // mean |psi_n(i)| over members with degree >= 1
};

struct Analysis {
  ContactGraph graph;
  std::vector<int> degree;     // per grain
  std::vector<int> cluster;    // per grain: id into clusters
  std::vector<Cluster> clusters;
  double mean_degree = 0;      // <k> over all grains, isolated grains count 0
  double mean_degree_type1 = 0;  // <k_1>
  double mean_degree_type2 = 0;  // <k_2>
  int mixed_contacts = 0;      // edges between a type-1 and a type-2 grain
  int same_type_contacts = 0;  // edges between grains of one type
  int cluster_count = 0;       // all connected components, monomers included
  int largest_cluster = 0;
  double monomer_fraction = 0;  // fraction of clusters that are monomers
  double dimer_fraction = 0;    // fraction of clusters that are dimers
  std::vector<int> size_histogram;  // size_histogram[s] = number of clusters of size s
  int shape_counts[5] = {0, 0, 0, 0, 0};  // indexed by ShapeClass
  double psi4 = 0, psi6 = 0;    // global |<psi>| over grains with degree >= 1
  // Added by the analysis layer (docs/analysis.md):
  double psi4_local = 0, psi6_local = 0;  // mean |psi_n(i)| over grains with degree >= 1
  int n_type1 = 0, n_type2 = 0;           // grains of each type
  // Per grain type t at index t - 1, for types 1 .. max(2, the largest type in the state):
  std::vector<int> n_by_type;                    // grains of type t
  std::vector<double> mean_degree_by_type;       // <k_t>, isolated grains counting 0
  std::vector<std::vector<int>> contact_matrix;  // [s-1][t-1]: contacts between a type-s and a type-t grain (symmetric)
  std::vector<int> degree_histogram;      // degree_histogram[k] = grains with degree k
  // The authors' "strength": each contact weighs +1 same-type, -1 mixed; the mean over all
  // grains of the summed weights, 2 (same_type_contacts - mixed_contacts) / N.
  double mean_strength = 0;
};

// Analyses `s` with the given contact graph (geometric or Box2D).
// Clusters of two or more grains and single grains: what the cluster legend, a panel's
// cell figures, the movie overlay and series.csv count, so their numbers agree.
struct ClusterCounts {
  int clusters = 0, monomers = 0;
};
inline ClusterCounts cluster_counts(const Analysis& a) {
  ClusterCounts n;
  for (const auto& c : a.clusters) (c.members.size() >= 2 ? n.clusters : n.monomers)++;
  return n;
}

Analysis analyse(const State& s, const ContactGraph& g);
// Analyses `s` with geometric contacts.
inline Analysis analyse(const State& s) { return analyse(s, geometric_contacts(s)); }

}  // namespace mg::analysis
