// Rocks and missiles: each body's outline where its vertices' worldlines meet the observer's
// slice or cone, shown only while the body's own clock there is inside its life.
#include <cmath>
#include <numbers>

#include "ads/draw_scene.h"

namespace ads {
namespace {

constexpr double pi = std::numbers::pi;
constexpr int rock_vertices = 12;

math::vec4 at_distance(double r, double angle)
{
    return {{std::sinh(r) * std::cos(angle), std::sinh(r) * std::sin(angle), 0, std::cosh(r)}};
}

// Body outlines in the body's own frame (points of S).
std::vector<math::vec4> shape(int n, double radius, bool rock)
{
    std::vector<math::vec4> out;
    for (int k = 0; k < n; ++k) {
        double bump = rock ? 1 - 0.15 * (k % 2) : (k == 0 ? 1.5 : 0.8);
        out.push_back(at_distance(radius * bump, 2 * pi * k / n));
    }
    return out;
}

std::uint32_t rock_colour(content c)
{
    static constexpr std::uint32_t by_content[] = {0x703800, 0xC0A080, 0xC04000, 0x408000, 0x8040A0, 0xC08010};
    return by_content[static_cast<int>(c)];
}

struct look {
    const std::vector<math::vec4>* outline;
    double radius;
    std::uint32_t fill, edge;
};

// Draws one body if its centre is on screen and its clock is inside its life there.
void draw_body(scene& s, const object& o, const math::shift_matrix& f, const look& k)
{
    body_lines lines = lines_seen(s, f);
    slice_ray centre = cross(lines, math::ads_origin, s.v.mode);
    auto [x, y] = s.screen.xy(centre);
    if (!s.screen.visible(x, y, screen_reach(s.screen, centre, k.radius))) return;
    bool timed = o.life_end != forever || o.what == kind::missile;
    double now = timed || s.v.proper_times ? body_time(s, f) : 0;
    if (now >= o.life_end || (o.what == kind::missile && now < 0)) return;
    s.points.clear();
    for (const math::vec4& q : *k.outline) s.points.push_back(s.screen.at(cross(lines, q, s.v.mode)));
    s.p.fill_polygon(s.points, {k.edge, 255});
    inset(s.points, x, y);
    s.p.fill_polygon(s.points, {k.fill, 255});
    ++s.drawn.objects;
    if (s.v.proper_times) draw_label(s, x, y, now, 0xFFFFFF);
}

}  // namespace

void draw_objects(scene& s)
{
    const world& w = s.w;
    std::vector<math::vec4> rock = shape(rock_vertices, w.r.rock_radius(), true);
    std::vector<math::vec4> missile = shape(3, 0.03 * w.r.scale, false);
    for (const world::near_rock& n : w.rocks_near) {
        const object& o = w.objects[n.index];
        draw_body(s, o, n.frame, {&rock, w.r.rock_radius(), rock_colour(o.holds), 0x000000});
    }
    // Every missile, not only those in flight: a cone view or a camera moved in time sees
    // missiles that have ended (or not started) for the ship's present.
    for (const object& o : w.objects) {
        if (o.what != kind::missile) continue;
        if (const math::shift_matrix* tile = near_frame(w, o.where.tile))
            draw_body(s, o, *tile * o.where.at, {&missile, 0.05 * w.r.scale, 0xFF0000, 0xFF4040});
    }
}

}  // namespace ads
