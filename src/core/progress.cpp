#include "core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace mg {

Progress::Progress(std::string label, std::string unit, bool enabled)
    : label_(std::move(label)), unit_(std::move(unit)), enabled_(enabled), tty_(::isatty(2) != 0),
      start_(WallClock::now()), last_(start_ - std::chrono::hours(1)) {}

std::string Progress::format_duration(double s) {
  char buf[32];
  if (s < 0 || s != s) return "?";
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  return buf;
}

double Progress::rate_per_s(double done, double not_timed, double elapsed_s) {
  return elapsed_s > 0 ? std::max(done - not_timed, 0.0) / elapsed_s : 0.0;
}

double Progress::eta_s(double done, double not_timed, double total, double elapsed_s) {
  const double rate = rate_per_s(done, not_timed, elapsed_s);
  return rate > 0 ? std::max(total - done, 0.0) / rate : -1.0;
}

void Progress::update(double done, double total, const std::string& detail) {
  if (!enabled_) return;
  const auto now = WallClock::now();
  const double since_last = seconds_between(last_, now);
  if (since_last < (tty_ ? 0.2 : 5.0)) return;
  const double elapsed = seconds_between(start_, now);
  const double rate = rate_per_s(done, not_timed_, elapsed);
  const double eta = eta_s(done, not_timed_, total, elapsed);
  std::string line = label_;
  char buf[160];
  if (total > 0) {
    const double frac = done / total;
    const int width = 20, filled = static_cast<int>(frac * width + 0.5);
    line += " [" + std::string(std::min(filled, width), '#') + std::string(width - std::min(filled, width), '.') + "]";
    std::snprintf(buf, sizeof buf, " %3.0f%% %.0f/%.0f %s, %.4g %s/s, ETA %s", 100 * frac, done, total,
                  unit_.c_str(), rate, unit_.c_str(), format_duration(eta).c_str());
  } else {
    std::snprintf(buf, sizeof buf, " %.0f %s, %.4g %s/s", done, unit_.c_str(), rate, unit_.c_str());
  }
  line += buf;
  if (!detail.empty()) line += ", " + detail;
  std::fprintf(stderr, tty_ ? "\r\033[K%s" : "%s\n", line.c_str());
  std::fflush(stderr);
  last_ = now;
  last_done_ = done;
  drawn_ = true;
}

void Progress::finish(const std::string& detail) {
  if (!enabled_) return;
  const double elapsed = seconds_since(start_);
  std::fprintf(stderr, "%s%s done in %s%s%s\n", tty_ && drawn_ ? "\r\033[K" : "", label_.c_str(),
               format_duration(elapsed).c_str(), detail.empty() ? "" : ": ", detail.c_str());
}

}  // namespace mg
