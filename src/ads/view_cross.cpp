// Closed-form crossings of body-point worldlines with the observer's slice and cones.
#include "ads/view_cross.h"

#include <cmath>
#include <numbers>

namespace ads {

namespace {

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

}  // namespace

body_lines lines_of(const math::mat4& wrapped_frame) { return {wrapped_frame, times_j(wrapped_frame)}; }

slice_ray cross(const body_lines& b, const math::vec4& y, view_mode mode)
{
    math::vec4 u = on_slice(b.a, y), v = on_slice(b.aj, y);
    if (mode == view_mode::present) {
        double cu = v[2], cv = -u[2];
        double w = cu * u[3] + cv * v[3];
        double sign = w < 0 ? -1.0 : 1.0;
        return {sign * (cu * u[0] + cv * v[0]), sign * (cu * u[1] + cv * v[1]), sign * w};
    }
    double rho2 = u[3] * u[3] + v[3] * v[3];
    double w = std::sqrt(std::fmax(0.0, rho2 - 1));
    double pm = mode == view_mode::past_cone ? 1.0 : -1.0;
    double c = u[3] + pm * v[3] * w, s = v[3] - pm * u[3] * w;
    double p2 = c * u[2] + s * v[2], p3 = c * u[3] + s * v[3];
    return {c * u[0] + s * v[0], c * u[1] + s * v[1], std::hypot(p2, p3)};
}

double present_time(const body_lines& b, const math::vec4& y)
{
    math::vec4 u = on_slice(b.a, y), v = on_slice(b.aj, y);
    // cos s : sin s = v2 : -u2, and the root with x3 = cos s u3 + sin s v3 > 0.
    double s = std::atan2(-u[2], v[2]);
    if (v[2] * u[3] - u[2] * v[3] < 0) s = s > 0 ? s - std::numbers::pi : s + std::numbers::pi;
    return s;
}

std::pair<double, double> poincare_of(const slice_ray& r)
{
    double d = r.w + std::sqrt(std::fmax(0.0, r.w * r.w - r.x * r.x - r.y * r.y));
    return {r.x / d, r.y / d};
}

std::pair<double, double> klein_of(const slice_ray& r) { return {r.x / r.w, r.y / r.w}; }

double cosh_distance(const slice_ray& r)
{
    double n = std::sqrt(std::fmax(1e-300, r.w * r.w - r.x * r.x - r.y * r.y));
    return r.w / n;
}

}  // namespace ads
