// Outlines as tubes: fibres in the base, convex pieces as half-planes, first contacts.
#include "ads/collide_shape.h"

#include <cmath>
#include <numbers>

#include "ads/collide_wave.h"
#include "math/crossing.h"

namespace ads {
namespace {

constexpr std::size_t max_edges = 8;

double inner(const base_point& a, const base_point& b) { return a[0] * b[0] + a[1] * b[1] - a[2] * b[2]; }

// The symmetric bilinear form whose square is b(x).
base_point fibre_of(const math::vec4& x, const math::vec4& y)
{
    return {x[0] * y[3] + x[3] * y[0] - x[1] * y[2] - x[2] * y[1], x[1] * y[3] + x[3] * y[1] + x[0] * y[2] + x[2] * y[0],
            x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3]};
}

// The unit normal of the base geodesic through p and q, on the side of r: G (p x q), normalised.
base_point edge_normal(const base_point& p, const base_point& q, const base_point& r)
{
    base_point n = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], -(p[0] * q[1] - p[1] * q[0])};
    double scale = 1 / std::sqrt(inner(n, n));
    if (inner(n, r) < 0) scale = -scale;
    return {n[0] * scale, n[1] * scale, n[2] * scale};
}

}  // namespace

base_point fibre_of(const math::vec4& x) { return fibre_of(x, x); }

// b2 = cosh of the base distance from the centre, and a convex piece lies within the disk
// through its farthest corner, of base radius 2 circumradius.
bool may_enter(const outline_tube& body, const fibre_path& path, double radius)
{
    double lowest = path.m[2] - std::hypot(path.c[2], path.d[2]);
    return lowest <= std::cosh(2 * (body.circumradius + radius)) * (1 + 1e-12);
}

bool inside_at(const outline_tube& body, const fibre_path& path, double s)
{
    double c = std::cos(2 * s), d = std::sin(2 * s);
    for (const std::vector<base_point>& piece : body.pieces) {
        bool inside = true;
        for (const base_point& n : piece)
            inside = inside && inner(n, path.m) + c * inner(n, path.c) + d * inner(n, path.d) >= 0;
        if (inside) return true;
    }
    return false;
}

fibre_path fibre_path_of(const math::vec4& p, const math::vec4& q)
{
    base_point pp = fibre_of(p, p), qq = fibre_of(q, q);
    fibre_path f;
    for (int i = 0; i < 3; ++i) f.m[i] = (pp[i] + qq[i]) / 2, f.c[i] = (pp[i] - qq[i]) / 2;
    f.d = fibre_of(p, q);
    return f;
}

outline_tube tube_of(const outline& o)
{
    outline_tube t;
    t.corners = o.points;
    for (const math::vec4& y : o.points) t.circumradius = std::fmax(t.circumradius, std::acosh(y[3]));
    t.cosh_r = std::cosh(t.circumradius), t.sinh_r = std::sinh(t.circumradius);
    for (const std::vector<math::vec4>& piece : o.pieces) {
        std::vector<base_point> normals;
        std::size_t n = piece.size();
        for (std::size_t i = 0; i < n && normals.size() < max_edges; ++i)
            normals.push_back(edge_normal(fibre_of(piece[i]), fibre_of(piece[(i + 1) % n]), fibre_of(piece[(i + 2) % n])));
        t.pieces.push_back(normals);
    }
    return t;
}

std::optional<double> first_entry(const outline_tube& body, const fibre_path& path, double radius, double lo,
                                  double hi)
{
    if (!(lo <= hi) || !may_enter(body, path, radius)) return std::nullopt;
    double floor = -std::sinh(2 * radius);
    std::optional<double> first;
    std::array<wave, max_edges> waves;
    for (const std::vector<base_point>& piece : body.pieces) {
        for (std::size_t i = 0; i < piece.size(); ++i)
            waves[i] = {inner(piece[i], path.m), inner(piece[i], path.c), inner(piece[i], path.d)};
        auto pass = first_stretch(std::span<const wave>(waves.data(), piece.size()), floor, lo, first ? *first : hi);
        if (pass) first = pass->enter;
    }
    return first;
}

std::optional<double> first_entry(const outline_tube& body, const math::mat4& g, double radius, double lo, double hi)
{
    return first_entry(body, fibre_path_of(g.column(3), g.column(2)), radius, lo, hi);
}

math::mat4 fibre_rows(const math::mat4& body_inverse, const math::mat4& mover)
{
    math::mat4 b{};
    for (int i = 2; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) b[i][j] += body_inverse[i][k] * mover[k][j];
    return b;
}

double broad_limit(const math::mat4& k, double cosh_body_radius, double sinh_mover_radius)
{
    double sigma = std::sqrt(k[2][0] * k[2][0] + k[2][1] * k[2][1] + k[3][0] * k[3][0] + k[3][1] * k[3][1]);
    return cosh_body_radius + sigma * sinh_mover_radius;
}

std::optional<double> broad_start(const math::mat4& k, double cosh_body_radius, double sinh_mover_radius, double lo,
                                  double hi)
{
    return first_within(k, broad_limit(k, cosh_body_radius, sinh_mover_radius), lo, hi);
}

std::optional<outline_contact> first_outline_contact(const math::shift_matrix& f, const outline_tube& mover,
                                                     const math::shift_matrix& a, const outline_tube& body,
                                                     double lo, double hi)
{
    const math::mat4 j = math::time_rotation(std::numbers::pi / 2);  // J = M^(pi/2)
    math::shift_matrix a_inverse_f = math::inverse(a) * f;
    std::optional<outline_contact> best;
    double end = hi;
    // The mover's corners: A^-1 F M^u y = cos u (G y) + sin u (G J y).
    math::mat4 g = math::wrapped(a_inverse_f), gj = g * j;
    const math::vec4* touching = nullptr;
    for (const math::vec4& y : mover.corners)
        if (auto u = first_entry(body, fibre_path_of(g * y, gj * y), 0, lo, end)) end = *u, touching = &y;
    if (touching) {
        math::shift_matrix corner = a_inverse_f * math::lift(math::left_translation(*touching));
        best = outline_contact{end, body_time(corner, end)};
    }
    // The body's corners in the mover's frame, in the body's time from the mover's slice at lo
    // to its slice at the earliest contact so far; the mover's time of an event is its angle
    // in F's frame.
    math::shift_matrix f_inverse_a = math::inverse(a_inverse_f);
    math::mat4 h = math::wrapped(f_inverse_a), hj = h * j;
    for (const math::vec4& y : body.corners) {
        fibre_path path = fibre_path_of(h * y, hj * y);
        if (!may_enter(mover, path, 0)) continue;
        math::shift_matrix corner = f_inverse_a * math::lift(math::left_translation(y));
        double from = math::present_crossing(math::time_shift(-lo) * corner).t.value();
        double to = math::present_crossing(math::time_shift(-end) * corner).t.value();
        auto tau = first_entry(mover, path, 0, from, to);
        if (!tau) continue;
        double u = std::fmin(std::fmax(body_time(corner, *tau), lo), end);
        if (!best || u < best->u) best = outline_contact{u, *tau}, end = u;
    }
    return best;
}

}  // namespace ads
