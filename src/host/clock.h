// Time for the game loop: a monotonic clock in integer nanoseconds.
//
// The simulation never reads the clock; the loop does, to decide how many
// fixed ticks to run and when to show a frame. Integer nanoseconds keep the
// tick arithmetic exact (no float dt reaches the simulation).
#pragma once

#include <cstdint>

namespace host {

// Nanoseconds since an arbitrary fixed start (CLOCK_MONOTONIC on Linux);
// never goes backwards, unaffected by changes of the wall clock.
std::int64_t now_ns();

// Returns at or after the monotonic time `deadline_ns` (at once if it has
// passed). Signals do not cut the wait short.
void sleep_until_ns(std::int64_t deadline_ns);

}  // namespace host
