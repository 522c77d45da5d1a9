// The pilot that keeps the home star close.
#include "ds/pilot.h"

#include <algorithm>
#include <cmath>

#include "math/ds.h"

namespace ds {

// Where the star's worldline crosses the ship's present slice, its event x (position) and
// velocity (the worldline's tangent there) in ship coordinates; the stick takes their
// combination, at most full deflection.
input::tick_command keep_the_star(const world& w, std::int64_t t)
{
    input::tick_command c;
    math::mat4 star = relative_to_ship(w, math::mat4::identity(), w.ship.tb);
    if (auto x = math::ds_slice_crossing(star)) {
        double ch = std::cosh(x->t), sh = std::sinh(x->t);
        double ax = sh * star[0][2] + ch * star[0][3] + 2 * x->event[0];
        double ay = sh * star[1][2] + ch * star[1][3] + 2 * x->event[1];
        double n = std::hypot(ax, ay), k = 32000 * std::min(1.0, n) / n;
        if (n > 0.05) c.stick_x = static_cast<std::int16_t>(k * ax), c.stick_y = static_cast<std::int16_t>(k * ay);
    }
    if (t % 90 < 3) c.buttons |= input::bit(input::action::fire);
    return c;
}

}  // namespace ds
