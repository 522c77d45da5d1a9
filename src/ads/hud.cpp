// The HUD, drawn flat over the view at the top left (see hud.h).
#include "ads/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>

#include "render/font.h"

namespace ads {
namespace {

constexpr double tau = 2 * std::numbers::pi;
constexpr int most_ticks = 76;
constexpr double message_time = 2.0;  // proper time a crash message stays up

struct bar_row {
    const char* name;
    double value, max, unit, tank;
    std::uint32_t rgb;
};

std::uint32_t dimmed(std::uint32_t rgb)
{
    return ((rgb >> 2) & 0x3F3F3F) + 0x101010;
}

// The translucent black frame one pixel round the bar's box: the box itself is then filled
// opaque, so only its ring is blended (each ring pixel once, as the whole rectangle was).
void shade_around(render::painter& p, int x, int y, int len, int h)
{
    constexpr render::colour shade{0x000000, 160};
    if (len <= 0 || h <= 0) return p.fill_rect(x - 1, y - 1, len + 2, h + 2, shade);
    p.fill_rect(x - 1, y - 1, len + 2, 1, shade);
    p.fill_rect(x - 1, y + h, len + 2, 1, shade);
    p.fill_rect(x - 1, y, 1, h, shade);
    p.fill_rect(x + len, y, 1, h, shade);
}

// A bar of length `len` and height `h` at (x, y): dim background, bright fill for value / max.
void draw_bar(render::painter& p, int x, int y, int len, int h, const bar_row& r)
{
    shade_around(p, x, y, len, h);
    p.fill_rect(x, y, len, h, {dimmed(r.rgb), 255});
    double f = r.max > 0 ? std::clamp(r.value / r.max, 0.0, 1.0) : 0;
    p.fill_rect(x, y, static_cast<int>(std::lround(f * len)), h, {r.rgb, 255});
    if (!(r.max > 0)) return;
    int tick_w = std::max(1, h / 6);
    auto ticks = [&](double step, bool from_full, int top, int height) {
        if (!(step > 0) || r.max / step > most_ticks) return;
        for (double at = step; at < r.max - 1e-9; at += step) {
            double frac = (from_full ? r.max - at : at) / r.max;
            p.fill_rect(x + static_cast<int>(std::lround(frac * len)) - tick_w / 2, top, tick_w, height, {0x000000, 255});
        }
    };
    ticks(r.unit, false, y, h / 2);
    ticks(r.tank, true, y + h - h / 3, h / 3);
}

void centred(render::painter& p, int y, const std::string& text, std::uint32_t rgb, int scale)
{
    auto [tw, th] = render::text_extent(render::builtin_font(), text, scale);
    (void)th;
    int x = std::max(0, (p.target().width - tw) / 2);
    render::draw_text(p, render::builtin_font(), x, y, text, {rgb, 255}, scale);
}

// The latest crash, while it is recent in the ship's proper time.
std::string crash_message(const world& w)
{
    for (auto e = w.events.rbegin(); e != w.events.rend(); ++e) {
        if (e->what != event::type::ship_crash) continue;
        if (w.ship_pt - e->time_a > message_time) break;
        return "crashed! hull " + std::to_string(static_cast<int>(std::lround(w.hp)));
    }
    return {};
}

}  // namespace

int hud_scale(const render::image_view& t)
{
    return std::max(1, std::min(t.height / 360, t.width / 640));
}

std::string view_name(const view_options& v, const std::string& seer, bool brief)
{
    std::string name = v.model == projection::klein ? "Klein" : "Poincare";
    if (brief) {
        name += v.mode == view_mode::present ? "" : v.mode == view_mode::past_cone ? ", past" : ", future";
        return seer.empty() ? name : name + ": " + seer;
    }
    std::string who = seer.empty() ? "the ship" : seer;
    switch (v.mode) {
    case view_mode::present: return name + (seer.empty() ? ", present" : ", present slice of " + who);
    case view_mode::past_cone: return name + ", past light cone: what " + who + " sees";
    case view_mode::future_cone: break;
    }
    return name + ", future light cone" + (seer.empty() ? "" : " of " + who);
}

void draw_hud(render::painter& p, const world& w, const view_options& v, const std::string& status,
              const std::string& seer)
{
    const render::image_view& t = p.target();
    const render::font& f = render::builtin_font();
    int s = hud_scale(t);
    int line = f.height() * s, margin = std::max(2, line / 4);
    bool labels = t.height >= 360;  // room for a name beside each bar
    int label_w = labels ? 5 * f.width() * s : 0;
    int len = std::max(48, std::min(t.width / 5, 160 * s)), h = std::max(5, line / 2);
    int x = margin, y = margin;
    const bar_row rows[] = {{"HULL", w.hp, w.r.max_hp, 1, v.tank[0], 0x40C0C0},
                            {"AMMO", w.ammo, w.r.max_ammo, 1, v.tank[1], 0xFF0000},
                            {"FUEL", w.fuel, w.r.max_fuel, tau, v.tank[2], 0x00FF00},
                            {"O2", w.oxygen, w.r.max_oxygen, tau, v.tank[3], 0x4060FF}};
    for (const bar_row& r : rows) {
        if (labels) render::draw_text(p, f, x, y + (h - line) / 2, r.name, {r.rgb, 255}, s);
        draw_bar(p, x + label_w, y, len, h, r);
        y += labels ? line : h + std::max(3, h / 2);
    }
    char text[96];
    int tx = x;
    for (auto [value, rgb, name] : {std::tuple{w.treasure[0], 0xFFD500u, "Pt"}, {w.treasure[1], 0x00FFD5u, "Ps"},
                                    {w.treasure[2], 0xD500FFu, "U"}}) {
        std::snprintf(text, sizeof text, "%s %.0f ", name, value);
        tx += render::draw_text(p, f, tx, y, text, {rgb, 255}, s);
    }
    int top_end = y + line;  // below the bars and the treasures
    int my = t.height / 2 - 3 * line;
    if (w.game_over) {
        centred(p, my, w.reason, 0xFFFFFF, s);
        my += line;
    } else if (std::string m = crash_message(w); !m.empty()) {
        centred(p, my, m, 0xFF8040, s);
        my += line;
    }
    // The view's name at the bottom left, the status centred on the line above it while that
    // line stays clear of the treasures (on a low view, e.g. above a caption, it follows the name).
    int name_y = t.height - line - margin, status_y = name_y - line;
    bool status_line = !status.empty() && status_y >= top_end;
    if (status_line) centred(p, status_y, status, 0xFFFFFF, s);
    std::string tail = status.empty() || status_line ? "" : "  " + status;
    std::string name = view_name(v, seer, false) + tail;
    if (render::text_extent(f, name, s).first > t.width - 2 * margin)  // small screens: the short name
        name = view_name(v, seer, true) + tail;
    render::draw_text(p, f, margin, name_y, name, {0xA0A0A0, 255}, s);
}

}  // namespace ads
