// Drawing the dS game from an observer: objects on the chosen slice, the star, the ship or its
// ghost, proper-time labels and the HUD.
#include "ds/draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ds/spans.h"
#include "ds/texture.h"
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
    shape bullet, bullet_axes, pickup, missile, star_disc, black_star, dart;
    double bullet_tan_half = 0;  // tan(R / 2) of the bullet's radius, for its image circle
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
    shapes s{make_shape(disc_shape(prm.bullet_radius, 24), k),   make_shape(disc_shape(prm.bullet_radius, 4), k),
             make_shape(disc_shape(prm.pickup_radius, 16), k),
             make_shape(disc_shape(prm.missile_radius, 8), k),  make_shape(disc_shape(prm.star_radius, 24), k),
             make_shape(star_shape(0.09, 0.045, 16), k),         make_shape(dart_outline(), k)};
    s.bullet_tan_half = std::tan(s.bullet.radius / 2);
    return s;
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
// from the centre along e's direction (d the distance of e from O). With t = tan(d / 2) =
// |(e0, e1)| / (1 + e2) and k = tan(R / 2) these are (t -+ k) / (1 +- t k): no trigonometry.
struct circle {
    flat centre;
    double radius;
};
std::optional<circle> image_circle(const math::vec4& e, double tan_half_r)
{
    double n = std::sqrt(e[0] * e[0] + e[1] * e[1]), t = n / (1 + e[2]), k = tan_half_r;
    if (!(1 - t * k > 0.02)) return std::nullopt;  // near the antipode the image is unbounded
    double lo = (t - k) / (1 + t * k), hi = (t + k) / (1 - t * k);
    double ux = n > 0 ? e[0] / n : 1, uy = n > 0 ? e[1] / n : 0, mid = (lo + hi) / 2;
    return circle{{mid * ux, mid * uy}, (hi - lo) / 2};
}

// A bullet, cheaply. One crossing decides whether it is on the screen at all. One whose
// Lorentz contraction is under half a pixel (gamma = -g(u, e3) = u3 against the observer's
// comoving frame at the event) is the circle of its image. A small moving one is the ellipse
// through the images of four of its points, each on its own geodesic (to first order in its
// size the image of a disc is that ellipse); a large one is the full per-vertex polygon.
// Circles and ellipses go to the painter as pixel runs.
// E L^d T (E the observer's inverse): L^d mixes only rows 2 and 3 of T, so it is applied as
// two row combinations instead of a matrix product.
math::mat4 seen_from(const math::mat4& to_eye, double ch, double sh, const math::mat4& T)
{
    math::mat4 a;
    for (int j = 0; j < 4; ++j) {
        math::vec4 col{{T[0][j], T[1][j], ch * T[2][j] + sh * T[3][j], sh * T[2][j] + ch * T[3][j]}};
        math::vec4 seen = to_eye * col;
        for (int i = 0; i < 4; ++i) a[i][j] = seen[i];
    }
    return a;
}

// Only columns 2 and 3 of E L^d T: the centre's worldline, all a bullet needs until it is
// known to be on the screen and moving.
worldline worldline_seen(const math::mat4& to_eye, double ch, double sh, const math::mat4& T)
{
    worldline w;
    for (int j = 2; j < 4; ++j) {
        math::vec4 col{{T[0][j], T[1][j], ch * T[2][j] + sh * T[3][j], sh * T[2][j] + ch * T[3][j]}};
        (j == 2 ? w.p : w.q) = to_eye * col;
    }
    return w;
}

// The present-slice images of a moving bullet's four axis points (sh.bullet_axes), what
// project_shape computes, from what the bullet's crossing already gave: its seen worldline and
// cosh, sinh of the crossing. Only columns 0 and 1 of the seen frame are still formed, and only
// rows 0..3 of A L^s applied to each point (its column 3 is the common time direction).
bool present_axes(const math::mat4& to_eye, double ch, double sh, const math::mat4& T, const worldline& wl,
                  double cosh_t, double sinh_t, const shape& axes, std::vector<flat>& out)
{
    math::vec4 c0, c1;
    for (int j = 0; j < 2; ++j) {
        math::vec4 col{{T[0][j], T[1][j], ch * T[2][j] + sh * T[3][j], sh * T[2][j] + ch * T[3][j]}};
        (j == 0 ? c0 : c1) = to_eye * col;
    }
    math::vec4 c2, c3;
    for (int i = 0; i < 4; ++i) {
        c2[i] = cosh_t * wl.p[i] + sinh_t * wl.q[i];
        c3[i] = sinh_t * wl.p[i] + cosh_t * wl.q[i];
    }
    out.clear();
    for (const math::vec4& v : axes.points) {
        math::vec4 x;
        for (int i = 0; i < 4; ++i) x[i] = c0[i] * v[0] + c1[i] * v[1] + c2[i] * v[2] + c3[i] * v[3];
        double h = -x[3] / c3[3];  // the vertex's own crossing (present_crossing in view.cpp)
        if (!(std::fabs(h) < 1)) return false;
        double c = 1 / std::sqrt(1 - h * h), s = c * h;
        double d = 1 + (c * x[2] + s * c3[2]);
        if (!(d > 1e-9)) return false;
        flat f{(c * x[0] + s * c3[0]) / d, (c * x[1] + s * c3[1]) / d};
        if (!std::isfinite(f.x) || !std::isfinite(f.y)) return false;
        out.push_back(f);
    }
    double area = 0;
    for (std::size_t i = 0, n = out.size(); i < n; ++i) {
        const flat &a = out[i], &b = out[(i + 1) % n];
        area += a.x * b.y - b.x * a.y;
    }
    return area > 0;  // seen from the front (counter-clockwise)
}

struct seen_object {
    const math::mat4& to_eye;
    double ch, sh;
    const math::mat4& T;
    math::mat4 full() const { return seen_from(to_eye, ch, sh, T); }
};

void draw_bullet(painter_state& ps, const seen_object& o, const shapes& sh, slice which, render::colour c)
{
    worldline wl = worldline_seen(o.to_eye, o.ch, o.sh, o.T);
    math::vec4 event;
    double gamma = 0, cosh_t = 0, sinh_t = 0;  // only for the present slice
    bool present = which == slice::present;
    if (present) {
        // tanh t = -p3 / q3 (as meet): cosh t and sinh t without exponentials.
        double h = -wl.p[3] / wl.q[3];
        if (!(std::fabs(h) < 1)) return;
        cosh_t = 1 / std::sqrt(1 - h * h), sinh_t = cosh_t * h;
        event = cosh_t * wl.p + sinh_t * wl.q;
        gamma = sinh_t * wl.p[3] + cosh_t * wl.q[3];
    } else {
        auto m = meet(wl, which);
        if (!m) return;
        event = m->event;
    }
    auto image = image_circle(event, sh.bullet_tan_half);
    if (!image) return;
    const screen& s = ps.s;
    double rad = image->radius * s.r;
    if (!s.visible(image->centre, present ? rad + 1 : 3 * rad + 2)) return;
    // Contracted along its motion to rad / gamma, the image has the area pi rad^2 / gamma: under
    // 1/512 of a pixel it gives no pixel a weight (the least is 1/255), and it is not drawn. Near
    // the horizon, far in star time, gamma reaches 1e12: the width the four vertex images would
    // give there is the round-off of products with the cosh of the star-time offset (1e13), up
    // to a tenth of a pixel where the image is 1e-11 of one.
    if (present && pi * rad * rad < gamma / 512) return;
    if (present && rad * (1 - 1 / gamma) < 0.5) {
        fill_ellipse(ps.p, s.cx + s.r * image->centre.x, s.cy - s.r * image->centre.y, rad, 0, 0, rad, c);
        return;
    }
    if (rad > 100) {
        if (project_shape(o.full(), sh.bullet, which, ps.poly)) ps.fill(c);
        return;
    }
    bool front = present ? present_axes(o.to_eye, o.ch, o.sh, o.T, wl, cosh_t, sinh_t, sh.bullet_axes, ps.poly)
                         : project_shape(o.full(), sh.bullet_axes, which, ps.poly);
    if (!front) return;
    const std::vector<flat>& q = ps.poly;  // images of (R, 0), (0, R), (-R, 0), (0, -R)
    double mx = (q[0].x + q[1].x + q[2].x + q[3].x) / 4, my = (q[0].y + q[1].y + q[2].y + q[3].y) / 4;
    fill_ellipse(ps.p, s.cx + s.r * mx, s.cy - s.r * my, s.r * (q[0].x - q[2].x) / 2, -s.r * (q[0].y - q[2].y) / 2,
                 s.r * (q[1].x - q[3].x) / 2, -s.r * (q[1].y - q[3].y) / 2, c);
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
        double e = std::exp(o.tb - eye.frame.tb), ch = 0.5 * (e + 1 / e), shh = 0.5 * (e - 1 / e);
        if (o.kind == object_kind::bullet) {
            draw_bullet(ps, {to_eye, ch, shh, o.T}, sh, v.which, {bullet_white, 255});
            if (!v.labels) continue;
        }
        math::mat4 a = seen_from(to_eye, ch, shh, o.T);
        if (o.kind != object_kind::bullet) {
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

// The light sent from the ship's real event, on the camera's slice: a red outline, the disc
// darkened where the light has already been (the slice after the event), lightened before.
void draw_light_circle(painter_state& ps, const math::mat4& ship_seen)
{
    auto front = light_circle(ship_seen, 360);
    if (!front) return;
    ps.poly.clear();
    for (const math::vec4& x : front->points) {
        auto f = stereographic(x);
        if (!f || !(std::fabs(f->x) < 50 && std::fabs(f->y) < 50)) return;
        ps.poly.push_back(*f);
    }
    ps.fill(front->future ? render::colour{0x000000, 90} : render::colour{0xFFFFFF, 30});
    ps.p.polyline(ps.scratch, render::fixed::from_double(1.5), {0xFF3030, 255}, true);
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
    if (v.which == slice::present) draw_light_circle(ps, math::ds_relative(eye.frame, w.ship));
    auto g = find_ghost(w, eye, v.which);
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
    render::draw_text(p, f, 8, 52, std::string("view: ") + slice_name(v.which), {0x90A0B0, 255});
    int y = 74;
    if (!eye.is_ship) {
        render::draw_text(p, f, 8, y, "paused camera: thrust boosts, fire+thrust moves, Q/E time", {0x90A0B0, 255});
        y += 22;
    }
    if (!w.star_visible) render::draw_text(p, f, 8, y, "the home star is beyond reach", {0xFF6060, 255});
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

std::optional<light_front> light_circle(const math::mat4& a, int n)
{
    light_front out;
    for (int k = 0; k < n; ++k) {
        double f = 2 * pi * k / n, c = std::cos(f), sn = std::sin(f);
        double den = c * a[3][0] + sn * a[3][1] + a[3][3];
        if (!(std::fabs(den) > 1e-12)) return std::nullopt;
        double t = -a[3][2] / den;
        if (k == 0) out.future = t > 0;
        else if ((t > 0) != out.future) return std::nullopt;
        math::vec4 x;
        for (int i = 0; i < 3; ++i) x[i] = a[i][2] + t * (c * a[i][0] + sn * a[i][1] + a[i][3]);
        x[3] = 0;
        out.points.push_back(x);
    }
    return out;
}

std::optional<ghost> find_ghost(const world& w, const observer& eye, slice which)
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
    double covered = w.history[lo].duration;
    if (!m || m->t < -1e-12 || m->t > covered + 1e-12) return std::nullopt;  // the ship was not there yet
    return ghost{lo, w.history[lo].ship_time + m->t, a * math::ds_time(m->t)};
}

void draw_view(render::painter& p, const world& w, const params& prm, const view_options& v, const observer& eye)
{
    const render::image_view& target = p.target();
    double width = target.width, height = target.height;
    painter_state ps{p, {width / 2, height / 2, 0.95 * std::fmin(width, height) / 2, width, height}, {}, {}};
    if (!v.cleared) p.clear(v.space);
    // The frame's polygons (the star, pickups, missiles, the ship) are small: a dense buffer of
    // 4096 slots holds any of them, and a painter made for the frame then zeroes 32 KiB for it
    // instead of the rasterizer's first 1 MiB (larger shapes take its sorted cells, the same runs).
    p.begin_path().set_dense_limit(4096);
    if (v.background)  // first, over the plain colour of space
        draw_texture(p, *v.background, eye.frame.T, eye.frame.tb, v.which, ps.s.cx, ps.s.cy, ps.s.r, v.space);
    // The observer's horizon (distance pi/2 on its slice) is the unit circle.
    fill_ring(p, ps.s.cx, ps.s.cy, ps.s.r - 0.5, ps.s.r + 0.5, {0x304060, 255});
    shapes sh = make_shapes(prm);
    draw_objects(ps, w, sh, v, eye);
    draw_star(ps, sh, v, eye);
    draw_ship(ps, w, prm, sh, v, eye);
    draw_hud(p, w, prm, v, eye);
}

}  // namespace ds
