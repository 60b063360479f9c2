#pragma once
// The identity of a run: a hash of its fully resolved config (the to_toml text, which is
// config.toml), so a run folder is reused only when every parameter is the same.

#include <string>

#include "core/fnv_hash.hpp"
#include "scene/config.hpp"

namespace mg::run {

// fnv1a_hex(to_toml(c)).
std::string config_hash(const SceneConfig& c);

}  // namespace mg::run
