#pragma once
// The scene configs of a check folder and the golden files beside each (docs/check.md
// "Folder layout"). GL-free.

#include <filesystem>
#include <string>
#include <vector>

namespace mg::check {

struct CheckCase {
  std::string name;                   // the config's file name without ".toml"
  std::filesystem::path config;       // DIR/NAME.toml
  std::filesystem::path golden_png;   // DIR/NAME.golden.png
  std::filesystem::path golden_json;  // DIR/NAME.golden.json
};

CheckCase case_for(const std::filesystem::path& dir, const std::string& name);

// Every DIR/*.toml but check.toml (and hidden files), sorted by name; not recursive.
// Throws InputError when DIR is not a folder or holds no scene config.
std::vector<CheckCase> find_cases(const std::filesystem::path& dir);

}  // namespace mg::check
