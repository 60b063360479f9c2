#include "video/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace mg::video {

namespace {
std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}
}  // namespace

std::string progress_line(const std::string& label, int done, int total, double elapsed_s,
                          int bar_width) {
  const double fraction = total > 0 ? std::clamp(static_cast<double>(done) / total, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(std::lround(fraction * bar_width));
  const double fps = elapsed_s > 0 ? done / elapsed_s : 0.0;
  const double eta_s = fps > 0 ? (total - done) / fps : -1.0;
  char buf[128];
  std::snprintf(buf, sizeof buf, " %*d/%d frames %6.1f fps  ETA %s", static_cast<int>(std::to_string(total).size()),
                done, total, fps, clock_text(eta_s).c_str());
  return label + " [" + std::string(filled, '#') + std::string(bar_width - filled, '.') + "]" + buf;
}

ProgressBar::ProgressBar(std::string label, int total, std::FILE* out)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      tty_(::isatty(::fileno(out)) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressBar::update(int done) {
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
    last_draw_ = now;
    std::fprintf(out_, "\r%s", progress_line(label_, done, total_, elapsed_s).c_str());
  } else {
    const int decile = total_ > 0 ? done * 10 / total_ : 10;
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(out_, "%s\n", progress_line(label_, done, total_, elapsed_s).c_str());
  }
  std::fflush(out_);
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string line = progress_line(label_, done_, total_, elapsed_s);
  if (tty_)
    std::fprintf(out_, "\r%s\n", line.c_str());
  else if (last_decile_ != (total_ > 0 ? done_ * 10 / total_ : 10))
    std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

}  // namespace mg::video
