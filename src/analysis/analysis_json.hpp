#pragma once
// The analysis of a state as JSON (key names are stable; docs/analysis.md "JSON keys").

#include <nlohmann/json.hpp>

#include "analysis/analysis.hpp"

namespace mg::analysis {

// State-level figures plus a "clusters" array, largest cluster first.
nlohmann::json to_json(const Analysis& a);

}  // namespace mg::analysis
