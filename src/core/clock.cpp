#include "core/clock.hpp"

#include <time.h>

namespace mg {
namespace {
double cpu_s(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

double seconds_between(WallClock::time_point t0, WallClock::time_point t1) {
  return std::chrono::duration<double>(t1 - t0).count();
}

double seconds_since(WallClock::time_point t0) { return seconds_between(t0, WallClock::now()); }

double thread_cpu_s() { return cpu_s(CLOCK_THREAD_CPUTIME_ID); }

double process_cpu_s() { return cpu_s(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace mg
