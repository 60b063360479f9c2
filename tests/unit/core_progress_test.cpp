// The progress line's rate and ETA count only the work this process did: runs found
// finished on resume are shown as done but are not timed (they once made a resumed
// sweep report millions of runs per second and an ETA of zero).
#include <gtest/gtest.h>

#include "core/progress.hpp"

namespace {
using mg::Progress;

TEST(Progress, RateCountsOnlyWorkDoneSinceTheStart) {
  // 12 runs found finished, 6 done in 60 s: 0.1 runs/s, 1182 left -> 11820 s.
  EXPECT_DOUBLE_EQ(Progress::rate_per_s(18, 12, 60), 0.1);
  EXPECT_DOUBLE_EQ(Progress::eta_s(18, 12, 1200, 60), 11820.0);
  // Nothing timed yet (only resumed runs so far): the ETA is unknown, not zero.
  EXPECT_DOUBLE_EQ(Progress::rate_per_s(12, 12, 0.5), 0.0);
  EXPECT_LT(Progress::eta_s(12, 12, 1200, 0.5), 0.0);
  EXPECT_EQ(Progress::format_duration(Progress::eta_s(12, 12, 1200, 0.5)), "?");
  // A fresh start: the rate is done / elapsed.
  EXPECT_DOUBLE_EQ(Progress::rate_per_s(30, 0, 10), 3.0);
  EXPECT_DOUBLE_EQ(Progress::eta_s(30, 0, 60, 10), 10.0);
}

TEST(Progress, DurationsAreWrittenInTheLargestUsefulUnit) {
  EXPECT_EQ(Progress::format_duration(12.34), "12.3s");
  EXPECT_EQ(Progress::format_duration(185), "3m05s");
  EXPECT_EQ(Progress::format_duration(3720), "1h02m");
}

}  // namespace
