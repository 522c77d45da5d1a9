// The paused camera's controls and the observer riding an object (see camera.h).
#include "ads/camera.h"

#include <cmath>
#include <cstdio>

#include "math/crossing.h"

namespace ads {

void camera::start(const world& w)
{
    eye_ = ship_observer(w);
    time_moved_ = rapidity_spent_ = distance_moved_ = 0;
    active_ = true;
}

void camera::start(const world& w, const view_options& v)
{
    start(w);
    eye_ = ship_observer(w, v);
}

// The moves act on the right of the camera's frame, in its own rest frame: a boost against
// its time axis (as thrust does), a translation along its slice (L_14 / L_24 in the paper's
// indices), or its own clock R_34.
void camera::tick(const input::tick_command& c, const camera_rules& r)
{
    if (!active_) return;
    thrust t = thrust_of(c);
    if (t.strength > 0) {
        bool translate = c.held(input::action::fire);
        double amount = translate ? r.pause_speed * r.tick_seconds * t.strength : r.accel * r.tick_time * t.strength;
        int axis = translate ? 3 : 2;
        eye_.frame = eye_.frame * math::lift(spin_to(t.angle) * math::boost(0, axis, amount) * spin_to(-t.angle));
        (translate ? distance_moved_ : rapidity_spent_) += amount;
    }
    int when = c.held(input::action::rotate_right) - c.held(input::action::rotate_left);
    if (when != 0) {
        eye_.frame = eye_.frame * math::ship_clock(when * r.tick_time);
        eye_.proper_time += when * r.tick_time;
        time_moved_ += when * r.tick_time;
    }
    math::renormalise(eye_.frame);
}

std::string camera::status(const camera_rules& r) const
{
    char text[160];
    double unit = r.time_unit > 0 ? r.time_unit : 1;
    std::snprintf(text, sizeof text, "camera: time %+.2f, boosts %.2f, moved %.2f", time_moved_ / unit, rapidity_spent_,
                  distance_moved_);
    return text;
}

std::optional<observer> object_observer(const world& w, std::int32_t index)
{
    if (index < 0 || static_cast<std::size_t>(index) >= w.objects.size()) return std::nullopt;
    const object& o = w.objects[static_cast<std::size_t>(index)];
    const math::shift_matrix* home = near_frame(w, o.where.tile);
    if (!home) return std::nullopt;
    // Its proper time where it meets the ship's present slice, and its frame there.
    math::shift_matrix f = *home * o.where.at;
    double s = math::present_crossing_time(math::inverse(w.ship.at) * f).value();
    if (s >= o.life_end || (o.what == kind::missile && s < 0)) return std::nullopt;
    return observer{o.where.tile, o.where.at * math::time_shift(s), s};
}

}  // namespace ads
