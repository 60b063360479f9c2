#include <gtest/gtest.h>

#include <set>
#include <string>

#include "analysis/analysis_json.hpp"
#include "analysis_states.hpp"

namespace {
using namespace mg;
using namespace mg::analysis;
using namespace mg::analysis::test;

// The JSON carries every state-level figure under its documented snake_case key with the
// value of the Analysis (exact), and one "clusters" entry per cluster, largest first.
TEST(AnalysisJson, StateLevelKeysAndClusterArrayMatchTheAnalysisExactly) {
  State s = square_patch(3, 3);
  s.grains.push_back(disk(10, 0, 1));
  s.grains.push_back(disk(20, 0, 2));
  s.grains.push_back(disk(21, 0, 1));
  const Analysis a = analyse(s);
  const nlohmann::json j = nlohmann::json::parse(to_json(a).dump());  // survives a round trip
  EXPECT_EQ(j.at("grain_count"), 12);
  EXPECT_EQ(j.at("edge_count"), 12 + 1);
  EXPECT_EQ(j.at("mean_degree").get<double>(), a.mean_degree);
  EXPECT_EQ(j.at("mean_degree_type1").get<double>(), a.mean_degree_type1);
  EXPECT_EQ(j.at("mean_degree_type2").get<double>(), a.mean_degree_type2);
  EXPECT_EQ(j.at("mixed_contacts"), a.mixed_contacts);
  EXPECT_EQ(j.at("same_type_contacts"), a.same_type_contacts);
  EXPECT_EQ(j.at("mean_strength").get<double>(), a.mean_strength);
  EXPECT_EQ(j.at("cluster_count"), 3);
  EXPECT_EQ(j.at("largest_cluster"), 9);
  EXPECT_EQ(j.at("monomer_fraction").get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j.at("dimer_fraction").get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j.at("size_histogram").get<std::vector<int>>(), a.size_histogram);
  EXPECT_EQ(j.at("degree_histogram").get<std::vector<int>>(), a.degree_histogram);
  EXPECT_EQ(j.at("shape_counts"),
            (nlohmann::json{{"monomer", 1}, {"dimer", 1}, {"globular", 1}, {"linear", 0}, {"branched", 0}}));
  EXPECT_EQ(j.at("psi4").get<double>(), a.psi4);
  EXPECT_EQ(j.at("psi6").get<double>(), a.psi6);
  ASSERT_EQ(j.at("clusters").size(), 3u);
  const auto& c0 = j.at("clusters")[0];
  EXPECT_EQ(c0.at("size"), 9);
  EXPECT_EQ(c0.at("n_type1"), 5);
  EXPECT_EQ(c0.at("n_type2"), 4);
  EXPECT_EQ(c0.at("shape"), "globular");
  EXPECT_EQ(c0.at("radius_of_gyration_d").get<double>(), a.clusters[0].radius_of_gyration_d);
  EXPECT_EQ(c0.at("asphericity").get<double>(), a.clusters[0].asphericity);
  EXPECT_EQ(c0.at("psi4").get<double>(), a.clusters[0].psi4);
  EXPECT_EQ(c0.at("psi6").get<double>(), a.clusters[0].psi6);
  EXPECT_EQ(j.at("clusters")[1].at("shape"), "dimer");
  EXPECT_EQ(j.at("clusters")[2].at("shape"), "monomer");
}

// The key sets are exactly the ones documented in docs/analysis.md "JSON keys": adding or
// renaming a key must update the documentation and this list.
TEST(AnalysisJson, KeySetsAreExactlyTheDocumentedOnes) {
  const nlohmann::json j = to_json(analyse(state_of(chain(3))));
  std::set<std::string> top, cluster;
  for (const auto& [k, v] : j.items()) top.insert(k);
  for (const auto& [k, v] : j.at("clusters")[0].items()) cluster.insert(k);
  EXPECT_EQ(top, (std::set<std::string>{"grain_count", "n_type1", "n_type2", "edge_count", "mean_degree",
                                        "mean_degree_type1", "mean_degree_type2", "n_by_type",
                                        "mean_degree_by_type", "contact_matrix", "mixed_contacts",
                                        "same_type_contacts", "mean_strength", "degree_histogram",
                                        "cluster_count", "largest_cluster", "monomer_fraction", "dimer_fraction",
                                        "size_histogram", "shape_counts", "psi4", "psi6", "psi4_local",
                                        "psi6_local", "clusters"}));
  EXPECT_EQ(cluster, (std::set<std::string>{"size", "n_type1", "n_type2", "n_by_type", "contacts",
                                            "radius_of_gyration_d",
                                            "asphericity", "shape", "max_degree", "branch_points", "long_arms",
                                            "backbone_grains", "side_branches", "psi4", "psi6", "psi4_local",
                                            "psi6_local"}));
}

}  // namespace
