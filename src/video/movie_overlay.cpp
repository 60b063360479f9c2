#include "video/movie_overlay.hpp"

#include <cstdio>

#include "core/units.hpp"

namespace mg::video {

const char* movie_phase(double time_s, double t_off_s) {
  return time_s < t_off_s ? "propelled" : "relaxing";
}

OverlayText movie_overlay(const std::string& mixture, int n_grains, double time_s, double t_off_s,
                          double mean_k1, int clusters) {
  OverlayText t;
  t.title = mixture + ", N = " + std::to_string(n_grains) + " \u2013 " + movie_phase(time_s, t_off_s);
  char buf[160];
  std::snprintf(buf, sizeof buf, "t = %.2f s = %.2f \u221A(d/g)   <k\u2081> = %.2f   %d cluster%s",
                time_s, time_s / units::kTimeUnit_s, mean_k1, clusters, clusters == 1 ? "" : "s");
  t.caption = buf;
  return t;
}

}  // namespace mg::video
