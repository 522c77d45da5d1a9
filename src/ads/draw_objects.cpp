// Rocks, turrets, resources, missiles and particles: each body's outline where its vertices'
// worldlines meet the observer's slice or cone, shown only while the body's own clock there is
// inside its life.
#include <array>
#include <cmath>
#include <memory>
#include <numbers>

#include "ads/draw_scene.h"
#include "ads/shapes.h"

namespace ads {

// Whether a clock that reads `wrapped` modulo 2 pi can read a time in [start, end): the
// present crossing of a worldline comes once per turn of M^s, so the body's exact time there
// (body_time, a crossing in the cover: thousands of instructions) is wrapped_time plus a
// whole number of turns. A life shorter than a turn (a missile's, a particle's) is so ruled out
// for most bodies by the wrapped time alone, with a margin far above the rounding of either.
bool may_read(double wrapped, double start, double end)
{
    constexpr double turn = 2 * std::numbers::pi, margin = 1e-6;
    if (!(end - start < turn - 2 * margin)) return true;  // a long or endless life, or NaN
    double d = wrapped - (start - margin);
    d -= turn * std::floor(d / turn);  // in [0, turn)
    return !(d > end - start + 2 * margin);
}

namespace {

constexpr double pi = std::numbers::pi;

math::vec4 at_distance(double r, double angle)
{
    return {{std::sinh(r) * std::cos(angle), std::sinh(r) * std::sin(angle), 0, std::cosh(r)}};
}

// n points at radius r f(k) and angle 2 pi k / n + turn.
template <class Radius>
std::vector<math::vec4> ring(int n, double r, double turn, Radius f)
{
    std::vector<math::vec4> out;
    for (int k = 0; k < n; ++k) out.push_back(at_distance(r * f(k), 2 * pi * k / n + turn));
    return out;
}

}  // namespace

// The body shapes in their own frames (points of S), scaled by game.creature_scale (draw_scene.h).
struct body_shapes {
    std::vector<math::vec4> rock, turret, barrel, missile, star, heart, tank, cell, dart, empty, particle;

    explicit body_shapes(const rules& r)
    {
        double s = r.scale;
        rock = rock_outline(r.rock_radius()).points;
        turret = turret_outline(r.turret_radius()).points;
        barrel = {at_distance(0.02 * s, pi / 2), at_distance(0.02 * s, -pi / 2), at_distance(0.2 * s, -0.1),
                  at_distance(0.2 * s, 0.1)};
        missile = ring(3, 0.03 * s, 0, [](int k) { return k == 0 ? 1.5 : 0.8; });
        double p = r.resource_radius();
        star = ring(16, p, 0, [](int k) { return k % 2 ? 0.45 : 1.0; });
        heart = {at_distance(p, -pi / 2), at_distance(p, pi / 6), at_distance(0.6 * p, pi / 3), at_distance(0.3 * p, pi / 2),
                 at_distance(0.6 * p, 2 * pi / 3), at_distance(p, 5 * pi / 6)};
        tank = ring(4, p, pi / 4, [](int) { return 1.0; });
        cell = ring(12, 0.8 * p, 0, [](int) { return 1.0; });
        dart = ring(3, p, pi / 2, [](int k) { return k == 0 ? 1.0 : 0.7; });
        empty = ring(4, 0.4 * p, pi / 4, [](int) { return 1.0; });
        particle = ring(4, 0.014 * s, pi / 4, [](int) { return 1.0; });
    }
};

namespace {

std::uint32_t rock_colour(content c)
{
    switch (c) {
    case content::hull: return 0xC0A080;
    case content::ammo: return 0xC04000;
    case content::fuel: return 0x408000;
    case content::oxygen: return 0x8040A0;
    case content::platinum:
    case content::plasteel:
    case content::uranium: return 0xC08010;
    case content::none: break;
    }
    return 0x703800;
}

// A resource: the reference's colour of what it holds and a shape for each kind.
struct look {
    const std::vector<math::vec4>* outline;
    double radius;
    std::uint32_t fill, edge;
};

look resource_look(const body_shapes& sh, content c, double radius)
{
    switch (c) {
    case content::hull: return {&sh.heart, radius, 0x40C0C0, 0x000000};
    case content::ammo: return {&sh.dart, radius, 0xFF0000, 0x000000};
    case content::fuel: return {&sh.tank, radius, 0x00FF00, 0x000000};
    case content::oxygen: return {&sh.cell, radius, 0x0000FF, 0xFFFFFF};
    case content::platinum: return {&sh.star, radius, 0xFFD500, 0x000000};
    case content::plasteel: return {&sh.star, radius, 0x00FFD5, 0x000000};
    case content::uranium: return {&sh.star, radius, 0xD500FF, 0x000000};
    case content::none: break;
    }
    return {&sh.empty, radius, 0x404040, 0x404040};
}

// The body's proper time where it meets the view, when its life or the labels need it.
struct seen_body {
    body_lines lines;
    double x = 0, y = 0, now = 0;
};

// Whether the body with frame f and life [start, end) is seen (centre near the screen and the
// clock inside its life); fills `b`.
bool seen(scene& s, const math::shift_matrix& f, double start, double end, double radius, seen_body& b)
{
    b.lines = lines_seen(s, f);
    slice_ray centre = cross(b.lines, math::ads_origin, s.v);
    std::tie(b.x, b.y) = s.screen.xy(centre);
    if (!s.screen.visible(b.x, b.y, screen_reach(s.screen, centre, radius))) return false;
    bool timed = start != -forever || end != forever;
    if (timed && s.v.mode == view_mode::present && !may_read(present_time(b.lines, math::ads_origin), start, end))
        return false;
    b.now = timed || s.v.proper_times ? body_time(s, f) : 0;
    return b.now >= start && b.now < end;
}

void outline(scene& s, const seen_body& b, const std::vector<math::vec4>& shape, std::uint32_t fill, std::uint32_t edge)
{
    s.points.clear();
    for (const math::vec4& q : shape) s.points.push_back(s.screen.at(cross(b.lines, q, s.v)));
    s.p.fill_polygon(s.points, {edge, 255});
    inset(s.points, b.x, b.y);
    s.p.fill_polygon(s.points, {fill, 255});
}

void draw_body(scene& s, const object& o, const math::shift_matrix& f, const look& k)
{
    seen_body b;
    if (!seen(s, f, o.life_start, o.life_end, k.radius, b)) return;
    outline(s, b, *k.outline, k.fill, k.edge);
    ++s.drawn.objects;
    if (s.v.proper_times) draw_label(s, b.x, b.y, b.now, 0xFFFFFF);
}

// A turret: its body, and its barrel turned to its last aim (in its own frame).
void draw_turret(scene& s, const body_shapes& sh, const object& o, const math::shift_matrix& f)
{
    seen_body b;
    if (!seen(s, f, o.life_start, o.life_end, s.w.r.turret_radius() + 0.2, b)) return;
    outline(s, b, sh.turret, 0xC0C060, 0x000000);
    seen_body aim = b;
    aim.lines = lines_seen(s, f * math::lift(spin_to(o.aim)));
    outline(s, aim, sh.barrel, 0x808040, 0x000000);
    ++s.drawn.objects;
    if (s.v.proper_times) draw_label(s, b.x, b.y, b.now, 0xFFFFFF);
}

// The shapes of the world's rules, made again only when the sizes they depend on change.
const body_shapes& shapes_of(scene& s)
{
    const rules& r = s.w.r;
    std::array<double, 4> sizes{r.scale, r.rock_radius(), r.turret_radius(), r.resource_radius()};
    if (!s.shapes || s.shapes_for != sizes) {
        s.shapes = std::make_shared<const body_shapes>(r);
        s.shapes_for = sizes;
    }
    return *s.shapes;
}

}  // namespace

void draw_objects(scene& s)
{
    const world& w = s.w;
    const body_shapes& sh = shapes_of(s);
    auto bodies = [&](const world::near_body& n) {
        const object& o = w.objects[n.index];
        switch (o.what) {
        case kind::rock:
            draw_body(s, o, n.frame, {&sh.rock, w.r.rock_radius(), rock_colour(current_content(o, w.treasure)), 0x000000});
            break;
        case kind::turret: draw_turret(s, sh, o, n.frame); break;
        case kind::resource:
            draw_body(s, o, n.frame, resource_look(sh, current_content(o, w.treasure), w.r.resource_radius()));
            break;
        case kind::missile:
        case kind::turret_missile: break;
        }
    };
    for (const world::near_body& n : w.bodies_near) bodies(n);
    for (const world::near_body& n : s.beyond.bodies) bodies(n);
    // Every missile, not only those in flight: a cone view or a camera moved in time sees
    // missiles that have ended (or not started) for the ship's present. One in flight whose home
    // the ship has left behind is drawn from its carried home frame.
    for (std::size_t i = 0; i < w.missiles.size(); ++i) {
        std::int32_t k = w.missiles[i];
        const object& o = w.objects[k];
        const math::shift_matrix* tile = s.beyond.frame_of(w, o.where.tile);
        if (!tile) tile = missile_home_frame(w, k);
        if (!tile) continue;
        bool enemy = o.what == kind::turret_missile;
        draw_body(s, o, s.missile_frames.of(i, *tile, o.where.at),
                  {&sh.missile, 0.05 * w.r.scale, 0xFF0000, enemy ? 0xFF8000u : 0xFF4040u});
    }
    for (const particle& q : w.particles) {
        const math::shift_matrix* tile = s.beyond.frame_of(w, q.where.tile);
        if (!tile) continue;
        seen_body b;
        if (!seen(s, *tile * q.where.at, 0, q.life_end, 0.02, b)) continue;
        s.points.clear();
        for (const math::vec4& v : sh.particle) s.points.push_back(s.screen.at(cross(b.lines, v, s.v)));
        s.p.fill_polygon(s.points, {q.colour, 255});
    }
}

}  // namespace ads
