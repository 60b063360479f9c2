#include "physics/box2d_timers.hpp"

#include <box2d/box2d.h>

// b2Timer is a class of the packaged Box2D 2.4.1 (b2_timer.h), defined in its shared library
// and called there through the procedure linkage table. A definition in the executable takes
// precedence for every caller, the library's own calls included, so these no-ops replace the
// gettimeofday() reads b2World::Step and b2Island::Solve make for b2World::GetProfile().
// The physics is untouched: the timers only ever fill b2Profile, which the project never
// reads (tests/unit/physics_box2d_timers_test.cpp checks that the profile stays 0).
b2Timer::b2Timer() {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace mg::physics {

const bool kBox2dTimersOff = true;

float box2d_profiled_step_ms() {
  b2World world(b2Vec2(0, 0));
  b2CircleShape disk;
  disk.m_radius = 0.5f;
  for (int i = 0; i < 100; ++i) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(2 * (i % 10)), static_cast<float>(2 * (i / 10)));
    bd.linearVelocity.Set(0.1f, 0.0f);
    world.CreateBody(&bd)->CreateFixture(&disk, 1.0f);
  }
  world.Step(0.001f, 4, 2);
  return world.GetProfile().step + world.GetProfile().solve;
}

}  // namespace mg::physics
