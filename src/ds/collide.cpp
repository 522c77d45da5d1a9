// Contact times of worldlines with the ship over one tick.
#include "ds/collide.h"

#include <cmath>


namespace ds {

// Only rows 2 and 3 of M = L^{-s} A matter (x3 of M L^t O fixes t, x2 is the closeness), and
// L^{-s} mixes just those rows: r2 cosh s - r3 sinh s, r3 cosh s - r2 sinh s. So a sample costs
// a few products instead of a matrix product and a full crossing.
std::optional<double> closeness(const math::mat4& a, double s)
{
    double ch = std::cosh(s), sh = std::sinh(s);
    double m22 = ch * a[2][2] - sh * a[3][2], m23 = ch * a[2][3] - sh * a[3][3];
    double m32 = ch * a[3][2] - sh * a[2][2], m33 = ch * a[3][3] - sh * a[2][3];
    double q = -m32 / m33;  // tanh t of the crossing
    if (!(std::fabs(q) < 1)) return std::nullopt;
    double c = 1 / std::sqrt(1 - q * q);  // cosh t; sinh t = c q
    return c * (m22 + q * m23);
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
    auto start = closeness(a, 0);
    if (start && *start > cos_reach) return std::nullopt;  // inside already: no entry
    // On the ship's slices (static coordinates, lapse cos d) a causal worldline's distance from
    // the ship changes at most as fast as the ship's proper time, so one farther than
    // reach + dt at the start cannot come within reach during the tick.
    if (start && *start < std::cos(std::fmin(reach + 1.001 * dt + 1e-12, 3.14159))) return std::nullopt;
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

std::optional<double> tube_entry(const math::mat4& a, double s0, double s1, double radius)
{
    double p = a[0][2] * a[0][2] + a[1][2] * a[1][2];
    double q = a[0][2] * a[0][3] + a[1][2] * a[1][3];
    double r = a[0][3] * a[0][3] + a[1][3] * a[1][3];
    double k = std::sin(radius) * std::sin(radius);
    // f(u) = E e^u + F e^-u + gamma with u = 2s, E = (alpha + beta) / 2, F = (alpha - beta) / 2.
    double alpha = 0.5 * (p + r), beta = q, gamma = 0.5 * (p - r) - k;
    double e = 0.5 * (alpha + beta), f = 0.5 * (alpha - beta);
    double disc = gamma * gamma - 4 * e * f;
    if (!(gamma < 0) || !(disc >= 0)) return std::nullopt;
    // Roots of e z^2 + gamma z + f in z = e^u, in the form without cancellation.
    double big = 0.5 * (-gamma + std::sqrt(disc));
    double enter = f > 0 ? 0.5 * std::log(f / big) : -HUGE_VAL;
    double leave = e > 0 ? 0.5 * std::log(big / e) : HUGE_VAL;
    double s = std::fmax(enter, s0);
    if (!(s <= s1) || !(s <= leave)) return std::nullopt;
    double y2 = a[2][2] * std::cosh(s) + a[2][3] * std::sinh(s);
    if (!(y2 > 0)) return std::nullopt;  // the tube around the disc's antipode
    return s;
}

}  // namespace ds
