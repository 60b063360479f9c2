#pragma once
// The sweep's names for the run identity (run/config_hash.hpp).

#include "run/config_hash.hpp"

namespace mg::sweep {
using mg::fnv1a_hex;
using mg::run::config_hash;
}  // namespace mg::sweep
