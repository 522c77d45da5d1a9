// Drawing the dS game from an observer: objects on the chosen slice, the star, the ship or its
// ghost, proper-time labels and the HUD.
#include "ds/draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/font.h"

namespace ds {

namespace {

constexpr std::uint32_t star_yellow = 0xFFD500, bullet_white = 0xFFFFFF, ship_cyan = 0x40E0FF, missile_pink = 0xFF60FF,
                        ghost_grey = 0x8090A0, label_yellow = 0xFFE060;
constexpr std::uint32_t pickup_rgb[] = {0xFF4040, 0xB0B0B0, 0xFF9020, 0x4090FF};  // hull, ammo, fuel, oxygen
constexpr double pi = 3.141592653589793;

struct screen {
    double cx, cy, r, width, height;
    render::point at(const flat& f) const { return render::pt(cx + r * f.x, cy - r * f.y); }
    // Whether a disc of radius rad (pixels) around f can touch the target.
    bool visible(const flat& f, double rad) const
    {
        double x = cx + r * f.x, y = cy - r * f.y;
        return x + rad >= 0 && y + rad >= 0 && x - rad <= width && y - rad <= height;
    }
};

struct shapes {
    shape bullet, pickup, missile, star_disc, black_star, dart;
};

std::vector<flat> dart_outline()
{
    std::vector<flat> v;
    for (flat f : {flat{2, 0}, flat{-1, 1}, flat{-0.5, 0}, flat{-1, -1}}) v.push_back({0.035 * f.x, 0.035 * f.y});
    return v;
}

shapes make_shapes(const params& prm)
{
    double k = prm.scale;
    return {make_shape(disc_shape(prm.bullet_radius, 24), k), make_shape(disc_shape(prm.pickup_radius, 16), k),
            make_shape(disc_shape(prm.missile_radius, 8), k),  make_shape(disc_shape(prm.star_radius, 24), k),
            make_shape(star_shape(0.09, 0.045, 16), k),         make_shape(dart_outline(), k)};
}

struct painter_state {
    render::painter& p;
    screen s;
    std::vector<flat> poly;
    std::vector<render::point> scratch;

    void fill(render::colour c)
    {
        scratch.clear();
        for (const flat& f : poly) scratch.push_back(s.at(f));
        p.fill_polygon(scratch, c);
    }
};

// The image of a round disc of radius R whose centre is the unit vector e on the slice: the
// stereographic image of a circle is a circle, spanning tan((d - R) / 2) to tan((d + R) / 2)
// from the centre along e's direction (d the distance of e from O).
struct circle {
    flat centre;
    double radius;
};
std::optional<circle> image_circle(const math::vec4& e, double R)
{
    double d = std::acos(std::clamp(e[2], -1.0, 1.0));
    if (d + R > pi - 0.02) return std::nullopt;  // at the antipode the image is unbounded
    double lo = std::tan((d - R) / 2), hi = std::tan((d + R) / 2), n = std::hypot(e[0], e[1]);
    double ux = n > 0 ? e[0] / n : 1, uy = n > 0 ? e[1] / n : 0, mid = (lo + hi) / 2;
    return circle{{mid * ux, mid * uy}, (hi - lo) / 2};
}

// A bullet, cheaply: one crossing decides whether it is on the screen at all, and one whose
// Lorentz contraction is under half a pixel (-g(u, e3) = u3 against the observer's comoving
// frame at the event) is the circle of its image. Others take the per-vertex path, with fewer
// vertices when small.
void draw_bullet(painter_state& ps, const math::mat4& a, const shape& sh, slice which, render::colour c)
{
    worldline wl = worldline_of(a);
    auto m = meet(wl, which);
    if (!m) return;
    auto image = image_circle(m->event, sh.radius);
    if (!image) return;
    double rad = image->radius * ps.s.r;
    bool present = which == slice::present;
    if (!ps.s.visible(image->centre, present ? rad + 1 : 3 * rad + 2)) return;
    if (present) {
        double gamma = std::sinh(m->t) * wl.p[3] + std::cosh(m->t) * wl.q[3];
        if (rad * (1 - 1 / gamma) < 0.5) {
            ps.p.fill_circle(ps.s.at(image->centre), render::fixed::from_double(rad), c);
            return;
        }
    }
    int step = rad < 6 ? 3 : rad < 12 ? 2 : 1;
    if (project_shape(a, sh, which, ps.poly, step)) ps.fill(c);
}

void label(painter_state& ps, const view_options& v, const flat& at, double proper_time, std::uint32_t rgb)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", proper_time / (v.time_unit > 0 ? v.time_unit : 1));
    int scale = std::max(1, static_cast<int>(std::lround(v.label_scale * 2 * ps.s.height / 480)));
    double x = ps.s.cx + ps.s.r * at.x, y = ps.s.cy - ps.s.r * at.y;
    render::draw_text(ps.p, render::builtin_font(), static_cast<int>(x) + 6, static_cast<int>(y) - 8 * scale, text,
                      {rgb, 255}, scale);
}

std::optional<flat> centre_of(const math::mat4& a, slice which, double* t = nullptr)
{
    auto m = meet(worldline_of(a), which);
    if (!m) return std::nullopt;
    if (t) *t = m->t;
    return stereographic(m->event);
}

void draw_objects(painter_state& ps, const world& w, const shapes& sh, const view_options& v, const observer& eye)
{
    math::mat4 to_eye = math::isometry_inverse(math::ds_signature, eye.frame.T);
    for (const object& o : w.objects) {
        if (!in_window(o, eye.frame.tb)) continue;
        math::mat4 a = to_eye * math::ds_time(o.tb - eye.frame.tb) * o.T;
        if (o.kind == object_kind::bullet) {
            draw_bullet(ps, a, sh.bullet, v.which, {bullet_white, 255});
        } else {
            bool pickup = o.kind == object_kind::pickup;
            if (!project_shape(a, pickup ? sh.pickup : sh.missile, v.which, ps.poly)) continue;
            ps.fill({pickup ? pickup_rgb[static_cast<int>(o.what)] : missile_pink, 255});
        }
        double t = 0;
        if (v.labels && o.kind == object_kind::bullet)
            if (auto f = centre_of(a, v.which, &t)) label(ps, v, *f, t, label_yellow);
    }
}

void draw_star(painter_state& ps, const shapes& sh, const view_options& v, const observer& eye)
{
    math::mat4 star = math::isometry_inverse(math::ds_signature, eye.frame.T);
    if (project_shape(star, sh.star_disc, v.which, ps.poly)) ps.fill({star_yellow, 255});
    if (project_shape(star, sh.black_star, v.which, ps.poly)) ps.fill({0x000000, 255});
    double t = 0;
    if (v.labels)
        if (auto f = centre_of(star, v.which, &t)) label(ps, v, *f, eye.frame.tb + t, star_yellow);
}

// The ship: its dart at the centre when it is the observer, else its ghost.
void draw_ship(painter_state& ps, const world& w, const params& prm, const shapes& sh, const view_options& v,
               const observer& eye)
{
    if (eye.is_ship) {
        double c = std::cos(w.heading), sn = std::sin(w.heading);
        ps.poly.clear();
        for (const flat& f : sh.dart.outline) ps.poly.push_back({prm.scale * (c * f.x - sn * f.y), prm.scale * (sn * f.x + c * f.y)});
        bool blink = w.invincible > 0 && (w.ticks / 8) % 2 == 0;
        ps.fill({ship_cyan, static_cast<std::uint8_t>(blink ? 110 : 255)});
        if (v.labels) label(ps, v, {0, 0}, w.ship_time, ship_cyan);
        return;
    }
    auto g = find_ghost(w, prm, eye, v.which);
    if (!g) return;
    double heading = w.history[g->index].heading;
    if (project_shape(g->seen * math::rotation(0, 1, -heading), sh.dart, v.which, ps.poly)) ps.fill({ghost_grey, 220});
    if (v.labels)
        if (auto f = centre_of(g->seen, v.which)) label(ps, v, *f, g->ship_time, ghost_grey);
}

void draw_hud(render::painter& p, const world& w, const params& prm, const view_options& v, const observer& eye)
{
    char line[200];
    const render::font& f = render::builtin_font();
    std::snprintf(line, sizeof line, "hull %.0f/%.0f  missiles %.0f  oxygen %.1f  fuel %.1f", w.hp, prm.max_hp, w.ammo,
                  w.oxygen, w.fuel);
    render::draw_text(p, f, 8, 8, line, {0xE0E0E0, 255});
    // The time-dilation readout: the score (the star's time) beside the ship's own clock, and
    // how fast the one runs against the other now.
    std::snprintf(line, sizeof line, "star time %.2f  ship time %.2f  (x%.3f)", w.score, w.ship_time, w.star_rate);
    render::draw_text(p, f, 8, 30, line, {star_yellow, 255});
    std::string status = std::string("view: ") + slice_name(v.which);
    if (!eye.is_ship) status += "  |  paused camera: thrust boosts, fire+thrust moves, rotate goes back/on in time";
    render::draw_text(p, f, 8, 52, status, {0x90A0B0, 255});
    if (!w.star_visible) render::draw_text(p, f, 8, 74, "the home star is beyond reach", {0xFF6060, 255});
    if (!w.reason.empty()) render::draw_text(p, f, 8, p.target().height - 28, "game over: " + w.reason, {0xFF6060, 255});
}

// Whether the event x (observer coordinates) comes before the observer's slice along a causal
// curve: below x3 = 0, inside the past cone, or not yet inside the future cone.
bool before_slice(const math::vec4& x, slice which)
{
    switch (which) {
    case slice::present: return x[3] < 0;
    case slice::past: return x[3] < 0 && x[2] > 1;
    case slice::future: return !(x[3] > 0 && x[2] > 1);
    }
    return false;
}

}  // namespace

std::optional<ghost> find_ghost(const world& w, const params& prm, const observer& eye, slice which)
{
    if (w.history.empty()) return std::nullopt;
    auto seen = [&](std::size_t k) { return math::ds_relative(eye.frame, w.history[k].frame); };
    auto before = [&](std::size_t k) { return before_slice(seen(k).column(2), which); };
    // A causal worldline meets the slice once: the recorded events are before it up to some
    // tick and after it from then on, so the last tick that starts before it is found by bisection.
    if (!before(0)) return std::nullopt;
    std::size_t lo = 0, hi = w.history.size();
    while (hi - lo > 1) {
        std::size_t mid = (lo + hi) / 2;
        (before(mid) ? lo : hi) = mid;
    }
    math::mat4 a = seen(lo);
    auto m = meet(worldline_of(a), which);
    double dt = prm.tick_time();
    if (!m || m->t < -1e-12 || m->t > dt + 1e-12) return std::nullopt;  // the ship was not there yet
    return ghost{lo, w.history[lo].ship_time + m->t, a * math::ds_time(m->t)};
}

void draw_view(render::painter& p, const world& w, const params& prm, const view_options& v, const observer& eye)
{
    const render::image_view& target = p.target();
    double width = target.width, height = target.height;
    painter_state ps{p, {width / 2, height / 2, 0.95 * std::fmin(width, height) / 2, width, height}, {}, {}};
    p.clear(0x000000);
    // The observer's horizon (distance pi/2 on its slice) is the unit circle.
    p.stroke_circle(render::pt(ps.s.cx, ps.s.cy), render::fixed::from_double(ps.s.r), render::fixed::from_double(1),
                    {0x304060, 255});
    shapes sh = make_shapes(prm);
    draw_objects(ps, w, sh, v, eye);
    draw_star(ps, sh, v, eye);
    draw_ship(ps, w, prm, sh, v, eye);
    draw_hud(p, w, prm, v, eye);
}

}  // namespace ds
