#pragma once
// The initial state of a scene: its explicit [[grains]] or a random non-overlapping placement.

#include "scene/config.hpp"
#include "scene/state.hpp"

namespace mg {

// Random placement keeps every pair of bounding circles at least this far apart, in d.
inline constexpr double kPlacementGap_d = 0.02;
// Tries for one grain before the scene is declared too dense.
inline constexpr int kPlacementTriesPerGrain = 20000;

// Grains 0..N_1-1 are type 1, the rest type 2. Random positions are uniform in the arena
// (bounding circles inside the wall, apart from each other), angles uniform in [-pi, pi),
// all from mg::Rng(config.seed). Throws InputError when the scene is too dense to place or
// an explicit grain lies outside the arena.
State initial_state(const SceneConfig& config);

}  // namespace mg
