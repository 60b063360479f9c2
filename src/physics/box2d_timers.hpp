#pragma once
// Box2D's profile timers switched off (box2d_timers.cpp): the packaged library reads the
// clock seven times for every island in every step (b2Island::Solve) to fill b2Profile,
// which nothing here reads (what those reads cost: docs/speed-vs-error.md, "The speed-up").

namespace mg::physics {

// Referenced by simulation.cpp so that the linker always takes box2d_timers.cpp, whose
// definitions then take the place of the library's own (ELF symbol interposition).
extern const bool kBox2dTimersOff;

// b2Profile::step of one b2World::Step of 100 free bodies, in ms: 0 when the timers are off.
float box2d_profiled_step_ms();

}  // namespace mg::physics
