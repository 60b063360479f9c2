#pragma once
// A one-line progress bar on stderr for movies: frames done/total, frames per wall second
// and the estimated time left. On a terminal it redraws in place (at most 10 times a
// second); otherwise (logs, CI) it prints a plain line every 10% of the work.

#include <chrono>
#include <cstdio>
#include <string>

namespace mg::video {

// The bar's text for `done` of `total` frames after `elapsed_s` seconds, e.g.
// "movie [#########...........]  45/100 frames  31.2 fps  ETA 0:02". Pure, for tests.
std::string progress_line(const std::string& label, int done, int total, double elapsed_s,
                          int bar_width = 24);

class ProgressBar {
 public:
  ProgressBar(std::string label, int total, std::FILE* out = stderr);
  void update(int done);  // cheap; redraws only when due
  void finish();          // final line and newline (idempotent)

 private:
  std::string label_;
  int total_;
  std::FILE* out_;
  bool tty_;
  bool finished_ = false;
  int last_decile_ = -1;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace mg::video
