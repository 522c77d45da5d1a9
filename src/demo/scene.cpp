// The demonstration scene: integer geometry, a sine table built at compile
// time (constexpr arithmetic is exact IEEE, so the table is the same
// everywhere).
#include "demo/scene.h"

#include <algorithm>
#include <array>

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
    int px(std::int64_t x) const { return cx + static_cast<int>((x * radius) >> 16); }
    int py(std::int64_t y) const { return cy - static_cast<int>((y * radius) >> 16); }
};

void fill_disc(const render::image_view& t, int cx, int cy, int r, std::uint32_t color)
{
    int y0 = std::max(cy - r, 0), y1 = std::min(cy + r, t.height - 1);
    for (int y = y0; y <= y1; ++y) {
        std::int64_t dy = y - cy;
        std::uint32_t* row = t.row(y);
        for (int x = std::max(cx - r, 0); x <= std::min(cx + r, t.width - 1); ++x) {
            std::int64_t dx = x - cx;
            if (dx * dx + dy * dy <= static_cast<std::int64_t>(r) * r)
                row[x] = color;
        }
    }
}

// Triangle by edge functions with a top-left-inclusive test on pixel centres.
void fill_triangle(const render::image_view& t, const int (&x)[3], const int (&y)[3], std::uint32_t color)
{
    auto edge = [](int ax, int ay, int bx, int by, int px, int py) {
        return static_cast<std::int64_t>(bx - ax) * (py - ay) - static_cast<std::int64_t>(by - ay) * (px - ax);
    };
    std::int64_t area = edge(x[0], y[0], x[1], y[1], x[2], y[2]);
    if (area == 0)
        return;
    int x0 = std::max(std::min({x[0], x[1], x[2]}), 0), x1 = std::min(std::max({x[0], x[1], x[2]}), t.width - 1);
    int y0 = std::max(std::min({y[0], y[1], y[2]}), 0), y1 = std::min(std::max({y[0], y[1], y[2]}), t.height - 1);
    for (int py = y0; py <= y1; ++py)
        for (int px = x0; px <= x1; ++px) {
            std::int64_t w0 = edge(x[1], y[1], x[2], y[2], px, py);
            std::int64_t w1 = edge(x[2], y[2], x[0], y[0], px, py);
            std::int64_t w2 = edge(x[0], y[0], x[1], y[1], px, py);
            bool inside = area > 0 ? (w0 >= 0 && w1 >= 0 && w2 >= 0) : (w0 <= 0 && w1 <= 0 && w2 <= 0);
            if (inside)
                t.row(py)[px] = color;
        }
}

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

    // Seven bodies on one rotating ring (the heptagons of the {7,3} map to
    // come), each also spinning a small moon.
    static constexpr std::uint32_t colors[7] = {0xff5050, 0xffb040, 0xf0f040, 0x50e060,
                                                0x40c0ff, 0x8070ff, 0xff60d0};
    for (int i = 0; i < 7; ++i) {
        std::int64_t a = s.tick * 3 + i * turn / 7;
        std::int64_t rx = cos_of(a) * 5 / 8, ry = sin_of(a) * 5 / 8;
        int body = std::max(v.radius / 10, 1);
        fill_disc(t, v.px(rx), v.py(ry), body, colors[i]);
        std::int64_t m = -s.tick * 11 + i * 97;
        fill_disc(t, v.px(rx + cos_of(m) / 6), v.py(ry + sin_of(m) / 6), std::max(body / 3, 1), 0xe0e0e0);
    }

    // The ship: a triangle pointing along its heading.
    int x[3], y[3];
    constexpr int corner[3] = {0, turn * 3 / 8, turn * 5 / 8};
    constexpr int length[3] = {8, 5, 5};  // in 1/64 of the radius
    for (int k = 0; k < 3; ++k) {
        std::int64_t a = s.ship_heading + corner[k];
        x[k] = v.px(s.ship_x + cos_of(a) * length[k] / 64);
        y[k] = v.py(s.ship_y + sin_of(a) * length[k] / 64);
    }
    fill_triangle(t, x, y, 0xffffff);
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
