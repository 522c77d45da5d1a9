// What the shell needs to show a game: it draws what the player sees now.
//
// Kept apart from shell::game, which is the pure simulation: drawing reads
// the state (and the game's view options) but never changes what a replay
// or a state hash sees.
#pragma once

#include <cstdint>

#include "input/actions.h"
#include "render/painter.h"

namespace shell {

class drawable {
public:
    virtual ~drawable() = default;
    // Draws the whole frame (view, HUD, messages) into the painter's target,
    // whatever its size (320x240 to 3840x2160).
    virtual void draw(render::painter& p) const = 0;

    // Optional views other than the player's; drawing stays a pure read of the simulation.
    // While the game is held (paused, or a replay stopped), moves the game's camera by one
    // tick of `command` (the first call puts the camera at the player's view).
    virtual void camera_tick(const input::tick_command& /*command*/) {}
    // Back to the player's view after camera_tick.
    virtual void camera_end() {}
    // Watch from another subject of the game (for the AdS game: the index of an object, a
    // rock or a missile); -1 is the player again.
    virtual void watch(std::int64_t /*subject*/) {}
};

}  // namespace shell
