// The closed-form first contact of a geodesic with a rigid disk's tube.
#include "ads/collide.h"

#include <cmath>
#include <numbers>

namespace ads {
namespace {

constexpr double two_pi = 2 * std::numbers::pi;

struct wave {
    double mean, amplitude, phase;
    double at(double s) const { return mean + amplitude * std::cos(2 * s - phase); }
};

// x2^2 + x3^2 of cos s B e3 + sin s B e2, as mean + amplitude cos(2s - phase).
wave separation(const math::mat4& b)
{
    double p = b[2][3] * b[2][3] + b[3][3] * b[3][3];  // at s = 0
    double q = b[2][2] * b[2][2] + b[3][2] * b[3][2];  // at s = pi/2
    double c = b[2][3] * b[2][2] + b[3][3] * b[3][2];  // cross term: c sin 2s
    double half = (p - q) / 2;
    return {(p + q) / 2, std::hypot(half, c), std::atan2(c, half)};
}

}  // namespace

std::optional<double> first_contact(const math::mat4& b, double radius, double lo, double hi)
{
    return first_within(b, std::cosh(radius), lo, hi);
}

std::optional<double> first_within(const math::mat4& b, double cosh_limit, double lo, double hi)
{
    if (!(lo <= hi)) return std::nullopt;
    double limit = cosh_limit * cosh_limit;
    wave q = separation(b);
    if (q.mean - q.amplitude > limit) return std::nullopt;  // never near enough: most pairs
    if (q.at(lo) <= limit) return lo;
    if (q.amplitude == 0) return std::nullopt;
    double k = (limit - q.mean) / q.amplitude;
    if (!(k > -1)) return std::nullopt;  // the tube is never entered (or only touched)
    double alpha = std::acos(std::fmin(k, 1.0));
    // Inside is 2s - phase in [alpha, 2 pi - alpha] (mod 2 pi); lo is outside, so the next
    // entry is the first alpha + 2 pi n at or after 2 lo - phase.
    double u_lo = 2 * lo - q.phase;
    double u = alpha + two_pi * std::ceil((u_lo - alpha) / two_pi);
    double s = std::fmax(lo, (u + q.phase) / 2);
    if (s > hi) return std::nullopt;
    return s;
}

math::mat4 contact_rows(const math::mat4& body_inverse, const math::mat4& mover)
{
    math::mat4 b{};
    for (int i = 2; i < 4; ++i)
        for (int j = 2; j < 4; ++j)
            for (int k = 0; k < 4; ++k) b[i][j] += body_inverse[i][k] * mover[k][j];
    return b;
}

double body_time(const math::shift_matrix& a_inverse_f, double s)
{
    math::shift_point p = math::apply(a_inverse_f, math::shift_point{math::ads_origin, math::shift::of(s)});
    return p.h.value();
}

}  // namespace ads
