// A pilot that keeps the home star close, for long scripted games (the determinism tests, the
// hour of play that `make bench` measures): what a careful player does, as a function of the
// state, so a game it flies is a function of (settings, seed).
#pragma once

#include <cstdint>

#include "ds/world.h"
#include "input/actions.h"

namespace ds {

// The command for tick t: thrust along (the star's velocity + 2 x the star's position) as seen
// from the ship, so the star comes back towards the ship and then stays beside it (no thrust
// once that vector is under 0.05), and a missile every 90 ticks.
input::tick_command keep_the_star(const world& w, std::int64_t t);

}  // namespace ds
