#pragma once
// The text drawn on every movie frame (docs/video.md "Overlay"). Pure, GL-free.
//   title:   "DD   μ₁/μ₂ = 5   φ₁/φ₂ = 0.333   N = 300 – propelled"
//            (phase: propelled while t < t_off, then relaxing)
//   caption: "t = 3.20 s = 10.02 √(d/g)   ⟨k₁⟩ = 1.23   40 clusters, 11 monomers"
//            (clusters of two or more grains and single grains, as the cluster key counts)

#include <string>

#include "run/time_series.hpp"

namespace mg::video {

struct OverlayText {
  std::string title, caption;  // UTF-8
};

// The scene's mixture, ratios and t_off (end of propulsion), and the state's row of the
// time series (run/time_series.hpp: its time, <k_1>, clusters of two or more, monomers).
struct OverlayScene {
  std::string mixture;
  double dipole_ratio = 1, mix_ratio = 1, t_off_s = 10;
};
OverlayText movie_overlay(const OverlayScene& scene, int n_grains, const run::SeriesRow& row);

// "propelled" while time_s < t_off_s, else "relaxing".
const char* movie_phase(double time_s, double t_off_s);

}  // namespace mg::video
