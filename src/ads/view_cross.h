// Where the worldlines of a rigid body's points meet the observer's present slice or light
// cones, in closed form and with no trigonometry per point.
//
// Every point y (a point of S in the body's own frame) of a tile or of a rigid object moves
// along a M^s y: left translations commute with M^s, so the worldline of the body point is
// a L(y) M^s O = a M^s y. With A = wrapped(a) and J = M^(pi/2) (J y = (y1, -y0, y3, -y2)) the
// wrapped worldline is
//     P(s) = cos s u + sin s v,     u = A y,  v = A J y.
// The observer sits at O with its present slice S = {x2 = 0, x3 > 0}:
//  - present slice: P2 = 0 at cos s : sin s = v2 : -u2, so v2 u - u2 v (or its opposite, the
//    one with x3 > 0) is a positive multiple of the crossing. Nothing is normalised: the disk
//    projections below are homogeneous.
//  - light cones: x3(s) = u3 cos s + v3 sin s = rho cos(s - phi) with rho = |(u3, v3)| >= 1
//    (the present crossing has x3 >= 1); the cone x3 = 1 is met at s = phi -+ delta with
//    cos delta = 1 / rho. The past root (minus) and the future root (plus) are
//        cos s = (u3 +- v3 w) / rho^2,  sin s = (v3 -+ u3 w) / rho^2,  w = sqrt(rho^2 - 1).
//    The event is shown as the ship sees it, carried to S along the observer's own time flow:
//    R_34, giving (P0, P1, 0, |(P2, P3)|) (the direction the light comes from), or, for a ship
//    that auto-rotates (its frame moves by M^t), M^t, which also turns (P0, P1) back by the
//    event's angle atan2(P2, P3).
// Each point is exact for its own worldline: a body is never approximated by its centre.
#pragma once

#include <cmath>
#include <utility>

#include "math/ads.h"

namespace ads {

enum class view_mode : std::uint8_t { present, past_cone, future_cone };

// A positive multiple of a point (x, y, 0, w) of S: w > 0 and w^2 > x^2 + y^2.
struct slice_ray {
    double x = 0, y = 0, w = 1;
};

// The worldlines a M^s y of all points y of one body, as the two matrices u = A y, v = A J y.
struct body_lines {
    math::mat4 a, aj;
};
body_lines lines_of(const math::mat4& wrapped_frame);

// Where the worldline of the body point y (y2 = 0) meets the observer's slice or cone.
slice_ray cross(const body_lines& b, const math::vec4& y, view_mode mode, bool observer_flow_m = false);

// The present slice's crossing, inline (every outline point of every tile goes through it):
// only the rows that the crossing needs, u = A y and v = A J y with J y = (y1, -y0, y3, 0);
// cos s : sin s = v2 : -u2, the root with x3 > 0. The same arithmetic as cross().
inline slice_ray cross_present(const body_lines& b, const math::vec4& y)
{
    const math::mat4& a = b.a;
    auto u = [&](int i) { return a[i][0] * y[0] + a[i][1] * y[1] + a[i][3] * y[3]; };
    const math::mat4& aj = b.aj;
    auto v = [&](int i) { return aj[i][0] * y[0] + aj[i][1] * y[1] + aj[i][3] * y[3]; };
    double u2 = u(2), v2 = v(2), u3 = u(3), v3 = v(3);
    double c = v2, s = -u2;
    if (c * u3 + s * v3 < 0) c = -c, s = -s;
    return {c * u(0) + s * v(0), c * u(1) + s * v(1), c * u3 + s * v3};
}

// The proper time s, in (-pi, pi], at which the body point y meets the slice or cone (on the
// wrapped worldline: the branch is the caller's, e.g. from math::present_crossing of the centre).
double wrapped_time(const body_lines& b, const math::vec4& y, view_mode mode);
inline double present_time(const body_lines& b, const math::vec4& y) { return wrapped_time(b, y, view_mode::present); }

// The Poincare disk point (x, y) / (w + n), n = sqrt(w^2 - x^2 - y^2), and the Klein disk point
// (x, y) / w of a slice ray.
// Inline, as the crossing: every projected point goes through one of them.
inline std::pair<double, double> poincare_of(const slice_ray& r)
{
    double q = r.w * r.w - r.x * r.x - r.y * r.y;
    double d = r.w + std::sqrt(q > 0 ? q : 0);  // 0 for NaN, as std::fmax(0, q)
    return {r.x / d, r.y / d};
}
inline std::pair<double, double> klein_of(const slice_ray& r) { return {r.x / r.w, r.y / r.w}; }

// cosh of the slice distance from O (the x3 of the normalised point).
double cosh_distance(const slice_ray& r);

}  // namespace ads
