#include "run/config_hash.hpp"

namespace mg::run {

std::string config_hash(const SceneConfig& c) { return fnv1a_hex(to_toml(c)); }

}  // namespace mg::run
