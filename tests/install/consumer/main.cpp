// Runs a small scene with the installed library and prints figures of its analysis.
#include <cstdio>

#include "run/run_scene.hpp"

int main() {
  const auto config = mg::default_config({"scene.n_grains=30", "scene.arena_diameter_d=14", "propulsion.t_off_s=0.5"});
  const auto r = mg::run::run_scene(config, {.progress = false});
  std::printf("%d %zu %.17g\n", r.analysis.cluster_count, r.analysis.graph.edges.size(), r.analysis.mean_degree);
}
