#pragma once
// The [[types]] tables of a scene (docs/model.md "Grain types"): reading them, checking them
// against the rest of the scene, and writing them back. Used by scene/config.cpp.

#include <toml++/toml.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "scene/config.hpp"

namespace mg::grain_types {

// Where a value came from for messages ("<file>:<line>" or a --set flag).
using AtFn = std::function<std::string(const std::string& key, const toml::node& n)>;

// Reads [[types]] into c.types; friction and restitution left NaN when not given (filled by
// check_types from physics.grain_friction and grain_restitution). `nodes` receives each table.
void read_types(SceneConfig& c, const toml::node& n, const AtFn& at, std::vector<const toml::node*>& nodes);

// The checks that involve other keys: the paper's two-type keys are refused beside [[types]]
// (`present` holds every section.key given), the counts and N resolved and checked, the
// [[grains]] types within the list, the grains able to fit in the arena. `n_grains_node` and
// `phi_node` are the scene.n_grains and scene.packing_fraction values when given.
void check_types(SceneConfig& c, const AtFn& at, const std::set<std::string>& present,
                 const std::vector<const toml::node*>& type_nodes, const toml::node* n_grains_node,
                 const toml::node* phi_node, const std::string& source);

// The counts of types sharing N by fractions: the largest-remainder rounding of f_i N
// (ties to the earlier type), so that they add up to N.
std::vector<int> counts_from_fractions(const std::vector<double>& fractions, int n);

// The [[types]] tables as TOML text, each key that parse_config reads back to the same TypeSpec.
std::string types_toml(const SceneConfig& c);

}  // namespace mg::grain_types
