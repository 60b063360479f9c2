#include "cli/scene_args.hpp"

#include "cli/flag_checks.hpp"

namespace mg::cli {

void add_scene_args(CLI::App& cmd, SceneArgs& args, bool config_positional) {
  if (config_positional)
    cmd.add_option("config", args.config_path, "Scene config (TOML); default: the embedded default scene");
  cmd.add_option("--seed", args.seed, "Random seed (overrides scene.seed)")->check(seed_check());
  cmd.add_option("--set", args.sets, "Override a config key, e.g. --set physics.dt_s=0.002 (repeatable)")
      ->allow_extra_args(false);
}

}  // namespace mg::cli
