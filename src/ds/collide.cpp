// Contact times of worldlines with the ship over one tick.
#include "ds/collide.h"

#include <cmath>

#include "math/ds.h"

namespace ds {

std::optional<double> closeness(const math::mat4& a, double s)
{
    auto c = math::ds_slice_crossing(math::ds_time(-s) * a);
    if (!c) return std::nullopt;
    return c->event[2];
}

namespace {

bool inside(const math::mat4& a, double s, double cos_reach)
{
    auto c = closeness(a, s);
    return c && *c > cos_reach;
}

}  // namespace

std::optional<double> contact(const math::mat4& a, double dt, double reach)
{
    double cos_reach = std::cos(reach);
    if (inside(a, 0, cos_reach)) return std::nullopt;
    // A tick is short against any crossing of the disc (the relative speed is below light's,
    // so the distance changes by at most about dt per tick while the reach is ~0.15), so the
    // end and the middle of the tick find every entry.
    double hit = -1;
    for (double s : {dt / 2, dt})
        if (inside(a, s, cos_reach)) {
            hit = s;
            break;
        }
    if (hit < 0) return std::nullopt;
    double lo = hit == dt ? dt / 2 : 0, hi = hit;
    for (int i = 0; i < 48; ++i) {
        double mid = 0.5 * (lo + hi);
        (inside(a, mid, cos_reach) ? hi : lo) = mid;
    }
    return hi;
}

}  // namespace ds
