// The movie overlay text: the scene's mixture and ratios, the phase, time in s and in
// sqrt(d/g), <k_1>, clusters of two or more and monomers (the cluster key's counts). Exact text.
#include <gtest/gtest.h>

#include "video/movie_overlay.hpp"

// t = 3.2 s is 3.2 / sqrt(1/9.81) = 10.02 time units; before t_off = 10 s the grains are
// propelled, from t_off on they relax.
TEST(VideoMovieOverlay, RatiosPhaseTimeMeanK1ClustersAndMonomers) {
  const mg::video::OverlayScene dd{"DD", 5, 0.333, 10.0};
  mg::run::SeriesRow row;
  row.t_s = 3.2, row.k1_mean = 1.234, row.clusters = 40, row.monomers = 11;
  const auto a = mg::video::movie_overlay(dd, 300, row);
  EXPECT_EQ(a.title, "DD   \u03BC\u2081/\u03BC\u2082 = 5   \u03C6\u2081/\u03C6\u2082 = 0.333   N = 300 \u2013 propelled");
  EXPECT_NE(a.caption.find("t = 3.20 s = 10.02 \u221A(d/g)"), std::string::npos) << a.caption;
  EXPECT_NE(a.caption.find("\u27E8k\u2081\u27E9 = 1.23"), std::string::npos) << a.caption;
  EXPECT_NE(a.caption.find("40 clusters, 11 monomers"), std::string::npos) << a.caption;
  row = {};
  row.t_s = 10.0, row.clusters = 1, row.monomers = 1;
  const auto b = mg::video::movie_overlay({"DT", 1, 1, 10.0}, 10, row);
  EXPECT_NE(b.title.find("relaxing"), std::string::npos) << b.title;
  EXPECT_NE(b.caption.find("1 cluster, 1 monomer"), std::string::npos) << b.caption;
}
