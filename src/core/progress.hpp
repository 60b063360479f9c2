#pragma once
// A progress line on stderr for long work: what is done, the rate, the ETA.
// Redrawn in place on a terminal, one line every few seconds otherwise (logs, CI).

#include <string>

#include "core/clock.hpp"

namespace mg {

class Progress {
 public:
  // `label` starts the line; `unit` names what is counted ("steps", "frames", "runs").
  Progress(std::string label, std::string unit, bool enabled = true);
  // Reports `done` of `total` (total <= 0: unknown). `detail` is appended as is.
  void update(double done, double total, const std::string& detail = "");
  // `n` of the `done` passed to update() were not done by this process (runs found finished
  // on resume): they count towards what is done, not towards the rate or the ETA.
  void set_not_timed(double n) { not_timed_ = n; }
  // Ends the line with a final message.
  void finish(const std::string& detail = "");

  static std::string format_duration(double seconds);  // "1h02m", "3m05s", "12.3s"
  // The rate (per second) of the work done in `elapsed_s`, and the seconds left at that rate
  // (negative: unknown, nothing timed yet); `not_timed` as in set_not_timed.
  static double rate_per_s(double done, double not_timed, double elapsed_s);
  static double eta_s(double done, double not_timed, double total, double elapsed_s);

 private:
  std::string label_, unit_;
  bool enabled_, tty_;
  WallClock::time_point start_, last_;
  double last_done_ = 0, not_timed_ = 0;
  bool drawn_ = false;
};

}  // namespace mg
