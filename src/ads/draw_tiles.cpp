// The map: each tile's heptagon where its static worldlines meet the observer's slice or cone.
//
// A tile's outline points are fixed in the tile's frame, so one matrix per tile (the tile's
// frame seen by the observer) carries all of them, each through its own closed-form crossing.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ads/draw_scene.h"
#include "ads/generate.h"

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

void draw_tiles(scene& s)
{
    const std::vector<math::vec4>& outline = outline_points();
    for (std::size_t i : s.tiles) {
        const tiling::placed_tile& t = s.w.near[i];
        body_lines lines = lines_seen(s, t.frame);
        slice_ray centre = cross(lines, math::ads_origin, s.v.mode);
        auto [x, y] = s.screen.xy(centre);
        double reach = screen_reach(s.screen, centre, tile_radius);
        if (!s.screen.visible(x, y, reach)) continue;
        s.points.clear();
        // Fewer points where the edges are nearly straight on the screen.
        double size = screen_size(s.screen, centre, tile_radius);
        int step = size < small_tile_px ? edge_steps : size < medium_tile_px ? edge_steps / 2 : 1;
        for (std::size_t k = 0; k < outline.size(); k += step) s.points.push_back(s.screen.at(cross(lines, outline[k], s.v.mode)));
        land l = land_of(s.w, t.tile);
        s.p.fill_polygon(s.points, {colours_of(l).outline, 255});
        inset(s.points, x, y);
        s.p.fill_polygon(s.points, {colours_of(l).fill, 255});
        ++s.drawn.tiles;
    }
    if (!s.v.proper_times) return;
    for (std::size_t i : s.tiles) {
        const tiling::placed_tile& t = s.w.near[i];
        slice_ray centre = cross(lines_seen(s, t.frame), math::ads_origin, s.v.mode);
        auto [x, y] = s.screen.xy(centre);
        if (screen_size(s.screen, centre, tile_radius) < 20 || !s.screen.visible(x, y, 0)) continue;
        draw_label(s, x, y, body_time(s, t.frame), 0xFF4040);
    }
}

}  // namespace ads
