// The ship's hull and the heading of its ghosts.
#include "ads/view_ship.h"

#include <cmath>

namespace ads {
namespace {

// The ship's clock as the simulation runs it (M^t when it auto-rotates).
math::shift_matrix ship_clock_of(const world& w, double t)
{
    return w.r.auto_rotate ? math::time_shift(t) : math::ship_clock(t);
}

}  // namespace

// A thrust is T = spin(a) boost(0, 2, dv) spin(-a) on the right of the ship's frame (world.cpp):
// it fixes O and takes the time direction e2 to (sinh dv cos a, sinh dv sin a, cosh dv, 0), so
// a is the direction of T's third column. The frame before it is the previous record's coasted
// by the ship's clock (re-anchoring only changes the tile it is written against).
std::optional<double> heading_at_record(const world& w, std::size_t k)
{
    if (k == 0) return 0.0;
    if (k >= w.history.size()) return std::nullopt;
    const ship_record &before = w.history[k - 1], &now = w.history[k];
    const math::shift_matrix* from = near_frame(w, before.state.tile);
    const math::shift_matrix* to = near_frame(w, now.state.tile);
    if (!from || !to) return std::nullopt;
    math::shift_matrix coasted = *from * before.state.at * ship_clock_of(w, now.pt - before.pt);
    math::mat4 thrust = math::wrapped(math::inverse(coasted) * (*to * now.state.at));
    if (std::hypot(thrust[0][2], thrust[1][2]) < 1e-12) return std::nullopt;  // no boost to read
    return std::atan2(thrust[1][2], thrust[0][2]);
}

double heading_after_record(const world& w, std::size_t k, double t)
{
    std::optional<double> h = heading_at_record(w, k);
    if (!h) return w.heading;
    return w.r.auto_rotate ? *h : *h - t;
}

}  // namespace ads
