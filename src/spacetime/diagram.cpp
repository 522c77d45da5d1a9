// The shared parts of the spacetime pictures (see diagram.h).
#include "spacetime/diagram.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "render/font.h"

namespace spacetime {

namespace {

constexpr double pi = std::numbers::pi;

}  // namespace

options options::from(const shell::settings& s)
{
    options o;
    if (s.find("view.spacetime_copies")) o.copies = static_cast<int>(s.integer("view.spacetime_copies"));
    if (s.find("view.spacetime_step")) o.step = s.real("view.spacetime_step");
    return o;
}

camera make_camera(eye which, int w, int h)
{
    double side = std::min(w, h);
    if (which == eye::ship) {
        // Events close to the ship's present are seen far outside the light circle (at infinity
        // for t = 0); the near plane keeps the picture to directions within about 8 times the
        // circle's radius.
        camera c;
        c.focal = 0.45 * side, c.cx = w / 2.0, c.cy = h / 2.0;
        c.near = 0.05;
        return c;
    }
    double elevation = 0.4, distance = 7.5;
    vec3 at{0, -distance * std::cos(elevation), distance * std::sin(elevation)};
    return camera::looking_at(at, {0, 0, 0.2}, {0, 0, 1}, 1.1 * side, w / 2.0, h / 2.0);
}

void draw_light_cone(scene& s)
{
    // The reference's two rings: the events at proper time 0.1 from the viewer in the
    // directions of rapidity 3, future and past, just inside the cone (radius / |t| = tanh 3).
    constexpr double rapidity = 3, proper_time = 0.1;
    const double r = proper_time * std::sinh(rapidity), height = proper_time * std::cosh(rapidity);
    std::vector<vec3> ring;
    for (double sign : {-1.0, 1.0}) {
        ring.clear();
        for (int k = 0; k < 72; ++k) {
            double a = 2 * pi * k / 72;
            ring.push_back({r * std::cos(a), r * std::sin(a), sign * height});
        }
        s.polyline(ring, {sign > 0 ? 0xFFC040u : 0x40A0FFu, 170}, width_at(2, height), true);
    }
    for (int k = 0; k < 8; ++k) {
        double a = 2 * pi * k / 8;
        for (double sign : {-1.0, 1.0}) {
            vec3 line[] = {{0, 0, 0}, {3 * std::cos(a), 3 * std::sin(a), 3 * sign}};
            s.polyline(line, {sign > 0 ? 0xFFC040u : 0x40A0FFu, 90}, 1);
        }
    }
}

math::tangent boost_to(const math::tangent& u, const math::tangent& v)
{
    double p2 = u.x * u.x + u.y * u.y, ps = u.x * v.x + u.y * v.y;
    double k = p2 > 0 ? (u.t - 1) / p2 * ps : 0;
    return {v.x + u.x * v.t + k * u.x, v.y + u.y * v.t + k * u.y, u.t * v.t + ps};
}

void draw_velocity_grid(scene& s, const math::tangent& u, double at, render::colour c)
{
    std::vector<vec3> line;
    auto velocity = [&](double rapidity, double angle) {
        math::tangent v{std::sinh(rapidity) * std::cos(angle), std::sinh(rapidity) * std::sin(angle),
                        std::cosh(rapidity)};
        math::tangent b = boost_to(u, v);
        return vec3{at * b.x, at * b.y, at * b.t};
    };
    for (int ring = 1; ring <= 5; ++ring) {
        line.clear();
        for (int k = 0; k < 48; ++k) line.push_back(velocity(0.5 * ring, 2 * pi * k / 48));
        s.polyline(line, c, 1, true);
    }
    for (int spoke = 0; spoke < 12; ++spoke) {
        line.clear();
        for (int k = 0; k <= 10; ++k) line.push_back(velocity(0.25 * k, 2 * pi * spoke / 12));
        s.polyline(line, c, 1);
    }
    s.dot(velocity(0, 0), 3, {c.rgb, 255});
}

void draw_eye_overlay(render::painter& p, const camera& c)
{
    p.stroke_circle(render::pt(c.cx, c.cy), render::fixed::from_double(c.focal), render::fixed::from_double(1.5),
                    {0xFFFFFF, 200});
    p.fill_circle(render::pt(c.cx, c.cy), render::fixed::from_double(2.5), {0xFFFFFF, 255});
}

void draw_caption(render::painter& p, const char* text)
{
    const render::image_view& t = p.target();
    int unit = std::max(1, t.height / 480);
    auto [tw, th] = render::text_extent(render::builtin_font(), text, unit);
    render::draw_text(p, render::builtin_font(), std::max(2, (t.width - tw) / 2), t.height - th - 4 * unit, text,
                      {0xC0C0C0, 255}, unit);
}

}  // namespace spacetime
