#include "cli/scene_args.hpp"

#include <cstdio>

#include "analysis/overlap.hpp"
#include "cli/flag_checks.hpp"
#include "core/embedded.hpp"
#include "core/error.hpp"
#include "scene/placement.hpp"

namespace mg::cli {

void add_scene_args(CLI::App& cmd, SceneArgs& args, bool config_positional) {
  if (config_positional)
    cmd.add_option("config", args.config_path, "Scene config (TOML); default: the embedded default scene");
  cmd.add_option("--seed", args.seed, "Random seed (overrides scene.seed)")->check(seed_check());
  cmd.add_option("--set", args.sets, "Override a config key, e.g. --set physics.dt_s=0.002 (repeatable)")
      ->allow_extra_args(false);
}

namespace {
constexpr double kOverlapWarning_d = 0.01;  // twice Box2D's linear slop: touching grains rest at up to 0.005 d

// Explicit grains may start overlapping (a hard case the solver must handle: it pushes them
// apart in the first steps), but it is seldom what a scene's author meant: say so.
void warn_if_grains_overlap(const SceneConfig& config, const std::string& source) {
  if (config.grains.empty()) return;
  const double overlap_d = analysis::largest_overlap_d(initial_state(config));
  if (overlap_d > kOverlapWarning_d)
    std::fprintf(stderr, "magrains: warning: %s: [[grains]] overlap by up to %.3g d at t = 0; the solver pushes them apart\n",
                 source.c_str(), overlap_d);
}
}  // namespace

SceneConfig resolve_scene(const SceneArgs& args) {
  std::vector<Override> sets;
  for (const std::string& s : args.sets) sets.push_back({s, ""});
  if (args.seed && *args.seed < 0) throw InputError("--seed: must be >= 0 (got " + std::to_string(*args.seed) + ")");
  if (args.seed) sets.push_back({"scene.seed=" + std::to_string(*args.seed), "--seed"});
  SceneConfig config = args.config_path.empty()
                           ? parse_config_located(embedded::file("default.toml"), "default", sets)
                           : load_config_located(args.config_path, sets);
  warn_if_grains_overlap(config, args.config_path.empty() ? "--set" : args.config_path);
  return config;
}

}  // namespace mg::cli
