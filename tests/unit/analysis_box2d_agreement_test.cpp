// The two definitions of touching agree on the scenes we ship (docs/analysis.md): every
// contact Box2D reports touching at the end of a run is a geometric contact (surface gap
// <= 0.03 d), and the geometric graph has at most 15% more edges (pairs resting within the
// tolerance whose Box2D manifold is momentarily empty, mostly creeping grains of the seed
// model). It prints that share per scene; docs/analysis.md "Touching" quotes it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "run/run_scene.hpp"

TEST(ContactAgreement, Box2DTouchingContactsAreGeometricContactsOnShippedScenes) {
  std::vector<std::string> scenes;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MAGRAINS_SOURCE_DIR) + "/tests/golden/scenes"))
    if (e.path().extension() == ".toml" && e.path().filename() != "check.toml") scenes.push_back(e.path().string());
  scenes.push_back(std::string(MAGRAINS_SOURCE_DIR) + "/configs/quick.toml");
  ASSERT_GE(scenes.size(), 9u);
  for (const std::string& path : scenes) {
    mg::run::RunOptions opt;
    opt.progress = false;
    const mg::run::RunResult r = mg::run::run_scene(mg::load_config_file(path), opt);
    const int edges = static_cast<int>(r.analysis.graph.edges.size());
    EXPECT_GT(r.box2d_edges, 0) << path;
    EXPECT_EQ(r.box2d_edges_not_geometric, 0) << path;
    EXPECT_LE(r.geometric_edges_not_box2d, 0.15 * edges) << path << ": " << r.geometric_edges_not_box2d << " of " << edges;
    std::printf("%s: %d of %d geometric contacts not Box2D's (%.1f%%)\n",
                std::filesystem::path(path).filename().c_str(), r.geometric_edges_not_box2d, edges,
                edges > 0 ? 100.0 * r.geometric_edges_not_box2d / edges : 0.0);
  }
}
