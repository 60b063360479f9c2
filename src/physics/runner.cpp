#include "physics/runner.hpp"

#include <chrono>

namespace mg::physics {

RunOutcome run_until_stop(Simulation& sim, const std::function<void(const Simulation&)>& on_step,
                          const std::atomic<bool>* interrupted) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome out;
  while ((out.reason = sim.stop_reason()) == StopReason::None) {
    if (interrupted && interrupted->load(std::memory_order_relaxed)) {
      out.reason = StopReason::Interrupted;
      break;
    }
    sim.step();
    if (on_step) on_step(sim);
  }
  out.message = sim.instability();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace mg::physics
