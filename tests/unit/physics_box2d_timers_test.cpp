// Box2D's profile timers are switched off (src/physics/box2d_timers.cpp): with them on, a
// step of 100 moving bodies reads well above 0 ms in b2Profile; off, it reads exactly 0.
#include <gtest/gtest.h>

#include "physics/box2d_timers.hpp"

TEST(PhysicsBox2dTimers, ProfileOfAStepIsExactlyZeroBecauseTheLibraryTimersAreReplaced) {
  EXPECT_TRUE(mg::physics::kBox2dTimersOff);
  EXPECT_EQ(mg::physics::box2d_profiled_step_ms(), 0.0f);
}
