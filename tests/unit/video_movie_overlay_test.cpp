// The movie overlay text: time in s and in sqrt(d/g), phase, <k_1>, cluster count.
#include <gtest/gtest.h>

#include "video/movie_overlay.hpp"

// t = 3.2 s is 3.2 / sqrt(1/9.81) = 10.02 time units; before t_off = 10 s the grains are
// propelled, from t_off on they relax.
TEST(VideoMovieOverlay, TimeInSecondsAndTimeUnitsPhaseMeanK1AndClusters) {
  const auto a = mg::video::movie_overlay("DD", 300, 3.2, 10.0, 1.234, 57);
  EXPECT_NE(a.title.find("DD, N = 300"), std::string::npos) << a.title;
  EXPECT_NE(a.title.find("propelled"), std::string::npos) << a.title;
  EXPECT_NE(a.caption.find("t = 3.20 s = 10.02 \u221A(d/g)"), std::string::npos) << a.caption;
  EXPECT_NE(a.caption.find("<k\u2081> = 1.23"), std::string::npos) << a.caption;
  EXPECT_NE(a.caption.find("57 clusters"), std::string::npos) << a.caption;
  const auto b = mg::video::movie_overlay("DT", 10, 10.0, 10.0, 0, 1);
  EXPECT_NE(b.title.find("relaxing"), std::string::npos) << b.title;
  EXPECT_NE(b.caption.find("1 cluster"), std::string::npos) << b.caption;
  EXPECT_EQ(b.caption.find("1 clusters"), std::string::npos) << b.caption;
}
