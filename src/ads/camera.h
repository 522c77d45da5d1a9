// Observers other than the ship: the paused camera, and the view from an object.
//
// The paused camera starts at the ship's present event and is moved by the player without
// touching the simulation: the thrust directions boost it (no fuel is spent), with fire held
// they translate it along its present slice (view.pause_speed units per real second), and the
// rotate keys move it backwards and forwards in its own time. Its frame stays relative to the
// ship's tile (the tiles simulated around the ship are what it can see), so moving it never
// grows the map: the simulation stays a function of its input alone.
#pragma once

#include <optional>
#include <string>

#include "ads/view.h"

namespace ads {

struct camera_rules {
    double tick_time = 0;    // proper time of one tick (ads.simspeed / game.tick_rate)
    double accel = 0;        // rapidity per unit of proper time (ads.accel)
    double pause_speed = 0;  // slice distance per real second (view.pause_speed)
    double tick_seconds = 0; // real seconds per tick (1 / game.tick_rate)
    double time_unit = 1;    // for the status line (view.ads_time_unit)
};

class camera {
public:
    // At the ship's present event, looking as the ship does (turned as its view is, under
    // view.auto_angle, with the view options given).
    void start(const world& w);
    void start(const world& w, const view_options& v);
    void stop() { active_ = false; }
    bool active() const { return active_; }

    // One tick of the camera controls (see above).
    void tick(const input::tick_command& c, const camera_rules& r);

    const observer& eye() const { return eye_; }
    // What the camera has done: time moved, boosts and translations, for the HUD.
    std::string status(const camera_rules& r) const;

private:
    observer eye_;
    double time_moved_ = 0, rapidity_spent_ = 0, distance_moved_ = 0;
    bool active_ = false;
};

// The observer riding object `index` (a rock or missile whose home tile is simulated): its
// frame where its worldline meets the ship's present slice. Empty when it cannot be seen.
std::optional<observer> object_observer(const world& w, std::int32_t index);

}  // namespace ads
