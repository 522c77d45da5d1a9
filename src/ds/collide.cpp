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

std::optional<tube_stay> tube_interval(const math::mat4& a, double radius)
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
    tube_stay stay{f > 0 ? 0.5 * std::log(f / big) : -HUGE_VAL, e > 0 ? 0.5 * std::log(big / e) : HUGE_VAL};
    // The same tube also surrounds the disc's antipode (y2 < 0); a timelike worldline keeps to
    // one of the two along its stay, so the sign at any inside moment decides.
    double s = std::isfinite(stay.enter) ? stay.enter : std::isfinite(stay.leave) ? stay.leave : 0;
    double y2 = a[2][2] * std::cosh(s) + a[2][3] * std::sinh(s);
    if (!(y2 > 0)) return std::nullopt;
    return stay;
}

std::optional<double> tube_entry(const math::mat4& a, double s0, double s1, double radius)
{
    auto stay = tube_interval(a, radius);
    if (!stay) return std::nullopt;
    double s = std::fmax(stay->enter, s0);
    if (!(s <= s1) || !(s <= stay->leave)) return std::nullopt;
    return s;
}

}  // namespace ds
