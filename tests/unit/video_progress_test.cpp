// The movie progress line: counts, rate and time left.
#include <gtest/gtest.h>

#include "video/progress_bar.hpp"

// 45 of 100 frames in 1.5 s: 30.0 fps, 55 frames left -> ETA 1.83 s -> "0:02", bar 11/24 full.
TEST(VideoProgress, LineShowsFramesRateAndEta) {
  const std::string s = mg::video::progress_line("movie", 45, 100, 1.5);
  EXPECT_NE(s.find(" 45/100 frames"), std::string::npos) << s;
  EXPECT_NE(s.find("30.0 fps"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 0:02"), std::string::npos) << s;
  EXPECT_NE(s.find("[###########.............]"), std::string::npos) << s;
}

// Before any frame the rate is 0 and the ETA unknown; at the end the bar is full.
TEST(VideoProgress, UnknownEtaAtStartAndFullBarAtEnd) {
  EXPECT_NE(mg::video::progress_line("m", 0, 10, 0.0).find("ETA --:--"), std::string::npos);
  EXPECT_NE(mg::video::progress_line("m", 10, 10, 2.0, 4).find("[####]"), std::string::npos);
  EXPECT_NE(mg::video::progress_line("m", 10, 10, 2.0, 4).find("ETA 0:00"), std::string::npos);
}
