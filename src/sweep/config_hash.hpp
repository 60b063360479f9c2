#pragma once
// The identity of a run: a hash of its fully resolved config (to_toml text), so a run
// folder is reused only when every parameter is the same.

#include <string>
#include <string_view>

#include "scene/config.hpp"

namespace mg::sweep {

// 64-bit FNV-1a of `text`, as 16 lower-case hex digits.
std::string fnv1a_hex(std::string_view text);
// fnv1a_hex(to_toml(c)).
std::string config_hash(const SceneConfig& c);

}  // namespace mg::sweep
