#pragma once
// A state saved by a run, or by any program in the XYZ format: what render, analyse, gallery
// and the Python module's read_state draw or measure without simulating.

#include <filesystem>
#include <optional>
#include <string>

#include "scene/config.hpp"
#include "scene/state.hpp"

namespace mg::run {

struct LoadedState {
  State state;
  std::optional<SceneConfig> config;  // known for run folders with their config.toml
  std::string source;                 // what was read, for messages
};

// A finished run folder (final.xyz; config.toml when present) or an .xyz file. Throws
// InputError naming the folder/file (and the bad line of a state file).
LoadedState load_saved_state(const std::filesystem::path& input);
bool is_saved_state(const std::filesystem::path& input);  // a folder or an .xyz file

}  // namespace mg::run
