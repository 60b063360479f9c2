#pragma once
// How far grains interpenetrate: a measure of solver accuracy (docs/speed-vs-error.md).

#include "scene/state.hpp"

namespace mg::analysis {
// The largest overlap -surface_gap_d over all pairs of grains, in d (0 when none overlap).
double largest_overlap_d(const State& s);
}  // namespace mg::analysis
