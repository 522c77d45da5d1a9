// Missiles: firing, flight and hits along worldlines.
#include "ds/missiles.h"

#include <algorithm>
#include <cmath>

#include "ds/collide.h"

namespace ds {

using math::mat4;

void fire(world& w, const params& p, const controls& c)
{
    bool press = c.fire && !w.fire_held;
    w.fire_held = c.fire;
    if (!press || w.ammo < 1 || !w.reason.empty()) return;
    w.ammo -= 1;
    w.shots += 1;
    object m;
    m.kind = object_kind::missile;
    m.T = w.ship.T * thrust_boost(std::cos(w.heading), std::sin(w.heading), p.missile_rapidity);
    m.tb = w.ship.tb;
    m.before = 0;  // a missile exists from its firing on
    m.after = 5 * tau;
    w.objects.push_back(m);
}

namespace {

// The first body the missile's worldline enters for its proper time in [s0, s1]: the bullet's
// index (or -1 for the main star) and the proper time.
struct first_hit {
    double at = HUGE_VAL;
    long index = -2;
};

first_hit first_body(const world& w, const params& p, const object& m, double s0, double s1)
{
    first_hit best;
    double bullet_reach = p.bullet_radius * p.scale;
    for (std::size_t i = 0; i < w.objects.size(); ++i) {
        const object& b = w.objects[i];
        if (b.kind != object_kind::bullet || b.gone || !in_window(b, w.ship.tb)) continue;
        // The missile in the bullet's coordinates: B^-1 L^{tb_m - tb_b} M.
        mat4 a = math::ds_relative(math::ds_frame{b.T, b.tb}, math::ds_frame{m.T, m.tb});
        auto at = tube_entry(a, s0, std::min(s1, best.at), bullet_reach);
        if (at && *at < best.at) best = {*at, static_cast<long>(i)};
    }
    // The star's coordinates at star time tb_m are those in which the missile's frame is M.
    auto star = tube_entry(m.T, s0, std::min(s1, best.at), p.star_radius * p.scale);
    if (star && *star < best.at) best = {*star, -1};
    return best;
}

}  // namespace

void fly_missiles(world& w, const params& p)
{
    for (std::size_t i = 0; i < w.objects.size(); ++i) {
        object& m = w.objects[i];
        if (m.kind != object_kind::missile || m.gone) continue;
        auto c = math::ds_slice_crossing(relative_to_ship(w, m.T, m.tb));
        if (!c || !(c->event[2] > 0)) {
            m.gone = true;  // beyond the ship's horizon
            continue;
        }
        double end = std::max(c->t, m.progress);
        first_hit hit = first_body(w, p, m, m.progress, end);
        m.progress = end;
        if (hit.index == -2) continue;
        w.objects[i].gone = true;
        w.last_hit_time = hit.at;
        if (hit.index >= 0) {
            w.objects[static_cast<std::size_t>(hit.index)].gone = true;
            w.hits += 1;
        }
    }
    std::erase_if(w.objects, [](const object& o) { return o.gone; });
}

}  // namespace ds
