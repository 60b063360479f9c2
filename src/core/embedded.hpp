#pragma once
// Files embedded in the binary at build time (shaders/, configs/default.toml).
#include <map>
#include <string>
#include <string_view>

namespace mg::embedded {
// File name (no directory) -> content.
const std::map<std::string, std::string_view>& files();
// The content of one embedded file; throws std::out_of_range naming it when absent.
std::string_view file(const std::string& name);
}  // namespace mg::embedded
