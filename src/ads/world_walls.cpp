// Walls and gates against worldlines: a disk's (the missiles') and the ship's hull. A wall
// stands over its tile's whole tube, a gate only at the tile times its clock is closed, a
// destructible wall until the tile time it was destroyed at.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "ads/collide.h"
#include "ads/world_parts.h"
#include "math/crossing.h"

namespace ads {
namespace {

// The first event in [lo, hi] of the worldline whose columns 2, 3 in the tile's frame are those
// of b (the disk of `radius` about it) inside the tile's tube while the wall stands; rel() is
// the worldline's frame relative to the tile, read only when a pass is found (its tile times).
template <class Relative>
std::optional<wall_contact> standing_contact(const tile_state& st, const math::mat4& b, const Relative& rel,
                                             double radius, double lo, double hi)
{
    for (int passes = 0; passes < 8 && lo <= hi; ++passes) {
        auto pass = first_pass(b, radius, lo, hi);
        if (!pass) return std::nullopt;
        double t_enter = body_time(rel(), pass->enter);
        if (st.kind == wall::gate) {
            double closes = st.gate.next_closed(t_enter);
            if (auto s = when_tile_time(rel(), closes, pass->enter, pass->leave))
                return wall_contact{*s, body_time(rel(), *s)};
        } else if (wall_present(st, t_enter)) {
            return wall_contact{pass->enter, t_enter};
        } else if (st.kind == wall::destructible) {
            return std::nullopt;  // destroyed before: it is gone for every later event too
        }
        if (pass->leave >= hi) return std::nullopt;
        lo = std::nextafter(pass->leave, hi);
    }
    return std::nullopt;
}

// The first tile time in [from, to] at which the tile's corner, on the fibre path `path` in
// the hull's frame (its parameter is the tile time), is inside the hull's tube while the wall
// stands: an entry while it stands, or a gate's closing while inside.
std::optional<double> corner_in_hull(const tile_state& st, const outline_tube& hull, const fibre_path& path,
                                     double from, double to)
{
    std::optional<double> t = first_entry(hull, path, 0, from, to);
    for (int entries = 0; entries < 8 && t; ++entries) {
        if (st.kind != wall::gate) return wall_present(st, *t) ? t : std::nullopt;
        if (st.gate.closed_at(*t)) return t;
        double closes = st.gate.next_closed(*t);
        if (closes > to) return std::nullopt;
        if (inside_at(hull, path, closes)) return closes;
        t = first_entry(hull, path, 0, closes, to);
    }
    return std::nullopt;
}

// The point of S over the base point with Klein coordinates k: b = (k, 1) / sqrt(1 - |k|^2), and
// b(y) = (2 y0 y3, 2 y1 y3, 2 y3^2 - 1) for y in S.
math::vec4 over_base_klein(double kx, double ky)
{
    double b2 = 1 / std::sqrt(1 - kx * kx - ky * ky), y3 = std::sqrt((1 + b2) / 2);
    return {{kx * b2 / (2 * y3), ky * b2 / (2 * y3), 0, y3}};
}

// How far inside the hull's tube the point z (in the hull's frame) is: the largest over the
// pieces of the smallest over their edges of <n, b(z)>, >= 0 inside.
double hull_margin(const outline_tube& hull, const math::vec4& z)
{
    base_point f = fibre_of(z);
    double best = -INFINITY;
    for (const std::vector<base_point>& piece : hull.pieces) {
        double least = INFINITY;
        for (const base_point& n : piece) least = std::fmin(least, n[0] * f[0] + n[1] * f[1] - n[2] * f[2]);
        best = std::fmax(best, least);
    }
    return best;
}

// Base Klein coordinates of a point of S (in the Klein disk of the base, geodesics are straight).
std::array<double, 2> base_klein(const math::vec4& y)
{
    base_point b = fibre_of(y);
    return {b[0] / b[2], b[1] / b[2]};
}

// Where the segment from p to q meets the segment from a to b: the parameters along p-q.
void crossings(const std::array<double, 2>& p, const std::array<double, 2>& q, const std::array<double, 2>& a,
               const std::array<double, 2>& b, std::vector<double>& out)
{
    double rx = q[0] - p[0], ry = q[1] - p[1], sx = b[0] - a[0], sy = b[1] - a[1];
    double det = rx * sy - ry * sx;
    if (det == 0) return;
    double l = ((a[0] - p[0]) * sy - (a[1] - p[1]) * sx) / det, m = ((a[0] - p[0]) * ry - (a[1] - p[1]) * rx) / det;
    if (l > 0 && l < 1 && m >= -1e-9 && m <= 1 + 1e-9) out.push_back(l);
}

// The hull's section of the tile's slice at tile time t, in base Klein coordinates: its corners'
// worldlines cross that slice there (its edges between them are conic arcs, bent by the
// relative speed).
std::vector<std::array<double, 2>> hull_section(const outline_tube& hull, const math::shift_matrix& tile_inverse_ship,
                                                double t)
{
    std::vector<std::array<double, 2>> section;
    for (const math::vec4& y : hull.corners) {
        math::shift_matrix corner = math::time_shift(-t) * tile_inverse_ship * math::lift(math::left_translation(y));
        section.push_back(base_klein(math::present_crossing(corner).event.y));
    }
    return section;
}

// One edge of the tile at tile time t, from corner a to b (base Klein): the least ship time of
// its points inside the hull's tube. Its stretches inside are bracketed by its crossings with
// the hull's section and by 32 even cuts (for what the bent section misses), tested at their
// middles and bisected to their ends on the exact test; along a stretch the ship's time is least
// at an end or at an inner minimum (golden section). Only ship times in [from, end] count.
std::optional<double> earliest_on_edge(const outline_tube& hull, const math::shift_matrix& ship_inverse_tile, double t,
                                       const std::array<double, 2>& a, const std::array<double, 2>& b,
                                       const std::vector<std::array<double, 2>>& section, double from, double end)
{
    constexpr int uniform_cuts = 32;
    math::mat4 to_hull = math::wrapped(ship_inverse_tile) * math::time_rotation(t);
    auto point = [&](double l) { return over_base_klein((1 - l) * a[0] + l * b[0], (1 - l) * a[1] + l * b[1]); };
    auto inside = [&](double l) { return hull_margin(hull, to_hull * point(l)) >= 0; };
    auto ship_time = [&](double l) {
        return math::apply(ship_inverse_tile, math::shift_point{point(l), math::shift::of(t)}).h.value();
    };
    auto bisect = [&](double out, double in) {
        for (int r = 0; r < 60; ++r) {
            double m = (out + in) / 2;
            (inside(m) ? in : out) = m;
        }
        return in;
    };
    std::vector<double> cuts;
    for (int k = 0; k <= uniform_cuts; ++k) cuts.push_back(static_cast<double>(k) / uniform_cuts);
    for (std::size_t k = 0; k < section.size(); ++k) crossings(a, b, section[k], section[(k + 1) % section.size()], cuts);
    std::sort(cuts.begin(), cuts.end());
    std::size_t n = cuts.size() - 1;
    auto mid = [&](std::size_t k) { return (cuts[k] + cuts[k + 1]) / 2; };
    std::optional<double> best;
    auto consider = [&](double l) {
        double u = ship_time(l);
        if (u >= from && u <= end && (!best || u < *best)) best = u;
    };
    for (std::size_t k = 0; k < n; ++k) {
        if (!inside(mid(k))) continue;
        std::size_t last = k;
        while (last + 1 < n && inside(mid(last + 1))) ++last;
        double start = k > 0 ? bisect(mid(k - 1), mid(k)) : 0.0;
        double stop = last + 1 < n ? bisect(mid(last + 1), mid(last)) : 1.0;
        consider(start), consider(stop);
        for (int g = 0; g < 80 && stop - start > 1e-13; ++g) {
            double m1 = stop - 0.618033988749895 * (stop - start), m2 = start + 0.618033988749895 * (stop - start);
            bool left = ship_time(m1) < ship_time(m2);
            (left ? stop : start) = left ? m2 : m1;
        }
        consider((start + stop) / 2);
        k = last;
    }
    return best;
}

// A gate that closes at tile time t while the hull straddles its tile's edge first catches it
// where an edge of the tile, at that tile time (in the tile's slice T M^t S), lies inside the
// hull: the earliest such ship time in [from, end].
std::optional<double> edge_at_closing(const outline_tube& hull, const math::shift_matrix& ship_inverse_tile, double t,
                                      double from, double end)
{
    std::vector<std::array<double, 2>> section = hull_section(hull, math::inverse(ship_inverse_tile), t);
    const std::vector<math::vec4>& corners = tile_corners();
    std::optional<double> best;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        auto u = earliest_on_edge(hull, ship_inverse_tile, t, base_klein(corners[i]),
                                  base_klein(corners[(i + 1) % corners.size()]), section, from, end);
        if (u && (!best || *u < *best)) best = u;
    }
    return best;
}

// The hull cannot reach the tile's tube over [lo, hi]: the hull's centre at s = u - lo has
// Q(s) = x2^2 + x3^2 = m + h cos 2s + c sin 2s in the tile's frame (k = its rows 2, 3 at u = lo),
// which moves by at most 2 (|h| + |c|) per unit, and stays above the broad phase's bound.
bool out_of_reach(const math::mat4& k, double limit, double span)
{
    double p = k[2][3] * k[2][3] + k[3][3] * k[3][3], q = k[2][2] * k[2][2] + k[3][2] * k[3][2];
    double c = k[2][3] * k[2][2] + k[3][3] * k[3][2];
    return span < 0.5 && p - 2 * (std::fabs(p - q) / 2 + std::fabs(c)) * span > limit * limit * (1 + 1e-9);
}

// The closings of the gate between the least tile time of the hull's corners at `from` and the
// greatest at `end` (tile time grows along every worldline, and across the hull it is linear but
// for the edges' bows, so the hull's events lie between), each against the tile's edges
// (edge_at_closing).
std::optional<wall_contact> closing_on_edges(const tile_state& st, const outline_tube& hull,
                                             const math::shift_matrix& ship, const math::shift_matrix& frame,
                                             const math::shift_matrix& ship_inverse_tile, double from, double end)
{
    double first = INFINITY, last = -INFINITY;
    math::shift_matrix tile_inverse_ship = math::inverse(frame) * ship;
    for (const math::vec4& y : hull.corners) {
        math::shift_matrix corner = tile_inverse_ship * math::lift(math::left_translation(y));
        first = std::fmin(first, body_time(corner, from));
        last = std::fmax(last, body_time(corner, end));
    }
    std::optional<wall_contact> best;
    for (double t = st.gate.next_closed(first); t <= last; t = st.gate.next_closed(st.gate.next_open(t))) {
        if (t > first || !st.gate.closed_at(first))  // a closing, not a band already under way
            if (auto u = edge_at_closing(hull, ship_inverse_tile, t, from, best ? best->s : end)) best = wall_contact{*u, t};
        if (best) break;
    }
    return best;
}

}  // namespace

math::shift_matrix ship_body(const world& w, const math::shift_matrix& f0) { return f0 * math::lift(spin_to(w.heading)); }

std::optional<wall_contact> tile_wall_contact(const world& w, tiling::tile_id tile, const math::shift_matrix& frame,
                                              const math::mat4& inverse, const math::shift_matrix& f,
                                              const math::mat4& mover, double radius, double lo, double hi,
                                              bool missile)
{
    const tile_state& st = tile_at(w, tile);
    if (missile && !stops_missiles(st.kind)) return std::nullopt;
    // Only columns 2 and 3 of tile^-1 F enter the passage (collide.h): 32 products, not 64.
    math::mat4 b{};
    for (int i = 0; i < 4; ++i)
        for (int j = 2; j < 4; ++j)
            for (int k = 0; k < 4; ++k) b[i][j] += inverse[i][k] * mover[k][j];
    std::optional<math::shift_matrix> rel_once;
    auto rel = [&]() -> const math::shift_matrix& {
        if (!rel_once) rel_once = math::inverse(frame) * f;
        return *rel_once;
    };
    return standing_contact(st, b, rel, radius, lo, hi);
}

// The hull's corners into the tile's tube (in the ship's time, first_pass at radius 0, with the
// gate clock and destroyed walls read at each corner's tile time), then the tile's corners into
// the hull's tube (in the tile's time, from the ship's slice at lo to the earliest contact so
// far). A gate that closes while the hull straddles the tile's edge is found at the first
// corner, of either, inside the other at a closed time.
std::optional<wall_contact> hull_against_wall(const world& w, const world::near_wall& nw,
                                              const math::shift_matrix& ship, const math::mat4& mover_lo, double lo,
                                              double hi)
{
    static const double cosh_tile = std::cosh(tile_circumradius());
    const outline_tube& hull = w.shapes.ship;
    math::mat4 k = fibre_rows(nw.inverse, mover_lo);
    double limit = broad_limit(k, cosh_tile, hull.sinh_r);
    if (out_of_reach(k, limit, hi - lo)) return std::nullopt;
    auto start = first_within(k, limit, 0, hi - lo);
    if (!start) return std::nullopt;
    const tiling::placed_tile& p = w.near[nw.near];
    const tile_state& st = tile_at(w, p.tile);
    const math::mat4 j = math::time_rotation(std::numbers::pi / 2);
    std::optional<wall_contact> best;
    double from = lo + *start, end = hi;
    math::mat4 g = nw.inverse * math::wrapped(ship), gj = g * j;
    for (const math::vec4& y : hull.corners) {
        math::mat4 b{};
        b.set_column(3, g * y);
        b.set_column(2, gj * y);
        auto rel = [&] { return math::inverse(p.frame) * ship * math::lift(math::left_translation(y)); };
        if (auto c = standing_contact(st, b, rel, 0, from, end)) best = c, end = c->s;
    }
    math::shift_matrix ship_inverse_tile = math::inverse(ship) * p.frame;
    math::mat4 h = math::wrapped(ship_inverse_tile), hj = h * j;
    for (const math::vec4& y : tile_corners()) {
        fibre_path path = fibre_path_of(h * y, hj * y);
        if (!may_enter(hull, path, 0)) continue;
        math::shift_matrix corner = ship_inverse_tile * math::lift(math::left_translation(y));
        double t0 = math::present_crossing(math::time_shift(-from) * corner).t.value();
        double t1 = math::present_crossing(math::time_shift(-end) * corner).t.value();
        auto t = corner_in_hull(st, hull, path, t0, t1);
        if (!t) continue;
        double u = std::clamp(body_time(corner, *t), from, end);
        if (!best || u < best->s) best = wall_contact{u, *t}, end = u;
    }
    if (st.kind == wall::gate)
        if (auto c = closing_on_edges(st, hull, ship, p.frame, ship_inverse_tile, from, end)) best = c;
    return best;
}

}  // namespace ads
