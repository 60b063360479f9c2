#pragma once
// The tool's clocks, all in seconds: wall time on a steady clock (it never jumps with the
// system time), the CPU time of the calling thread, and that of the whole process.

#include <chrono>

namespace mg {

using WallClock = std::chrono::steady_clock;

// Wall seconds from `t0` to `t1`, and from `t0` to now (time points of WallClock::now()).
double seconds_between(WallClock::time_point t0, WallClock::time_point t1);
double seconds_since(WallClock::time_point t0);

// CPU seconds (user and system) the calling thread has used so far.
double thread_cpu_s();

// CPU seconds (user and system) every thread of the process has used so far; std::clock()
// reads the same clock.
double process_cpu_s();

}  // namespace mg
