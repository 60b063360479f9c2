#pragma once
// The scene arguments shared by every command that simulates: [CONFIG] --seed --set
// (resolved by run::resolve_scene, which the Python module uses too).

#include <CLI/CLI.hpp>

#include "run/scene_source.hpp"

namespace mg::cli {

using SceneArgs = run::SceneSource;
using run::resolve_scene;

void add_scene_args(CLI::App& cmd, SceneArgs& args, bool config_positional = true);

}  // namespace mg::cli
