// Closed-form crossings of body-point worldlines with the observer's slice and cones.
#include "ads/view_cross.h"

#include <cmath>
#include <numbers>

namespace ads {

namespace {

// max(0, x), 0 for NaN as std::fmax, without its library call (it is not inlined without
// -ffast-math, and these run for every projected point).
inline double at_least_zero(double x) { return x > 0 ? x : 0; }

// J = M^(pi/2), exactly: (x0, x1, x2, x3) -> (x1, -x0, x3, -x2).
math::mat4 times_j(const math::mat4& a)
{
    math::mat4 r;
    for (int i = 0; i < 4; ++i) {
        r[i][0] = -a[i][1];
        r[i][1] = a[i][0];
        r[i][2] = -a[i][3];
        r[i][3] = a[i][2];
    }
    return r;
}

// A y for y in S (y2 = 0): three columns.
math::vec4 on_slice(const math::mat4& a, const math::vec4& y)
{
    math::vec4 r;
    for (int i = 0; i < 4; ++i) r[i] = a[i][0] * y[0] + a[i][1] * y[1] + a[i][3] * y[3];
    return r;
}

// The (cos s, sin s) of the crossing, up to a positive factor, and u, v.
struct root {
    math::vec4 u, v;
    double c, s;
};

root root_of(const body_lines& b, const math::vec4& y, view_mode mode)
{
    math::vec4 u = on_slice(b.a, y), v = on_slice(b.aj, y);
    if (mode == view_mode::present) {
        // cos s : sin s = v2 : -u2, and the root with x3 = cos s u3 + sin s v3 > 0.
        double c = v[2], s = -u[2];
        double sign = c * u[3] + s * v[3] < 0 ? -1.0 : 1.0;
        return {u, v, sign * c, sign * s};
    }
    double rho2 = u[3] * u[3] + v[3] * v[3];
    double w = std::sqrt(at_least_zero(rho2 - 1));
    double pm = mode == view_mode::past_cone ? 1.0 : -1.0;
    return {u, v, u[3] + pm * v[3] * w, v[3] - pm * u[3] * w};
}

}  // namespace

body_lines lines_of(const math::mat4& wrapped_frame) { return {wrapped_frame, times_j(wrapped_frame)}; }

slice_ray cross(const body_lines& b, const math::vec4& y, view_mode mode, bool observer_flow_m)
{
    if (mode == view_mode::present) return cross_present(b, y);
    root r = root_of(b, y, mode);
    double p0 = r.c * r.u[0] + r.s * r.v[0], p1 = r.c * r.u[1] + r.s * r.v[1];
    double p2 = r.c * r.u[2] + r.s * r.v[2], p3 = r.c * r.u[3] + r.s * r.v[3];
    double rho = std::hypot(p2, p3);
    if (!observer_flow_m) return {p0, p1, rho};
    // M^-theta with cos theta = p3 / rho, sin theta = p2 / rho, all scaled by rho.
    return {p0 * p3 - p1 * p2, p1 * p3 + p0 * p2, rho * rho};
}

double wrapped_time(const body_lines& b, const math::vec4& y, view_mode mode)
{
    root r = root_of(b, y, mode);
    return std::atan2(r.s, r.c);
}

double cosh_distance(const slice_ray& r)
{
    double q = r.w * r.w - r.x * r.x - r.y * r.y;
    double n = std::sqrt(q > 1e-300 ? q : 1e-300);
    return r.w / n;
}

}  // namespace ads
