// The ship's hull and the heading of its ghosts.
#include "ads/view_ship.h"

#include <array>
#include <cmath>

namespace ads {
namespace {

// The reference's ship outline in Klein coordinates of S at creature scale 1, x forward: nose,
// the cockpit's shoulders, the wings swept back to their tips, the tail; symmetric in y.
constexpr std::array<std::array<double, 2>, 20> hull_outline = {{
    {0.0699706, 0},          {0.0509304, 0.019032},   {0.0056909, 0.023788},   {0.0318813, 0.0309258},
    {0.0330715, 0.0368693},  {0.00331668, 0.0380512}, {-0.0630665, 0.0699568}, {-0.0619577, 0.041535},
    {-0.0678691, 0.0415233}, {-0.0678946, 0.0261072}, {-0.0572505, 0.0237463}, {-0.0572505, -0.0237463},
    {-0.0678946, -0.0261072}, {-0.0678691, -0.0415233}, {-0.0619577, -0.041535}, {-0.0630665, -0.0699568},
    {0.00331668, -0.0380512}, {0.0330715, -0.0368693}, {0.0318813, -0.0309258}, {0.0056909, -0.023788},
}};

// The ship's clock as the simulation runs it (M^t when it auto-rotates).
math::shift_matrix ship_clock_of(const world& w, double t)
{
    return w.r.auto_rotate ? math::time_shift(t) : math::ship_clock(t);
}

}  // namespace

std::vector<math::vec4> ship_hull(double scale, double heading)
{
    double c = std::cos(heading), s = std::sin(heading);
    std::vector<math::vec4> out;
    out.reserve(hull_outline.size());
    for (auto [x0, y0] : hull_outline) {
        double x = scale * (c * x0 - s * y0), y = scale * (s * x0 + c * y0);
        double n = std::sqrt(1 - x * x - y * y);
        out.push_back({{x / n, y / n, 0, 1 / n}});
    }
    return out;
}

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
