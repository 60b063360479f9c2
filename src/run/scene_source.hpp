#pragma once
// Where a scene comes from, as every command that simulates and the Python module take it:
// a TOML file, TOML text or the embedded default scene, a seed, and "key=value" overrides
// (--set). One function resolves and validates it, so both give the same messages.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/config.hpp"

namespace mg::run {

struct SceneSource {
  std::string config_path;             // a TOML file; empty: `toml`, else the embedded default scene
  std::optional<std::string> toml;     // TOML text (with config_path empty), named `toml_name` in messages
  std::string toml_name = "<toml>";
  std::optional<std::int64_t> seed;    // overrides scene.seed (--seed; validated like it)
  std::vector<std::string> sets;       // "section.key=value" (--set)
};

// Why `text` is not a seed, "Value -1 is not a seed (a whole number 0 to 4611686018427387904)",
// or "" when it is one: decimal digits, 0 to 2^62 (scene.seed's range). What --seed says.
std::string seed_problem(const std::string& text);

// Reads and validates the scene (InputError on any problem). Explicit grains that overlap at
// t = 0 are allowed, with a warning on stderr.
SceneConfig resolve_scene(const SceneSource& source);

}  // namespace mg::run
