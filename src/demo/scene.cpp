// The demonstration scene: integer positions (a sine table built at compile
// time; constexpr arithmetic is exact IEEE, so it is the same everywhere),
// drawn anti-aliased with the renderer's painter.
#include "demo/scene.h"

#include "render/font.h"
#include "render/painter.h"

#include <algorithm>
#include <array>
#include <string>

namespace demo {
namespace {

constexpr int turn = 1024;  // angle units per full turn
constexpr std::int32_t one = 65536;

// sin(2 pi i / turn) * 65536, by the Taylor series after reduction to [-pi, pi].
constexpr std::array<std::int32_t, turn> make_sine()
{
    std::array<std::int32_t, turn> table{};
    constexpr double pi = 3.14159265358979323846;
    for (int i = 0; i < turn; ++i) {
        double x = 2 * pi * i / turn;
        if (x > pi)
            x -= 2 * pi;
        double term = x, sum = x;
        for (int k = 1; k < 20; ++k) {
            term *= -x * x / ((2 * k) * (2 * k + 1));
            sum += term;
        }
        double scaled = sum * one;
        table[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(scaled < 0 ? scaled - 0.5 : scaled + 0.5);
    }
    return table;
}
constexpr std::array<std::int32_t, turn> sine = make_sine();

std::int32_t sin_of(std::int64_t a) { return sine[static_cast<std::size_t>(a & (turn - 1))]; }
std::int32_t cos_of(std::int64_t a) { return sin_of(a + turn / 4); }

std::uint32_t mix(std::uint32_t h)
{
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

// Maps scene coordinates (16.16, disc radius one) to pixels.
struct viewport {
    int cx, cy, radius;
    // The same in 26.6 sub-pixel units, to the centre of pixel (cx, cy).
    render::point at(std::int64_t x, std::int64_t y) const
    {
        return {render::fixed::from_raw(cx * 64 + 32 + ((x * radius) >> 10)),
                render::fixed::from_raw(cy * 64 + 32 - ((y * radius) >> 10))};
    }
};

void draw_background(const state& s, const render::image_view& t, const viewport& v)
{
    std::int64_t r2 = static_cast<std::int64_t>(v.radius) * v.radius;
    for (int y = 0; y < t.height; ++y) {
        std::uint32_t* row = t.row(y);
        for (int x = 0; x < t.width; ++x) {
            std::int64_t dx = x - v.cx, dy = y - v.cy;
            std::int64_t d2 = dx * dx + dy * dy;
            std::uint32_t c;
            if (d2 <= r2) {  // inside the disc: deep blue, brighter to the rim
                auto shade = static_cast<std::uint32_t>(24 + 72 * d2 / std::max<std::int64_t>(r2, 1));
                c = shade / 3 << 16 | shade / 2 << 8 | shade;
            } else {
                c = 0x080808;
            }
            std::uint32_t h = mix(static_cast<std::uint32_t>(x) * 0x9e3779b9u ^ static_cast<std::uint32_t>(y) * 0x85ebca6bu ^ s.seed);
            if ((h & 0x1ff) == 0)  // a star: about one pixel in 512
                c = 0xd0d0ff;
            row[x] = c;
        }
    }
}

}  // namespace

state start(std::uint32_t seed)
{
    state s;
    s.seed = seed;
    s.ship_heading = static_cast<std::int32_t>(mix(seed) % turn);
    return s;
}

void step(state& s, const input::tick_command& cmd)
{
    using input::action;
    constexpr std::int32_t thrust = one / 4096, limit = one * 7 / 8;
    ++s.tick;
    if (cmd.held(action::rotate_left))
        s.ship_heading = (s.ship_heading + 8) & (turn - 1);
    if (cmd.held(action::rotate_right))
        s.ship_heading = (s.ship_heading - 8) & (turn - 1);
    s.ship_vx += (cmd.held(action::thrust_right) - cmd.held(action::thrust_left)) * thrust;
    s.ship_vy += (cmd.held(action::thrust_up) - cmd.held(action::thrust_down)) * thrust;
    s.ship_vx -= s.ship_vx / 64;  // drag, so a released key lets the ship coast to rest
    s.ship_vy -= s.ship_vy / 64;
    s.ship_x = std::clamp(s.ship_x + s.ship_vx, -limit, limit);
    s.ship_y = std::clamp(s.ship_y + s.ship_vy, -limit, limit);
    if (s.ship_x == limit || s.ship_x == -limit)
        s.ship_vx = -s.ship_vx / 2;
    if (s.ship_y == limit || s.ship_y == -limit)
        s.ship_vy = -s.ship_vy / 2;
}

void draw(const state& s, const render::image_view& t)
{
    if (t.width <= 0 || t.height <= 0)
        return;
    viewport v{t.width / 2, t.height / 2, std::max(std::min(t.width, t.height) / 2 - 1, 1)};
    draw_background(s, t, v);
    render::painter paint(t);
    const render::fixed one_px = render::fixed::from_int(1);
    paint.stroke_circle(v.at(0, 0), render::fixed::from_int(v.radius), one_px + one_px, {0x7090d0, 255});

    // Seven bodies on one rotating ring (the heptagons of the {7,3} map to
    // come), joined by a heptagon, each spinning a small moon.
    static constexpr std::uint32_t colors[7] = {0xff5050, 0xffb040, 0xf0f040, 0x50e060,
                                                0x40c0ff, 0x8070ff, 0xff60d0};
    render::point ring[7];
    for (int i = 0; i < 7; ++i) {
        std::int64_t a = s.tick * 3 + i * turn / 7;
        ring[i] = v.at(cos_of(a) * 5 / 8, sin_of(a) * 5 / 8);
    }
    paint.polyline(ring, one_px + render::fixed::from_raw(32), {0x4060b0, 200}, true);
    render::fixed body = render::fixed::from_raw(std::max<std::int64_t>(v.radius * 64 / 10, 64));
    for (int i = 0; i < 7; ++i) {
        std::int64_t a = s.tick * 3 + i * turn / 7, m = -s.tick * 11 + i * 97;
        paint.fill_circle(ring[i], body, {colors[i], 255});
        render::point moon = v.at(cos_of(a) * 5 / 8 + cos_of(m) / 6, sin_of(a) * 5 / 8 + sin_of(m) / 6);
        paint.fill_circle(moon, render::fixed::from_raw(std::max(body.raw / 3, 40)), {0xe0e0e0, 255});
    }

    // The ship: a triangle pointing along its heading.
    constexpr int corner[3] = {0, turn * 3 / 8, turn * 5 / 8};
    constexpr int length[3] = {8, 5, 5};  // in 1/64 of the radius
    render::point ship[3];
    for (int k = 0; k < 3; ++k) {
        std::int64_t a = s.ship_heading + corner[k];
        ship[k] = v.at(s.ship_x + cos_of(a) * length[k] / 64, s.ship_y + sin_of(a) * length[k] / 64);
    }
    paint.fill_polygon(ship, {0xffffff, 255});

    // Captions where there is room for the 10x20 console font (not in a
    // terminal, whose pixels are cells).
    const render::font& f = render::builtin_font();
    if (t.width >= 40 * f.width() && t.height >= 12 * f.height()) {
        std::string title = "Relative Hell - demonstration, seed " + std::to_string(s.seed) + ", tick " +
                            std::to_string(s.tick);
        render::draw_text(paint, f, f.width(), f.height() / 2, title, {0xc0c8e0, 255});
        render::draw_text(paint, f, f.width(), t.height - 3 * f.height() / 2, "arrows thrust  z/x turn  q quits",
                          {0x8090b0, 255});
    }
}

std::uint32_t frame_hash(const render::image_view& frame)
{
    std::uint32_t h = 2166136261u;
    for (int y = 0; y < frame.height; ++y) {
        const std::uint32_t* row = frame.row(y);
        for (int x = 0; x < frame.width; ++x) {
            std::uint32_t c = row[x] & 0xffffff;
            for (int b = 0; b < 3; ++b) {
                h = (h ^ (c & 0xff)) * 16777619u;
                c >>= 8;
            }
        }
    }
    return h;
}

}  // namespace demo
