#pragma once
// The initial state of a scene: its explicit [[grains]] or a random non-overlapping placement.

#include "scene/config.hpp"
#include "scene/state.hpp"

namespace mg {

// Random placement keeps every pair of bounding circles at least this far apart, in d, and
// every bounding circle this far inside the wall: more than the analysis' contact tolerance
// (0.03 d, analysis/contact_graph.hpp), so that a clean start has no contact (with 0.02 d,
// row 0 of series.csv reported contacts that were not there: <k_1> = 0.02 in quick.toml).
inline constexpr double kPlacementGap_d = 0.05;
// The authors' placement square: half-side 0.707107 R (R the arena's circumradius).
inline constexpr double kAuthorsSquareHalfSide_R = 0.707107;
// Tries for one grain before the scene is declared too dense.
inline constexpr int kPlacementTriesPerGrain = 20000;

// Grains 0..N_1-1 are type 1, the rest type 2. With scene.placement = "clean", random
// positions are uniform in the arena (bounding circles inside the wall, apart from each
// other); with "authors", uniform in the authors' square, overlaps allowed. Angles are
// uniform in [-pi, pi), all from mg::Rng(config.seed). Throws InputError when the scene is too dense to place or
// an explicit grain lies outside the arena.
State initial_state(const SceneConfig& config);

}  // namespace mg
