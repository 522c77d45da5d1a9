// An oracle for outline contacts, independent of collide_shape: it samples the mover's times
// finely and tests, in the mover's slice at each, whether the two bodies overlap.
//
// A body's region is where the fibre of a point (the point of S on its M^t orbit, found by
// turning the point back by its time angle) lies in the outline's polygon in the base H^2,
// whose geodesics are straight in the base's Klein coordinates: a point of S at distance r and
// angle a is the base point at distance 2r, Klein radius tanh 2r. Membership is a plain
// point-in-polygon (crossing count) there, of the whole outline, not of its pieces. The bodies
// overlap in a slice when a sample of either boundary (each edge at `per_edge` points along its
// base geodesic, corners included) lies in the other body.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "ads/shapes.h"
#include "math/ads.h"

namespace ads_test {

using klein_point = std::pair<double, double>;

// y in S at distance r, angle a: Klein radius tanh 2r = 2 tanh r / (1 + tanh^2 r), tanh r =
// |(y0, y1)| / y3.
inline klein_point base_klein(const math::vec4& y)
{
    double k = 2 * y[3] / (y[3] * y[3] + y[0] * y[0] + y[1] * y[1]);
    return {k * y[0], k * y[1]};
}

inline math::vec4 from_base_klein(const klein_point& k)
{
    double t = std::hypot(k.first, k.second), r = std::atanh(t) / 2, a = std::atan2(k.second, k.first);
    return {{std::sinh(r) * std::cos(a), std::sinh(r) * std::sin(a), 0, std::cosh(r)}};
}

inline bool in_polygon(const std::vector<klein_point>& poly, const klein_point& p)
{
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        auto [xi, yi] = poly[i];
        auto [xj, yj] = poly[j];
        if ((yi > p.second) != (yj > p.second) && p.first < (xj - xi) * (p.second - yi) / (yj - yi) + xi) inside = !inside;
    }
    return inside;
}

// The point of S on the M^t orbit of x: M^-theta x, theta = atan2(x2, x3).
inline math::vec4 fibre_in_slice(const math::vec4& x)
{
    double n = std::hypot(x[2], x[3]), c = x[3] / n, s = x[2] / n;
    return {{c * x[0] - s * x[1], c * x[1] + s * x[0], 0, n}};
}

struct oracle_body {
    std::vector<klein_point> polygon;  // the outline in base Klein coordinates
    std::vector<math::vec4> boundary;  // samples of its edges, points of S

    oracle_body(const ads::outline& o, int per_edge)
    {
        for (const math::vec4& y : o.points) polygon.push_back(base_klein(y));
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            klein_point p = polygon[i], q = polygon[(i + 1) % polygon.size()];
            for (int k = 0; k < per_edge; ++k) {
                double t = static_cast<double>(k) / per_edge;
                boundary.push_back(from_base_klein({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)}));
            }
        }
    }
    // Whether the event x (in the body's frame, wrapped) is in the body's tube.
    bool holds(const math::vec4& x) const { return in_polygon(polygon, base_klein(fibre_in_slice(x))); }
};

// Which overlapping events count (e.g. a gate only while closed): the event (wrapped) and the
// mover's time of its slice.
using accept_event = std::function<bool(const math::vec4& x, double u)>;

// Whether, in the slice of the wrapped frame `slice` (the mover's at time u), the mover and the
// body (wrapped frame at its time 0: `body`) overlap at an accepted event.
inline bool overlap(const math::mat4& slice, const oracle_body& mover, const math::mat4& body, const oracle_body& shape,
                    double u = 0, const accept_event& accept = {})
{
    const math::mat4 j = math::time_rotation(std::numbers::pi / 2);
    math::mat4 body_inverse = math::isometry_inverse(math::ads_signature, body);
    for (const math::vec4& y : mover.boundary) {
        math::vec4 x = slice * y;
        if (shape.holds(body_inverse * x) && (!accept || accept(x, u))) return true;
    }
    math::mat4 rel = math::isometry_inverse(math::ads_signature, slice) * body, rel_j = rel * j;
    for (const math::vec4& z : shape.boundary) {
        math::vec4 p = rel * z, q = rel_j * z;  // its worldline cos t p + sin t q in the slice's frame
        double n = std::hypot(p[2], q[2]);
        math::vec4 x = (q[2] / n) * p - (p[2] / n) * q;  // x2 = 0
        if (x[3] < 0) x = -x;
        if (mover.holds(x) && (!accept || accept(slice * x, u))) return true;
    }
    return false;
}

// Where `at` turns true between a (false) and b (true), by `halvings` bisections: the b side.
template <class Test>
double first_true(const Test& at, double a, double b, int halvings)
{
    for (int i = 0; i < halvings; ++i) {
        double m = (a + b) / 2;
        (at(m) ? b : a) = m;
    }
    return b;
}

// The first mover time u in [lo, hi] at which the bodies overlap (at an accepted event), found
// by a scan in steps of `step` (longer while the centres are far apart) and a bisection; frames
// wrapped, the mover's at u = 0 moving by M^u.
inline std::optional<double> first_overlap(const math::mat4& mover_frame, const oracle_body& mover,
                                           const math::mat4& body, const oracle_body& shape, double reach,
                                           double lo, double hi, double step = 1e-3, const accept_event& accept = {})
{
    auto slice_at = [&](double u) { return mover_frame * math::time_rotation(u); };
    auto centre_distance = [&](double u) {
        math::mat4 rel = math::isometry_inverse(math::ads_signature, slice_at(u)) * body;
        math::vec4 c = rel * math::ads_origin, cj = rel * (math::time_rotation(std::numbers::pi / 2) * math::ads_origin);
        double n = std::hypot(c[2], cj[2]);
        math::vec4 x = (cj[2] / n) * c - (c[2] / n) * cj;
        return std::acosh(std::fmax(1.0, std::fabs(x[3])));
    };
    auto at = [&](double u) { return overlap(slice_at(u), mover, body, shape, u, accept); };
    if (at(lo)) return lo;
    double u = lo;
    while (u < hi) {
        double d = centre_distance(u);
        // The centre's crossing moves by at most cosh d per unit of u (the slices' lapse there).
        double next = std::fmin(hi, u + std::fmax(step, (d - reach) / (2 * std::cosh(d))));
        if (at(next)) return first_true(at, u, next, 50);
        u = next;
    }
    return std::nullopt;
}

// The first s in [lo, hi] at which the point path cos s P + sin s Q (P, Q: columns 3 and 2 of
// `rel`, the path's frame relative to the body's, wrapped) lies in the body's tube: a scan in
// steps of `step` (the path moves by about its speed times step; outlines' features are
// hundredths) and a bisection. Paths through a star's notches may enter more than once: the
// scan finds the first entry.
inline std::optional<double> first_inside(const oracle_body& body, const math::mat4& rel, double lo, double hi,
                                          double step = 1e-4)
{
    auto at = [&](double s) { return body.holds(std::cos(s) * rel.column(3) + std::sin(s) * rel.column(2)); };
    if (at(lo)) return lo;
    for (double s = lo; s < hi;) {
        double next = std::fmin(hi, s + step);
        if (at(next)) return first_true(at, s, next, 60);
        s = next;
    }
    return std::nullopt;
}

}  // namespace ads_test
