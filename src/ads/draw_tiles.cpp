// The map: each tile's heptagon where its static worldlines meet the observer's slice or cone.
//
// A tile's outline points are fixed in the tile's frame, so one matrix per tile (the tile's
// frame seen by the observer) carries all of them, each through its own closed-form crossing.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ads/draw_scene.h"

namespace ads {
namespace {

constexpr int edge_steps = 4;            // points per edge of a tile drawn large
constexpr double small_tile_px = 8;      // below this size a tile is drawn by its 7 corners
constexpr double medium_tile_px = 30;    // below this by 14 points
constexpr double tile_radius = 0.3104;   // slice circumradius of a tile (half the H^2 one), a bound
// The outline of a tile in its own frame: the corners and, between them, points of the
// edges. An edge is an H^2 geodesic between the corners (the tiles are the Voronoi cells of
// their centres in H^2); a point of S stands for the H^2 point in the same direction at twice
// the distance, so each edge point is found in H^2 and its distance halved.
const std::vector<math::vec4>& outline_points()
{
    static const std::vector<math::vec4> points = [] {
        auto in_h2 = [](const math::vec4& y) {  // the H^2 point of y: same direction, twice as far
            double r = std::acosh(y[3]), n = std::hypot(y[0], y[1]);
            return std::array<double, 3>{std::sinh(2 * r) * y[0] / n, std::sinh(2 * r) * y[1] / n, std::cosh(2 * r)};
        };
        std::vector<math::vec4> out;
        const auto& c = tile_corners();
        for (std::size_t i = 0; i < c.size(); ++i) {
            auto a = in_h2(c[i]), b = in_h2(c[(i + 1) % c.size()]);
            for (int k = 0; k < edge_steps; ++k) {
                double f = static_cast<double>(k) / edge_steps;
                double x = (1 - f) * a[0] + f * b[0], y = (1 - f) * a[1] + f * b[1], z = (1 - f) * a[2] + f * b[2];
                double n = std::sqrt(z * z - x * x - y * y);
                double half = std::acosh(z / n) / 2, dir = std::atan2(y, x);
                out.push_back({{std::sinh(half) * std::cos(dir), std::sinh(half) * std::sin(dir), 0, std::cosh(half)}});
            }
        }
        return out;
    }();
    return points;
}

struct land_colours {
    std::uint32_t fill, outline;
};

land_colours colours_of(land l)
{
    switch (l) {
    case land::asteroid_field: return {0x303010, 0xC0C080};
    case land::war_zone: return {0x301010, 0xC08080};
    case land::gate_zone: return {0x103010, 0x80C080};
    case land::space_roads: break;
    }
    return {0x101030, 0x8080C0};
}

}  // namespace

// See draw_scene.h.
void inset(std::vector<render::point>& poly, double cx, double cy)
{
    constexpr double outline_px = 1;
    for (render::point& q : poly) {
        double x = q.x.to_double(), y = q.y.to_double();
        double dx = cx - x, dy = cy - y, d = std::hypot(dx, dy);
        double f = d > 4 * outline_px ? outline_px / 2 / d : 0.125;
        q = render::pt(x + f * dx, y + f * dy);
    }
}

void fill_sparse(render::painter& p, const std::vector<render::point>& points, const std::vector<std::size_t>& ends,
                 render::colour c)
{
    if (ends.empty()) return;
    render::rasterizer& r = p.begin_path();
    std::size_t from = 0;
    for (std::size_t end : ends) {
        r.add_contour(std::span(points).subspan(from, end - from));
        from = end;
    }
    r.set_dense_limit(0);
    p.fill_path(c, render::fill_rule::nonzero);
    r.set_dense_limit(rasterizer_dense_default);
}

// Two circles of 4-pixel chords (at least 32), the inner one reversed.
void stroke_ring(render::painter& p, double cx, double cy, double radius, double width, render::colour c)
{
    int n = std::max(32, static_cast<int>(2 * std::numbers::pi * radius / 4));
    std::vector<render::point> points;
    for (double r : {radius + width / 2, radius - width / 2})
        for (int k = 0; k < n; ++k) {
            double a = 2 * std::numbers::pi * (r == radius + width / 2 ? k : n - k) / n;
            points.push_back(render::pt(cx + r * std::cos(a), cy + r * std::sin(a)));
        }
    fill_sparse(p, points, {static_cast<std::size_t>(n), static_cast<std::size_t>(2 * n)}, c);
}

namespace {

// What a tile shows at tile time t (the reference's colours): its land, or its wall; a gate in
// orange-red while closed and dark blue while open, with a white outline.
land_colours look_at(const tile_state& st, double t)
{
    switch (st.kind) {
    case wall::solid: return {0x603000, colours_of(st.where).outline};
    case wall::destructible:
        if (t < st.destroyed_at) return {0x301800, colours_of(st.where).outline};
        break;
    case wall::great_wall: return {0xC0C0C0, 0xFFFFFF};
    case wall::gate: return {st.gate.closed_at(t) ? 0xA04020u : 0x080828u, 0xFFFFFF};
    case wall::none: break;
    }
    return colours_of(st.where);
}

// The tile times in (lo, hi) at which the tile's look changes, in order (at most `most`).
std::vector<double> changes(const tile_state& st, double lo, double hi)
{
    constexpr int most = 64;
    std::vector<double> out;
    if (st.kind == wall::destructible && st.destroyed_at > lo && st.destroyed_at < hi) out.push_back(st.destroyed_at);
    if (st.kind != wall::gate) return out;
    for (double t = lo; static_cast<int>(out.size()) < most;) {
        double next = st.gate.closed_at(t) ? st.gate.next_open(t) : st.gate.next_closed(t);
        if (!(next > t) || next >= hi) break;
        out.push_back(next);
        t = next;
    }
    return out;
}

// Keeps the outline in s.points for the pass over all the fills.
void remember_outline(scene& s, std::uint32_t rgb)
{
    s.outline_points.insert(s.outline_points.end(), s.points.begin(), s.points.end());
    s.outline_ends.push_back({s.outline_points.size(), rgb});
}

// The part of the polygon where t >= cut (keep_above) or t <= cut, into `out`: t and the
// position vary linearly along each edge, so the cut is where the edge reaches that time.
void clip(const std::vector<timed_point>& poly, double cut, bool keep_above, std::vector<timed_point>& out)
{
    out.clear();
    auto inside = [&](const timed_point& p) { return keep_above ? p.t >= cut : p.t <= cut; };
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const timed_point &a = poly[i], &b = poly[(i + 1) % poly.size()];
        if (inside(a)) out.push_back(a);
        if (inside(a) != inside(b)) {
            double f = (cut - a.t) / (b.t - a.t);
            out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), cut});
        }
    }
}

// A wall or gate whose look changes in time: the polygon cut into bands of equal look by the
// tile times of its points, and its outline. The points of the tile meet the
// observer's slice at different tile times (the relativity of simultaneity): a gate that
// opens is seen opening as a front that sweeps across it.
void draw_bands(scene& s, const tile_state& st, const body_lines& lines, const std::vector<math::vec4>& outline,
                int step, double centre_time, double cx, double cy)
{
    double centre_wrapped = wrapped_time(lines, math::ads_origin, s.v.mode);
    std::vector<timed_point>& poly = s.bands.poly;
    poly.clear();
    double lo = forever, hi = -forever;
    bool all_timed = true;
    for (std::size_t k = 0; k < outline.size(); k += step) {
        auto [x, y] = s.screen.xy(cross(lines, outline[k], s.v));
        double t = centre_time + std::remainder(wrapped_time(lines, outline[k], s.v.mode) - centre_wrapped, 2 * std::numbers::pi);
        poly.push_back({x, y, t});
        lo = t < lo ? t : lo, hi = t > hi ? t : hi;  // NaN ignored, as std::fmin and std::fmax
        all_timed = all_timed && t == t;
    }
    (void)cx, (void)cy;
    s.points.clear();
    for (const timed_point& q : poly) s.points.push_back(render::pt(q.x, q.y));
    remember_outline(s, look_at(st, centre_time).outline);
    std::vector<double> cuts = changes(st, lo, hi);
    if (cuts.empty() && all_timed) {
        // One look over [lo, hi]: the single band is the whole polygon (every point lies in it,
        // so both clips keep it as it is), already in s.points.
        if (poly.size() >= 3) fill_centres(s.p.target(), s.points, look_at(st, (lo + hi) / 2).fill, s.fill);
        return;
    }
    cuts.insert(cuts.begin(), lo);
    cuts.push_back(hi);
    for (std::size_t b = 0; b + 1 < cuts.size(); ++b) {
        clip(poly, cuts[b], true, s.bands.above);
        clip(s.bands.above, cuts[b + 1], false, s.bands.band);
        if (s.bands.band.size() < 3) continue;
        s.points.clear();
        for (const timed_point& q : s.bands.band) s.points.push_back(render::pt(q.x, q.y));
        fill_centres(s.p.target(), s.points, look_at(st, (cuts[b] + cuts[b + 1]) / 2).fill, s.fill);
    }
}

// Every step-th outline point where it meets the view, on the screen, into s.points: as
// s.screen.at(cross(...)) point by point, with the common case (the present slice in the
// Poincare disk) in a loop of its own, the same arithmetic inline.
void project_outline(scene& s, const body_lines& lines, const std::vector<math::vec4>& outline, int step)
{
    s.points.clear();
    const screen_map& m = s.screen;
    if (s.v.mode != view_mode::present || m.model != projection::poincare) {
        for (std::size_t k = 0; k < outline.size(); k += step) s.points.push_back(m.at(cross(lines, outline[k], s.v)));
        return;
    }
    for (std::size_t k = 0; k < outline.size(); k += step) {
        auto [u, v] = poincare_of(cross_present(lines, outline[k]));
        s.points.push_back(render::pt(m.cx + m.radius * u, m.cy - m.radius * v));
    }
}

bool changes_in_time(const tile_state& st)
{
    return st.kind == wall::gate || (st.kind == wall::destructible && st.destroyed_at != forever);
}

}  // namespace

void draw_tiles(scene& s)
{
    const std::vector<math::vec4>& outline = outline_points();
    for (std::size_t i : s.tiles) {
        const tiling::placed_tile& t = s.placed[i];
        const tile_state& st = tile_at(s.w, t.tile);
        if (!st.generated) continue;  // as the reference: a tile is drawn once it is made
        const body_lines& lines = s.near_lines[i];
        slice_ray centre = cross(lines, math::ads_origin, s.v);
        auto [x, y] = s.screen.xy(centre);
        double reach = screen_reach(s.screen, centre, tile_radius);
        if (!s.screen.visible(x, y, reach)) continue;
        // Fewer points where the edges are nearly straight on the screen.
        double size = screen_size(s.screen, centre, tile_radius);
        int step = size < small_tile_px ? edge_steps : size < medium_tile_px ? edge_steps / 2 : 1;
        ++s.drawn.tiles;
        if (changes_in_time(st)) {
            draw_bands(s, st, lines, outline, step, body_time(s, t.frame), x, y);
            continue;
        }
        project_outline(s, lines, outline, step);
        land_colours c = look_at(st, 0);
        fill_centres(s.p.target(), s.points, c.fill, s.fill);
        remember_outline(s, c.outline);
    }
    hairline_outlines(s.p, s.outline_points, s.outline_ends, s.segments);
    if (!s.v.proper_times) return;
    // Labels only where they fit: on tiles at least one and a half labels high.
    double least = 1.5 * label_height(s);
    for (std::size_t i : s.tiles) {
        const tiling::placed_tile& t = s.placed[i];
        if (!tile_at(s.w, t.tile).generated) continue;
        slice_ray centre = cross(s.near_lines[i], math::ads_origin, s.v);
        auto [x, y] = s.screen.xy(centre);
        if (screen_size(s.screen, centre, tile_radius) < least || !s.screen.visible(x, y, 0)) continue;
        draw_label(s, x, y, body_time(s, t.frame), 0xFF4040);
    }
}

}  // namespace ads
