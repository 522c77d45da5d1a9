// The ship, its ghosts (its recorded past, where it meets the viewed slice), the light cone of
// its present event, and the proper-time labels.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "ads/draw_scene.h"
#include "ads/hud.h"
#include "ads/view_ship.h"
#include "math/crossing.h"
#include "render/font.h"

namespace ads {
namespace {

constexpr double pi = std::numbers::pi;
constexpr int light_rays = 120;

// The ship's hull with frame f (relative to the ship's tile) where it meets the view.
void draw_hull(scene& s, const math::shift_matrix& f, double heading, std::uint32_t rgb)
{
    body_lines lines = lines_seen(s, f);
    s.points.clear();
    for (const math::vec4& q : ship_hull(s.w.r.scale, heading)) s.points.push_back(s.screen.at(cross(lines, q, s.v)));
    s.p.fill_polygon(s.points, {rgb, 255});
}

void draw_ship_at_centre(scene& s)
{
    const world& w = s.w;
    if (w.game_over) return;
    bool blink = w.ship_pt < w.invincible_until && std::fmod(w.ship_pt * 8, 2.0) < 1;
    draw_hull(s, w.ship.at, w.heading, blink ? 0x40C0C0u : 0xE0E0FFu);
    if (s.v.proper_times) draw_label(s, s.screen.cx, s.screen.cy + 0.06 * s.screen.radius, w.ship_pt, 0xE0E0FF);
}

// The ship's clock, as the simulation runs it (M^t when it auto-rotates).
math::shift_matrix clock(const world& w, double t) { return w.r.auto_rotate ? math::time_shift(t) : math::ship_clock(t); }

// Proper time from a record to where the ship's worldline, coasting from it, meets the view
// (timelike, so it meets it once): positive while the record is before the viewed slice or
// cone. A record whose tile is no longer simulated counts as long before.
double time_to_view(const scene& s, const ship_record& r)
{
    const math::shift_matrix* t = near_frame(s.w, r.state.tile);
    return t ? body_time(s, *t * r.state.at) : forever;
}

// The ship's worldline is the recorded states one after the other, coasting in between; the
// view meets it in the last record before it (a binary search on the sign), if the ship had
// reached the view before the next record (or now).
void draw_ghosts(scene& s)
{
    const std::vector<ship_record>& h = s.w.history;
    if (h.empty()) return;
    std::size_t lo = 0, hi = h.size();
    while (hi - lo > 1) {
        std::size_t mid = (lo + hi) / 2;
        (time_to_view(s, h[mid]) >= 0 ? lo : hi) = mid;
    }
    const ship_record& r = h[lo];
    double t = time_to_view(s, r);
    double until = (lo + 1 < h.size() ? h[lo + 1].pt : s.w.ship_pt) - r.pt;
    if (!(t >= 0 && t <= until)) return;
    math::shift_matrix f = *near_frame(s.w, r.state.tile) * r.state.at * clock(s.w, t);
    draw_hull(s, f, heading_after_record(s.w, lo, t), 0x808080);
    if (s.v.proper_times) {
        auto [x, y] = s.screen.xy(cross(lines_seen(s, f), math::ads_origin, s.v));
        draw_label(s, x, y + 0.06 * s.screen.radius, r.pt + t, 0xA0A0A0);
    }
}

// Light rays from the ship's present event in every direction, where they meet the viewed
// present slice: the circle light from the ship has reached (or, for an event in the slice's
// future, the light that will reach it). Filled dark when the event is in the slice's past.
void draw_light_cone(scene& s)
{
    math::shift_matrix ship = s.eye_inverse * s.w.ship.at;
    s.points.clear();
    for (int k = 0; k < light_rays; ++k) {
        math::shift_matrix ray = ship * math::lift(spin_to(2 * pi * k / light_rays));
        auto c = math::light_crossing(ray);
        if (!c) return;  // the slice does not meet the whole cone (a cone view)
        s.points.push_back(s.screen.at({c->event.y[0], c->event.y[1], c->event.y[3]}));
    }
    bool past = math::relation(math::worldline_event(ship, {})) == math::causal::past;
    s.p.fill_polygon(s.points, past ? render::colour{0x200000, 128} : render::colour{0xFFE0E0, 48});
    s.p.polyline(s.points, render::fixed::from_double(1.5), {0xFF2020, 255}, true);
}

// Labels are view.label_scale times twice the HUD's text, at least the font's own size.
int label_scale(const scene& s)
{
    return std::max(1, static_cast<int>(std::lround(2 * s.v.label_scale * hud_scale(s.p.target()))));
}

}  // namespace

int label_height(const scene& s) { return render::builtin_font().height() * label_scale(s); }

void draw_label(scene& s, double x, double y, double value, std::uint32_t rgb)
{
    char text[32];
    double unit = s.v.time_unit > 0 ? s.v.time_unit : 1;
    std::snprintf(text, sizeof text, "%.2f", value / unit);
    int scale = label_scale(s);
    auto [tw, th] = render::text_extent(render::builtin_font(), text, scale);
    render::draw_text(s.p, render::builtin_font(), static_cast<int>(x) - tw / 2, static_cast<int>(y) - th / 2, text,
                      {rgb, 255}, scale);
}

void draw_marks(scene& s, const view_marks& marks)
{
    if (marks.light_cone && s.v.mode == view_mode::present) draw_light_cone(s);
    if (marks.ghosts) draw_ghosts(s);
    if (marks.ship_at_centre) draw_ship_at_centre(s);
}

}  // namespace ads
