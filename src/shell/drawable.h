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

#include "render/painter.h"

namespace shell {

class drawable {
public:
    virtual ~drawable() = default;
    // Draws the whole frame (view, HUD, messages) into the painter's target,
    // whatever its size (320x240 to 3840x2160).
    virtual void draw(render::painter& p) const = 0;
};

// Who the picture is seen by while a replay is watched (or a game paused):
// the ship as in play, one of the game's objects (the paper's "replay from
// another frame": the world as that object sees it, its own present slice
// and light cones), or a free camera.
struct observer {
    enum class kind : std::uint8_t { ship, object, free_camera };
    kind what = kind::ship;
    std::size_t object = 0;  // kind::object: 0 .. watchable::object_count() - 1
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
    // A short name for the HUD: "ship", "rock 12", "missile 3", "camera".
    virtual std::string observer_name(const observer& o) const = 0;
    // A camera at `from`'s present event, moving with it.
    virtual std::unique_ptr<camera> make_camera(const observer& from) const = 0;
    // Draws the frame as `o` sees it; for kind::free_camera, `c` is a camera
    // this game made (never null then). An object index that no longer
    // exists draws from the ship.
    virtual void draw_from(render::painter& p, const observer& o, const camera* c) const = 0;
};

}  // namespace shell
