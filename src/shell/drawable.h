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

// A move of a camera, in the camera's own frame and screen directions (x right, y up).
struct camera_move {
    double time = 0;                  // along the camera's clock (proper time; < 0 goes back)
    double boost_x = 0, boost_y = 0;  // rapidity
    double shift_x = 0, shift_y = 0;  // distance on the camera's slice
};

// Optional, beside drawable: a view that can leave the player's eyes (the paused camera, a
// free camera, a replay watched from elsewhere). Like drawing, it never changes the simulation
// or its hash. Reach it with dynamic_cast.
class movable_view {
public:
    virtual ~movable_view() = default;
    // Moves the camera; the first move detaches it where the player is.
    virtual void move_camera(const camera_move& m) = 0;
    // The view follows the player again.
    virtual void follow_player() = 0;
    virtual bool follows_player() const = 0;
    // The next kind of view (present slice, past light cone, future light cone, ...).
    virtual void next_view() = 0;
};

}  // namespace shell
