#include "video/movie_overlay.hpp"

#include <cstdio>

#include "core/units.hpp"

namespace mg::video {

const char* movie_phase(double time_s, double t_off_s) {
  return time_s < t_off_s ? "propelled" : "relaxing";
}

OverlayText movie_overlay(const OverlayScene& scene, int n_grains, const run::SeriesRow& row) {
  const double time_s = row.t_s, mean_k1 = row.k1_mean;
  const int clusters = row.clusters, monomers = row.monomers;
  OverlayText t;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s   \u03BC\u2081/\u03BC\u2082 = %.3g   \u03C6\u2081/\u03C6\u2082 = %.3g   N = %d \u2013 %s",
                scene.mixture.c_str(), scene.dipole_ratio, scene.mix_ratio, n_grains,
                movie_phase(time_s, scene.t_off_s));
  t.title = buf;
  std::snprintf(buf, sizeof buf, "t = %.2f s = %.2f \u221A(d/g)   \u27E8k\u2081\u27E9 = %.2f   %d cluster%s, %d monomer%s",
                time_s, time_s / units::kTimeUnit_s, mean_k1, clusters, clusters == 1 ? "" : "s", monomers,
                monomers == 1 ? "" : "s");
  t.caption = buf;
  return t;
}

}  // namespace mg::video
