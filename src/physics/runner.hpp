#pragma once
// Runs a Simulation until it stops, calling an observer after every step.

#include <atomic>
#include <functional>
#include <string>

#include "physics/simulation.hpp"

namespace mg::physics {

struct RunOutcome {
  StopReason reason = StopReason::None;
  std::string message;   // the instability, when reason == Unstable
  double wall_s = 0;     // wall-clock seconds of the stepping
  double cpu_s = 0;      // CPU seconds of this thread in the stepping (robust to machine load)
};

// Steps until sim.stop_reason() says stop or `interrupted` becomes true. `on_step` (may be
// empty) runs after every step; it can read the simulation but not change it.
RunOutcome run_until_stop(Simulation& sim, const std::function<void(const Simulation&)>& on_step = {},
                          const std::atomic<bool>* interrupted = nullptr);

}  // namespace mg::physics
