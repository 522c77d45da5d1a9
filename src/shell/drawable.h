// What the shell needs to show a game: it draws what the player sees now.
//
// Kept apart from shell::game, which is the pure simulation: drawing reads
// the state (and the game's view options) but never changes what a replay
// or a state hash sees.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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

// Who the picture is seen by while a replay is watched (or a game paused):
// the ship as in play, one of the game's objects (the paper's "replay from
// another frame": the world as that object sees it, its own present slice
// and light cones), or a free camera.
struct observer {
    enum class kind : std::uint8_t { ship, object, free_camera };
    kind what = kind::ship;
    // kind::object: the object's id, given once by the simulation when the
    // object appears, so it names the same object as others come and go.
    std::size_t object = 0;
};

// A free camera: an observer of its own, with an event and a velocity in the
// game's spacetime, made by the game where an observer is and then moved by
// the watcher. It belongs to the watcher, not to the game, so it stays put
// while the replay steps or rewinds under it. Cosmetic: never hashed.
class camera {
public:
    virtual ~camera() = default;
    // One tick of the watcher (1/tick_rate s of real time, whatever the
    // replay's speed or pause): thrust along the picture's axes, each in
    // -1..1 (right and up positive; changes the camera's velocity as the
    // ship's thrust does, so it keeps drifting), turn in -1..1 (positive
    // clockwise on screen). Its own clock runs as the ship's would.
    virtual void move(double thrust_x, double thrust_y, double turn, int tick_rate) = 0;
};

// A game that can be watched from elsewhere than its ship. Every member
// reads the current state only; none changes the simulation.
class watchable {
public:
    virtual ~watchable() = default;
    // Objects one can watch from now (live rocks, missiles, stars ...).
    virtual std::size_t object_count() const = 0;
    // Their ids (observer::object), increasing.
    virtual std::vector<std::size_t> object_ids() const = 0;
    // A short name for the HUD: "ship", "rock 12", "missile 3", "camera".
    virtual std::string observer_name(const observer& o) const = 0;
    // A camera at `from`'s present event, moving with it.
    virtual std::unique_ptr<camera> make_camera(const observer& from) const = 0;
    // Draws the frame as `o` sees it; for kind::free_camera, `c` is a camera
    // this game made (never null then). An object id not among
    // object_ids() (gone, or not yet there) draws from the ship.
    virtual void draw_from(render::painter& p, const observer& o, const camera* c) const = 0;
};

}  // namespace shell
