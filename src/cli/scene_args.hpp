#pragma once
// The scene arguments shared by every command that simulates: [CONFIG] --seed --set.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "scene/config.hpp"

namespace mg::cli {

struct SceneArgs {
  std::string config_path;            // empty: the embedded default scene
  std::optional<std::int64_t> seed;   // --seed overrides scene.seed (validated like it)
  std::vector<std::string> sets;      // --set key=value
};

void add_scene_args(CLI::App& cmd, SceneArgs& args, bool config_positional = true);
// Reads and validates the scene (InputError on any problem).
SceneConfig resolve_scene(const SceneArgs& args);

}  // namespace mg::cli
