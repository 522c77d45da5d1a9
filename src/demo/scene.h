// The demonstration scene shown until the games exist, and the reproducible
// test picture for the frame sinks: a function of (seed, tick, input), drawn
// with integer arithmetic only, so the same options give the same pixels on
// every machine and every sink (`--frames N --seed S`).
#pragma once

#include <cstdint>

#include "input/actions.h"
#include "render/canvas.h"

namespace demo {

// A ship in a disc with orbiting bodies; positions in 1/65536 of a unit,
// where the disc has radius 1.
struct state {
    std::uint32_t seed = 1;
    std::int64_t tick = 0;
    std::int32_t ship_x = 0, ship_y = 0;    // 16.16, in the disc
    std::int32_t ship_vx = 0, ship_vy = 0;  // 16.16 per tick
    std::int32_t ship_heading = 0;          // 1/1024 of a turn
};

state start(std::uint32_t seed);

// One fixed tick: thrust accelerates the ship, rotation turns it, the disc's
// rim bounces it; the bodies move with the tick count.
void step(state& s, const input::tick_command& cmd);

// Draws the scene filling `target` (any size; the disc fits the shorter side).
void draw(const state& s, const render::image_view& target);

// FNV-1a over the visible pixels (low 24 bits of each): a frame's identity
// for tests and for comparing sinks.
std::uint32_t frame_hash(const render::image_view& frame);

}  // namespace demo
