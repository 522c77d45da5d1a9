// The log and exp maps at O in AdS (universal cover) and dS; formulas in logmap.h.
#include "math/logmap.h"

#include <cmath>

namespace math {

namespace {

constexpr double pi = 3.141592653589793116;

// z / r for the geodesic factor: r = |sin z| (timelike AdS), |sinh z|, |sin z| (dS spacelike);
// the limit at r = 0 is 1 on the light cone of O.
tangent scaled(double x, double y, double t, double factor) { return {x * factor, y * factor, t * factor}; }

}  // namespace

std::optional<tangent> ads_log(const shift_point& p)
{
    vec4 P = wrapped(p);
    double q = P[2] * P[2] - P[0] * P[0] - P[1] * P[1];
    std::int64_t k = p.h.half_turns;
    if (q > 0) {
        // The sheet (k' pi, (k'+1) pi) that holds the angle h = k pi + rest.
        std::int64_t kk = p.h.rest >= 0 ? k : k - 1;
        double sign = kk % 2 == 0 ? 1 : -1;
        double r = std::sqrt(q);
        double z = static_cast<double>(kk) * pi + std::atan2(r, sign * P[3]);
        return scaled(P[0], P[1], P[2], sign * z / r);
    }
    if (k != 0 || P[3] <= 0) {
        if (q == 0 && P[0] == 0 && P[1] == 0 && (p.h.rest == 0)) return tangent{0, 0, static_cast<double>(k) * pi};
        return std::nullopt;
    }
    if (q == 0) return scaled(P[0], P[1], P[2], 1);
    double r = std::sqrt(-q);
    return scaled(P[0], P[1], P[2], std::asinh(r) / r);
}

shift_point ads_exp(const tangent& v)
{
    double q = v.t * v.t - v.x * v.x - v.y * v.y;
    if (q > 0) {
        // z signed (negative into the past), u = v / z future pointing; z = k pi + w, |w| <= pi/2,
        // and exp(z u) = M^{k pi} (cos w O + sin w u), whose principal angle is continuous.
        double z = std::copysign(std::sqrt(q), v.t);
        double k = std::nearbyint(z / pi);
        double w = z - k * pi;
        double f = std::sin(w) / z;
        vec4 x{{v.x * f, v.y * f, v.t * f, std::cos(w)}};
        return canonical(x, shift{static_cast<std::int64_t>(k), 0});
    }
    if (q == 0) return canonical(vec4{{v.x, v.y, v.t, 1}});
    double z = std::sqrt(-q), f = std::sinh(z) / z;
    return canonical(vec4{{v.x * f, v.y * f, v.t * f, std::cosh(z)}});
}

std::optional<tangent> ds_log(const vec4& p)
{
    double q = p[3] * p[3] - p[0] * p[0] - p[1] * p[1];
    if (q > 0) {
        if (p[2] <= 0) return std::nullopt;
        double r = std::sqrt(q);
        return scaled(p[0], p[1], p[3], std::asinh(r) / r);
    }
    if (q == 0) {
        if (p[2] <= 0) return std::nullopt;
        return scaled(p[0], p[1], p[3], 1);
    }
    if (p[2] <= -1) return std::nullopt;
    double r = std::sqrt(-q);
    return scaled(p[0], p[1], p[3], std::atan2(r, p[2]) / r);
}

vec4 ds_exp(const tangent& v)
{
    double q = v.t * v.t - v.x * v.x - v.y * v.y;
    if (q > 0) {
        double z = std::sqrt(q), f = std::sinh(z) / z;
        return {{v.x * f, v.y * f, std::cosh(z), v.t * f}};
    }
    if (q == 0) return {{v.x, v.y, 1, v.t}};
    double z = std::sqrt(-q), f = std::sin(z) / z;
    return {{v.x * f, v.y * f, std::cos(z), v.t * f}};
}

}  // namespace math
