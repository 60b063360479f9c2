#include "physics/runner.hpp"

#include "core/clock.hpp"

namespace mg::physics {

RunOutcome run_until_stop(Simulation& sim, const std::function<void(const Simulation&)>& on_step,
                          const std::atomic<bool>* interrupted) {
  const auto t0 = WallClock::now();
  const double cpu0 = thread_cpu_s();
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
  out.wall_s = seconds_since(t0);
  out.cpu_s = thread_cpu_s() - cpu0;
  return out;
}

}  // namespace mg::physics
