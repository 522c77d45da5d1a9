// Drawing the dS game: the present slice (stereographic), the star, bullets, ship and HUD.
#include <cmath>
#include <cstdio>
#include <string>

#include "ds/dual_view.h"
#include "ds/game.h"
#include "ds/view.h"
#include "render/font.h"

namespace ds {

namespace {

constexpr std::uint32_t star_yellow = 0xFFD500, bullet_white = 0xFFFFFF, ship_cyan = 0x40E0FF;

struct screen {
    double cx, cy, r;
    render::point at(const flat& f) const { return render::pt(cx + r * f.x, cy - r * f.y); }
};

void fill(render::painter& p, const screen& s, const std::vector<flat>& poly, render::colour c,
          std::vector<render::point>& scratch)
{
    scratch.clear();
    for (const flat& f : poly) scratch.push_back(s.at(f));
    p.fill_polygon(scratch, c);
}

void draw_hud(render::painter& p, const world& w, const params& prm)
{
    char line[160];
    std::snprintf(line, sizeof line, "hull %.0f/%.0f  oxygen %.1f  fuel %.1f", w.hp, prm.max_hp, w.oxygen, w.fuel);
    const render::font& f = render::builtin_font();
    render::draw_text(p, f, 8, 8, line, {0xE0E0E0, 255});
    std::snprintf(line, sizeof line, "star time %.2f  ship time %.2f", w.score, w.ship_time);
    render::draw_text(p, f, 8, 30, line, {star_yellow, 255});
    if (!w.star_visible) render::draw_text(p, f, 8, 52, "the home star is beyond reach", {0xFF6060, 255});
    if (!w.reason.empty()) {
        std::string text = "game over: " + w.reason;
        render::draw_text(p, f, 8, p.target().height - 28, text, {0xFF6060, 255});
    }
}

}  // namespace

void game::draw(render::painter& p) const
{
    if (added_.shown() == 1) return draw_spacetime(p, world_, params_, added_.opts);
    if (added_.shown() == 2) return draw_dual(p, world_, params_, {added_.klein_ball, ghost_rgba_});
    const world& w = world_;
    const render::image_view& target = p.target();
    screen s{target.width / 2.0, target.height / 2.0, 0.95 * std::fmin(target.width, target.height) / 2};
    p.clear(0x000000);
    // The ship's horizon on its slice (distance pi/2) is the unit circle.
    p.stroke_circle(render::pt(s.cx, s.cy), render::fixed::from_double(s.r), render::fixed::from_double(1),
                    {0x304060, 255});
    static const std::vector<flat> bullet = disc_shape(0.1, 24), disc = disc_shape(0.1, 24),
                                   black_star = star_shape(0.09, 0.045, 16);
    std::vector<flat> poly;
    std::vector<render::point> scratch;
    double scale = params_.scale;
    static const std::vector<flat> pickup = disc_shape(0.06, 16);
    // Pickups: hull red, ammo grey, fuel orange, oxygen blue.
    static constexpr std::uint32_t pickup_rgb[] = {0xFF4040, 0xB0B0B0, 0xFF9020, 0x4090FF};
    for (const object& o : w.objects) {
        if (!in_window(o, w.ship.tb)) continue;
        bool is_pickup = o.kind == object_kind::pickup;
        if (!project_shape(relative_to_ship(w, o.T, o.tb), is_pickup ? pickup : bullet, scale, poly)) continue;
        std::uint32_t rgb = is_pickup ? pickup_rgb[static_cast<int>(o.what)] : bullet_white;
        fill(p, s, poly, {rgb, 255}, scratch);
    }
    math::mat4 star = relative_to_ship(w, math::mat4::identity(), w.ship.tb);
    if (project_shape(star, disc, scale, poly)) fill(p, s, poly, {star_yellow, 255}, scratch);
    if (project_shape(star, black_star, scale, poly)) fill(p, s, poly, {0x000000, 255}, scratch);
    // The ship sits at O, the centre: a dart pointing along its last thrust.
    double c = std::cos(w.heading), sn = std::sin(w.heading), k = 0.035 * scale;
    std::vector<flat> dart;
    for (flat v : {flat{2, 0}, flat{-1, 1}, flat{-0.5, 0}, flat{-1, -1}})
        dart.push_back({k * (c * v.x - sn * v.y), k * (sn * v.x + c * v.y)});
    bool blink = w.invincible > 0 && (w.ticks / 8) % 2 == 0;
    fill(p, s, dart, {ship_cyan, static_cast<std::uint8_t>(blink ? 110 : 255)}, scratch);
    draw_hud(p, w, params_);
}

}  // namespace ds
