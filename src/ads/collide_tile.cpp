// The closed-form passage of a geodesic through a tile's tube (see collide.h).
#include <array>
#include <cmath>
#include <numbers>

#include "ads/collide_wave.h"
#include "math/linear.h"
#include "tiling/frames.h"

namespace ads {

fibre_quadratic fibre_quadratic_of(const math::mat4& k, const math::mat4& b)
{
    double p[2][2];  // p[row - 2][column - 2] of P = k b
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            double sum = 0;
            for (int l = 0; l < 4; ++l) sum += k[i + 2][l] * b[l][j + 2];
            p[i][j] = sum;
        }
    double alpha = p[0][1] * p[0][1] + p[1][1] * p[1][1];  // s = 0: column 3
    double beta = p[0][0] * p[0][0] + p[1][0] * p[1][0];   // s = pi/2: column 2
    double gamma = p[0][1] * p[0][0] + p[1][1] * p[1][0];
    return {(alpha + beta) / 2, (alpha - beta) / 2, gamma};
}

namespace {

constexpr double two_pi = 2 * std::numbers::pi;
constexpr double slack = 1e-12;  // values this close to the boundary count as on it
constexpr int max_rounds = 256;

// On the boundary (within the slack) and going out: counts as outside, so that a query
// starting where a pass ended does not find the same pass again.
bool leaving(const wave& w, double s, double floor) { return std::fabs(w.at(s) - floor) <= slack && w.slope(s) < 0; }

wave fibre_wave(const math::mat4& k, const math::mat4& b)
{
    fibre_quadratic q = fibre_quadratic_of(k, b);
    return {q.m, q.c, q.d};
}

// The first s' >= s with w(s') >= floor (inside), or infinity.
double next_inside(const wave& w, double floor, double s)
{
    if (w.at(s) >= floor - slack && !leaving(w, s, floor)) return s;
    double a = std::hypot(w.c, w.d);
    if (w.m + a < floor) return INFINITY;
    double phi = std::atan2(w.d, w.c);
    double alpha = std::acos(std::fmin(1.0, (floor - w.m) / a));
    // Inside: 2s - phi in [-alpha, alpha] (mod 2 pi); s is outside, so the next entry is the
    // first -alpha + 2 pi n at or after 2s - phi.
    double u = -alpha + two_pi * std::ceil((2 * s - phi + alpha) / two_pi);
    if (leaving(w, s, floor) && (u + phi) / 2 <= s) u += two_pi;  // not the entry just behind
    return std::fmax(s, (u + phi) / 2);
}

// The first s' >= s with w(s') < floor (outside), or infinity.
double next_outside(const wave& w, double floor, double s)
{
    if (w.at(s) < floor - slack || leaving(w, s, floor)) return s;
    double a = std::hypot(w.c, w.d);
    if (w.m - a >= floor - slack) return INFINITY;
    double phi = std::atan2(w.d, w.c);
    double alpha = std::acos(std::fmax(-1.0, (floor - w.m) / a));
    double u = alpha + two_pi * std::ceil((2 * s - phi - alpha) / two_pi);
    return std::fmax(s, (u + phi) / 2);
}

struct tile_geometry {
    std::array<math::mat4, tiling::sides> to_neighbour;  // C_i^-1
    double edge_scale;                                   // sqrt(2 cosh D - 2) / 2
    double circumradius;                                 // slice units
};

const tile_geometry& geometry()
{
    static const tile_geometry g = [] {
        tile_geometry t;
        double d = tiling::centre_distance();
        for (int i = 0; i < tiling::sides; ++i) {
            math::mat4 c = tiling::turn_steps(2 * i) * tiling::slide(d / 2);
            t.to_neighbour[i] = math::isometry_inverse(math::ads_signature, c);
        }
        t.edge_scale = std::sqrt(2 * std::cosh(d) - 2) / 2;
        t.circumradius = std::acosh(1 / std::tan(std::numbers::pi / 7) / std::tan(std::numbers::pi / 3)) / 2;
        return t;
    }();
    return g;
}

}  // namespace

std::optional<tile_pass> first_pass(const math::mat4& b, double radius, double lo, double hi)
{
    if (!(lo <= hi)) return std::nullopt;
    const tile_geometry& g = geometry();
    wave centre = fibre_wave(math::mat4::identity(), b);
    static thread_local double last_radius = -1, reach = 0;  // the same radius call after call
    if (radius != last_radius) last_radius = radius, reach = std::cosh(g.circumradius + radius);
    double amplitude = std::hypot(centre.c, centre.d);
    if (centre.m - amplitude > reach * reach) return std::nullopt;  // never near
    // Not near in [lo, hi]: Q moves by at most 2 amplitude (hi - lo), and the tube (its edges
    // pushed out by 2 radius in H^2, a little more at the corners) lies within slice distance
    // circumradius + 2 radius of the centre. Most tiles near a slow path are skipped here; the
    // result is the same as without the test.
    static thread_local double near_radius = -1, near_reach = 0;
    if (radius != near_radius) near_radius = radius, near_reach = std::cosh(g.circumradius + 2 * radius + 0.01);
    if (hi - lo < 0.5 && centre.at(lo) - 2 * amplitude * (hi - lo) > near_reach * near_reach) return std::nullopt;
    std::array<wave, tiling::sides> edge;
    for (int i = 0; i < tiling::sides; ++i) edge[i] = fibre_wave(g.to_neighbour[i], b) - centre;
    return first_stretch(edge, -std::sinh(2 * radius) * g.edge_scale, lo, hi);
}

std::optional<tile_pass> first_stretch(std::span<const wave> waves, double floor, double lo, double hi)
{
    double s = lo;
    for (int round = 0; round < max_rounds && s <= hi; ++round) {
        double next = s;
        for (const wave& e : waves) next = std::fmax(next, next_inside(e, floor, s));
        if (next > hi) return std::nullopt;
        if (next == s) {
            double leave = hi;
            for (const wave& e : waves) leave = std::fmin(leave, next_outside(e, floor, s));
            return tile_pass{s, std::fmax(s, leave)};
        }
        s = next;
    }
    return std::nullopt;
}

const std::vector<math::vec4>& tile_corners()
{
    static const std::vector<math::vec4> corners = [] {
        double r = tile_circumradius();
        std::vector<math::vec4> c;
        for (int i = 0; i < 7; ++i) {
            double a = 2 * std::numbers::pi * (i + 0.5) / 7;
            c.push_back({{std::sinh(r) * std::cos(a), std::sinh(r) * std::sin(a), 0, std::cosh(r)}});
        }
        return c;
    }();
    return corners;
}

double tile_circumradius() { return geometry().circumradius; }

std::optional<double> when_tile_time(const math::shift_matrix& a_inverse_f, double when, double lo, double hi)
{
    double t_lo = body_time(a_inverse_f, lo);
    if (t_lo >= when) return lo;
    if (body_time(a_inverse_f, hi) < when) return std::nullopt;
    // Bisection on a strictly growing function, to the last bit of s.
    for (int i = 0; i < 200 && lo < hi; ++i) {
        double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        if (body_time(a_inverse_f, mid) >= when) hi = mid;
        else lo = mid;
    }
    return hi;
}

}  // namespace ads
