// Crossings of worldlines with the present slice and the light cones of O, and causal order.
#include "math/crossing.h"

#include <cmath>

namespace math {

namespace {

constexpr double pi = 3.141592653589793116;
constexpr double half_pi = 1.5707963267948966192;
constexpr double two_pi = 6.2831853071795864769;

double turn(const vec4& a, const vec4& b)
{
    return std::atan2(a[3] * b[2] - a[2] * b[3], a[3] * b[3] + a[2] * b[2]);
}

shift full_turns(double n) { return {std::fabs(n) < 1e18 ? 2 * static_cast<std::int64_t>(n) : 0, 0}; }

bool finite(const mat4& m)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m[i][j])) return false;
    return true;
}

// cos(r) v2 + sin(r) v3: the cross product of the direction at angle -r with v's (x3, x2).
double across(double c, double s, const vec4& v) { return c * v[2] + s * v[3]; }

// With a = (T, k pi + r): the angle of j(T) M^t O is Theta(t), Theta(0) = 0, increasing, and
// Theta(t + pi) = Theta(t) + pi. We need Theta(t) = -(k pi + r), i.e. t = -k pi + t' with
// Theta(t') = -r. On the wrapped worldline cos t' T O + sin t' T e2 the angle -r is a line
// through the origin of the (x3, x2) plane: solve for t' there, then take the branch from the
// exact lifted angle of that event. This is t for the canonical frame ac.
shift crossing_time(const shift_matrix& ac)
{
    double c = std::cos(ac.h.rest), s = std::sin(ac.h.rest);
    vec4 pa = ac.T.column(3), pb = ac.T.column(2);
    double alpha = across(c, s, pa), beta = across(c, s, pb);
    double tc = std::atan2(-alpha, beta);
    vec4 v = std::cos(tc) * pa + std::sin(tc) * pb;
    if (c * v[3] - s * v[2] < 0) tc = tc > 0 ? tc - pi : tc + pi;
    shift theta = worldline_event({ac.T, {}}, shift::of(tc)).h;
    double m = std::nearbyint((theta.value() + ac.h.rest) / two_pi);
    return shift{-ac.h.half_turns, 0} + shift::of(tc) - full_turns(m);
}

}  // namespace

crossing present_crossing(const shift_matrix& a)
{
    shift_matrix ac = canonical(a.T, a.h);
    shift t = crossing_time(ac);
    return {t, worldline_event(ac, t)};
}

shift present_crossing_time(const shift_matrix& a) { return crossing_time(canonical(a.T, a.h)); }

// From the present crossing F (angle 0), the worldline is x(s) = cos s F O + sin s F e2 and
// x3(s) = a cos s + b sin s with a = x3 there >= 1. Null separation from O is x3 = 1; between
// the two roots x3 >= 1 > 0, so the angle stays in (-pi/2, pi/2) and the roots are the cone
// crossings: s = atan2(b, a) -+ acos(1 / |(a, b)|).
std::optional<crossing> cone_crossing(const shift_matrix& a, cone which)
{
    if (!finite(a.T) || !std::isfinite(a.h.rest)) return std::nullopt;
    crossing now = present_crossing(a);
    shift_matrix f = compose(a, time_shift(now.t));
    mat4 w = wrapped(f);
    // x3^2 - 1 = x0^2 + x1^2 - x2^2 on the hyperboloid: no cancellation near O.
    double x3 = w[3][3], v3 = w[3][2];
    double d = std::fmax(0.0, w[0][3] * w[0][3] + w[1][3] * w[1][3] - w[2][3] * w[2][3] + v3 * v3);
    double half_width = std::atan(std::sqrt(d));
    double s = std::atan2(v3, x3) + (which == cone::past ? -half_width : half_width);
    if (!std::isfinite(s)) return std::nullopt;
    shift ds = shift::of(s);
    return crossing{now.t + ds, worldline_event(f, ds)};
}

// The ray's (x3, x2) components are A + t B, a straight line, so its angle is h + turn(A, A + t B)
// exactly (A = T O at angle 0); it crosses the present slice where that sum is 0.
std::optional<crossing> light_crossing(const shift_matrix& a)
{
    shift_matrix ac = canonical(a.T, a.h);
    double h = ac.h.value();
    if (!finite(ac.T) || !(std::fabs(h) < two_pi)) return std::nullopt;
    vec4 pa = ac.T.column(3);
    vec4 pb = ac.T.column(0) + ac.T.column(2);
    double c = std::cos(h), s = std::sin(h);
    double den = across(c, s, pb);
    if (den == 0) return std::nullopt;
    double t = -across(c, s, pa) / den;
    vec4 x = pa + t * pb;
    double psi = turn(pa, x);
    if (!std::isfinite(t) || std::fabs(h + psi) > 1e-6) return std::nullopt;
    shift_point e = canonical(x, ac.h);
    double n = std::nearbyint((psi - std::atan2(x[2], x[3])) / two_pi);
    e.h = e.h + full_turns(n);
    return crossing{shift::of(t), e};
}

causal relation(const shift_point& p)
{
    shift_point pc = apply(shift_matrix{}, p);
    double theta = pc.h.value();
    if (theta > half_pi) return causal::future;
    if (theta < -half_pi) return causal::past;
    // |theta| <= pi/2: the wrapped point is M^theta y; timelike from O iff x3 = g(x, O) < 1.
    double x3 = pc.y[3] * std::cos(theta), x2 = pc.y[3] * std::sin(theta);
    if (x3 >= 1 || x2 == 0) return causal::elsewhere;
    return x2 > 0 ? causal::future : causal::past;
}

shift_matrix frame_at(const shift_point& p)
{
    shift_point pc = apply(shift_matrix{}, p);
    return compose(time_shift(pc.h), lift(slice_translation(pc.y)));
}

causal relation(const shift_point& from, const shift_point& to) { return relation(apply(inverse(frame_at(from)), to)); }

}  // namespace math
