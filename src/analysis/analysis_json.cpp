// JSON form of an Analysis (analysis_json.hpp). Every key is documented in docs/analysis.md.

#include "analysis/analysis_json.hpp"

namespace mg::analysis {

nlohmann::json to_json(const Analysis& a) {
  using nlohmann::json;
  json shapes = json::object();
  for (int c = 0; c < 5; ++c) shapes[shape_class_name(static_cast<ShapeClass>(c))] = a.shape_counts[c];
  json clusters = json::array();
  for (const Cluster& c : a.clusters) {
    clusters.push_back({
        {"size", c.members.size()},
        {"n_type1", c.n_type1},
        {"n_type2", c.n_type2},
        {"n_by_type", c.n_by_type},
        {"contacts", c.n_contacts},
        {"radius_of_gyration_d", c.radius_of_gyration_d},
        {"asphericity", c.asphericity},
        {"shape", shape_class_name(c.shape)},
        {"max_degree", c.max_degree},
        {"branch_points", c.n_branch_points},
        {"long_arms", c.n_long_arms},
        {"backbone_grains", c.backbone_grains},
        {"side_branches", c.n_side_branches},
        {"psi4", c.psi4},
        {"psi6", c.psi6},
        {"psi4_local", c.psi4_local},
        {"psi6_local", c.psi6_local},
    });
  }
  return json{
      {"grain_count", a.graph.n},
      {"n_type1", a.n_type1},
      {"n_type2", a.n_type2},
      {"edge_count", a.graph.edges.size()},
      {"mean_degree", a.mean_degree},
      {"mean_degree_type1", a.mean_degree_type1},
      {"mean_degree_type2", a.mean_degree_type2},
      {"n_by_type", a.n_by_type},
      {"mean_degree_by_type", a.mean_degree_by_type},
      {"contact_matrix", a.contact_matrix},
      {"mixed_contacts", a.mixed_contacts},
      {"same_type_contacts", a.same_type_contacts},
      {"mean_strength", a.mean_strength},
      {"degree_histogram", a.degree_histogram},
      {"cluster_count", a.cluster_count},
      {"largest_cluster", a.largest_cluster},
      {"monomer_fraction", a.monomer_fraction},
      {"dimer_fraction", a.dimer_fraction},
      {"size_histogram", a.size_histogram},
      {"shape_counts", shapes},
      {"psi4", a.psi4},
      {"psi6", a.psi6},
      {"psi4_local", a.psi4_local},
      {"psi6_local", a.psi6_local},
      {"clusters", clusters},
  };
}

}  // namespace mg::analysis
