#include "physics/runner.hpp"

#include <time.h>

#include <chrono>

namespace mg::physics {

namespace {
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

RunOutcome run_until_stop(Simulation& sim, const std::function<void(const Simulation&)>& on_step,
                          const std::atomic<bool>* interrupted) {
  const auto t0 = std::chrono::steady_clock::now();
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
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cpu_s = thread_cpu_s() - cpu0;
  return out;
}

}  // namespace mg::physics
