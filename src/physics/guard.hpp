#pragma once
// The run-time guard: a state the solver produced is good when every grain's position,
// angle and velocities are finite and every centroid lies inside the arena's circumcircle.

#include <cstdint>
#include <string>

#include "scene/state.hpp"

namespace mg::physics {

// Empty when `next` is good; otherwise one line naming the step and the first bad grain,
// e.g. "step 12: grain 3 has a NaN or Inf at (nan, 0.5)" or "... left the arena at (21, 0)".
std::string guard_message(const State& next, std::int64_t step);

}  // namespace mg::physics
