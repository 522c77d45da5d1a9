// The present-slice views (Poincare and Klein disks) and the HUD.
#include "ads/view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "ads/generate.h"
#include "math/crossing.h"
#include "render/font.h"

namespace ads {
namespace {

constexpr double pi = std::numbers::pi;
constexpr int edge_steps = 4;     // each heptagon edge drawn through 4 segments (curved in Poincare)
constexpr int rock_vertices = 12;

struct screen {
    double cx, cy, radius;
    projection model;
    render::point at(const math::vec4& y) const
    {
        auto [u, v] = disk_point(y, model);
        return render::pt(cx + radius * u, cy - radius * v);
    }
};

math::vec4 from_klein(double a, double b)
{
    double n = 1 / std::sqrt(std::fmax(1e-300, 1 - a * a - b * b));
    return {{a * n, b * n, 0, n}};
}

math::vec4 at_distance(double r, double angle)
{
    return {{std::sinh(r) * std::cos(angle), std::sinh(r) * std::sin(angle), 0, std::cosh(r)}};
}

// The tile outline in its own frame: corners and points along the straight (Klein) edges, as
// the frames (commuting with M^t) that take O to them.
const std::vector<math::shift_matrix>& outline_frames()
{
    static const std::vector<math::shift_matrix> points = [] {
        std::vector<math::shift_matrix> out;
        const auto& c = tile_corners();
        for (std::size_t i = 0; i < c.size(); ++i) {
            const math::vec4 &a = c[i], &b = c[(i + 1) % c.size()];
            for (int k = 0; k < edge_steps; ++k) {
                double f = static_cast<double>(k) / edge_steps;
                math::vec4 y = from_klein((1 - f) * a[0] / a[3] + f * b[0] / b[3], (1 - f) * a[1] / a[3] + f * b[1] / b[3]);
                out.push_back(math::lift(math::left_translation(y)));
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

std::uint32_t rock_colour(content c)
{
    static constexpr std::uint32_t by_content[] = {0x703800, 0xC0A080, 0xC04000, 0x408000, 0x8040A0, 0xC08010};
    return by_content[std::min(static_cast<int>(c), 5)];
}

// Where the body point y of an object with frame `a` (ship-relative) crosses the ship's slice,
// and the object's own proper time there (relative to `a`).
math::crossing body_point(const math::shift_matrix& a, const math::vec4& y)
{
    return math::present_crossing(a * math::lift(math::left_translation(y)));
}

void draw_tiles(render::painter& p, const world& w, const view_options& v, const screen& sc,
                const math::shift_matrix& ship_inverse)
{
    std::vector<render::point> poly;
    std::size_t count = tiles_to_draw(w, v);
    for (std::size_t i = 0; i < count; ++i) {
        const tiling::placed_tile& t = w.near[i];
        math::shift_matrix rel = ship_inverse * t.frame;
        poly.clear();
        for (const math::shift_matrix& y : outline_frames()) poly.push_back(sc.at(math::present_crossing(rel * y).event.y));
        land_colours c = colours_of(tile_at(w, t.tile).where);
        p.fill_polygon(poly, {c.fill, 255});
        p.polyline(poly, render::fixed::from_double(1), {c.outline, 255}, true);
    }
}

// An object's outline: the frames taking O to its vertices in its body (they commute with M^t,
// so each vertex's worldline is the body's frame times this one, times M^s O).
std::vector<math::shift_matrix> shape(int n, double radius, bool rock)
{
    std::vector<math::shift_matrix> out;
    for (int k = 0; k < n; ++k) {
        double bump = rock ? 1 - 0.15 * (k % 2) : (k == 0 ? 1.5 : 0.8);
        out.push_back(math::lift(math::left_translation(at_distance(radius * bump, 2 * pi * k / n))));
    }
    return out;
}

void draw_object(render::painter& p, const screen& sc, const object& o, const math::shift_matrix& a,
                 const std::vector<math::shift_matrix>& outline, std::vector<render::point>& poly)
{
    double now = math::present_crossing(a).t.value();
    if (now >= o.life_end || (o.what == kind::missile && now < 0)) return;
    bool rock = o.what == kind::rock;
    poly.clear();
    for (const math::shift_matrix& v : outline) poly.push_back(sc.at(math::present_crossing(a * v).event.y));
    p.fill_polygon(poly, {rock ? rock_colour(o.holds) : 0xFF0000u, 255});
    p.polyline(poly, render::fixed::from_double(1), {rock ? 0x000000u : 0xFF4040u, 255}, true);
}

// Rocks and missiles, each by the crossings of its vertices' worldlines with the ship's slice.
void draw_objects(render::painter& p, const world& w, const screen& sc, const math::shift_matrix& ship_inverse)
{
    std::vector<render::point> poly;
    std::vector<math::shift_matrix> rock = shape(rock_vertices, w.r.rock_radius(), true);
    std::vector<math::shift_matrix> missile = shape(3, 0.03 * w.r.scale, false);
    for (const world::near_body& n : w.bodies_near)
        draw_object(p, sc, w.objects[n.index], ship_inverse * n.frame, rock, poly);
    for (std::int32_t k : w.flying) {
        const object& o = w.objects[k];
        if (const math::shift_matrix* tile = near_frame(w, o.where.tile))
            draw_object(p, sc, o, ship_inverse * *tile * o.where.at, missile, poly);
    }
}

void draw_ship(render::painter& p, const world& w, const screen& sc)
{
    if (w.game_over) return;
    double r = w.r.ship_radius();
    std::vector<render::point> hull{sc.at(at_distance(r, w.heading)), sc.at(at_distance(r * 0.8, w.heading + 2.5)),
                                    sc.at(at_distance(r * 0.3, w.heading + pi)),
                                    sc.at(at_distance(r * 0.8, w.heading - 2.5))};
    bool blink = w.ship_pt < w.invincible_until && std::fmod(w.ship_pt * 8, 2.0) < 1;
    p.fill_polygon(hull, {blink ? 0x40C0C0u : 0xE0E0FFu, 255});
}

void draw_bar(render::painter& p, int x, int y, int length, int height, double value, double max, std::uint32_t rgb)
{
    p.fill_rect(x, y, length, height, {0x202020, 255});
    double f = max > 0 ? std::clamp(value / max, 0.0, 1.0) : 0;
    p.fill_rect(x, y, static_cast<int>(std::lround(f * length)), height, {rgb, 255});
}

void draw_hud(render::painter& p, const world& w)
{
    const render::image_view& t = p.target();
    int unit = std::max(1, t.height / 240);
    int x = 4 * unit, y = 4 * unit, length = std::max(40, t.width / 6), bar = 4 * unit, gap = 7 * unit;
    struct row {
        double value, max;
        std::uint32_t rgb;
    } rows[] = {{w.hp, w.r.max_hp, 0x40C0C0}, {w.ammo, w.r.max_ammo, 0xFF0000},
                {w.fuel, w.r.max_fuel, 0x00FF00}, {w.oxygen, w.r.max_oxygen, 0x0000FF}};
    for (const row& r : rows) draw_bar(p, x, y, length, bar, r.value, r.max, r.rgb), y += gap;
    char text[96];
    std::snprintf(text, sizeof text, "Pt %g  Ps %g  U %g", w.treasure[0], w.treasure[1], w.treasure[2]);
    render::draw_text(p, render::builtin_font(), x, y, text, {0xFFD500, 255}, unit);
    if (w.game_over) {
        auto [tw, th] = render::text_extent(render::builtin_font(), w.reason, unit);
        render::draw_text(p, render::builtin_font(), (t.width - tw) / 2, t.height / 2 - 3 * th, w.reason,
                          {0xFFFFFF, 255}, unit);
    }
}

}  // namespace

math::vec4 tile_point_on_slice(const math::shift_matrix& ship_inverse, const math::shift_matrix& tile,
                               const math::vec4& y)
{
    return body_point(ship_inverse * tile, y).event.y;
}

std::pair<double, double> disk_point(const math::vec4& y, projection model)
{
    double d = model == projection::klein ? y[3] : y[3] + 1;
    return {y[0] / d, y[1] / d};
}

const std::vector<math::vec4>& tile_corners()
{
    static const std::vector<math::vec4> corners = [] {
        // {7,3} circumradius in H^2, cosh R = cot(pi/7) cot(pi/3); half of it in S.
        double r = std::acosh(1 / std::tan(pi / 7) / std::tan(pi / 3)) / 2;
        std::vector<math::vec4> c;
        for (int i = 0; i < 7; ++i) c.push_back(at_distance(r, 2 * pi * (i + 0.5) / 7));
        return c;
    }();
    return corners;
}

std::size_t tiles_to_draw(const world& w, const view_options& v)
{
    std::size_t budget = static_cast<std::size_t>(std::max<std::int64_t>(0, v.draw_per_frame));
    std::size_t limit = budget + static_cast<std::size_t>(std::max<std::int64_t>(0, v.draw_per_frame_equal));
    std::size_t n = std::min(budget, w.near.size());
    while (n > 0 && n < w.near.size() && n < limit && w.near[n].steps == w.near[n - 1].steps) ++n;
    return n;
}

void draw_world(render::painter& p, const world& w, const view_options& v)
{
    const render::image_view& t = p.target();
    p.clear(0x000000);
    screen sc{t.width / 2.0, t.height / 2.0, 0.95 * std::min(t.width, t.height) / 2.0, v.model};
    math::shift_matrix ship_inverse = math::inverse(w.ship.at);
    draw_tiles(p, w, v, sc, ship_inverse);
    p.stroke_circle(render::pt(sc.cx, sc.cy), render::fixed::from_double(sc.radius), render::fixed::from_double(1.5),
                    {0x606060, 255});
    draw_objects(p, w, sc, ship_inverse);
    draw_ship(p, w, sc);
    draw_hud(p, w);
}

}  // namespace ads
