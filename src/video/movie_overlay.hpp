#pragma once
// The text drawn on every movie frame (docs/video.md "Overlay"). Pure, GL-free.
//   title:   "DD, N = 300 - propelled"            (phase: propelled while t < t_off, then relaxing)
//   caption: "t = 3.20 s = 10.02 √(d/g)   <k₁> = 1.23   57 clusters"

#include <string>

namespace mg::video {

struct OverlayText {
  std::string title, caption;  // UTF-8
};

// `time_s` simulated time; `t_off_s` end of propulsion; `mean_k1` <k_1>, the mean contact
// count of type-1 grains; `clusters` all connected components, monomers included.
OverlayText movie_overlay(const std::string& mixture, int n_grains, double time_s, double t_off_s,
                          double mean_k1, int clusters);

// "propelled" while time_s < t_off_s, else "relaxing".
const char* movie_phase(double time_s, double t_off_s);

}  // namespace mg::video
