#include "cli/scene_args.hpp"

#include "core/error.hpp"

namespace mg::cli {

void add_scene_args(CLI::App& cmd, SceneArgs& args, bool config_positional) {
  if (config_positional)
    cmd.add_option("config", args.config_path, "Scene config (TOML); default: the embedded default scene");
  cmd.add_option("--seed", args.seed, "Random seed (overrides scene.seed)");
  cmd.add_option("--set", args.sets, "Override a config key, e.g. --set physics.dt_s=0.002 (repeatable)")
      ->allow_extra_args(false);
}

SceneConfig resolve_scene(const SceneArgs& args) {
  std::vector<std::string> sets = args.sets;
  if (args.seed && *args.seed < 0) throw InputError("--seed: must be >= 0 (got " + std::to_string(*args.seed) + ")");
  if (args.seed) sets.push_back("scene.seed=" + std::to_string(*args.seed));
  return args.config_path.empty() ? default_config(sets) : load_config_file(args.config_path, sets);
}

}  // namespace mg::cli
