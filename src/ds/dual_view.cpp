// The dS spacetime view and the H^3 dual view (see dual_view.h).
#include "ds/dual_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "math/ds.h"
#include "spacetime/honeycomb.h"

namespace ds {

namespace {

constexpr double pi = std::numbers::pi;
constexpr std::uint32_t star_yellow = 0xFFD500;
constexpr std::uint32_t pickup_rgb[] = {0xFF4040, 0xB0B0B0, 0xFF9020, 0x4090FF};
constexpr double max_outline_radius = 0.6;  // in log coordinates (see the AdS view)
const math::vec4 h3_origin{{0, 0, 0, 1}};

std::uint32_t colour_of(const object& o) { return o.kind == object_kind::pickup ? pickup_rgb[static_cast<int>(o.what)] : 0xFFFFFFu; }

// The body point (vx, vy) of a frame: R_13(vx) R_23(vy) as in the slice view.
math::mat4 body_point(const math::mat4& at, double vx, double vy)
{
    return at * math::rotation(0, 2, vx) * math::rotation(1, 2, vy);
}

void draw_stack(spacetime::scene& s, const std::vector<stack_copy>& stack, std::uint32_t rgb)
{
    std::vector<spacetime::vec3> outline;
    for (const stack_copy& c : stack) {
        if (!c.centre || !spacetime::within_reach(*c.centre)) continue;
        outline.clear();
        spacetime::vec3 centre = spacetime::point_of(*c.centre);
        for (const auto& v : c.vertices)
            if (v) outline.push_back(spacetime::point_of(*v));
        bool torn = outline.size() != c.vertices.size() || outline.size() < 3;
        for (const spacetime::vec3& v : outline) torn |= spacetime::dot(v - centre, v - centre) > max_outline_radius * max_outline_radius;
        if (torn) continue;
        bool present = std::fabs(c.centre->t) < 1e-9;
        s.polyline(outline, {rgb, static_cast<std::uint8_t>(present ? 255 : 130)},
                   spacetime::width_at(present ? 2.5 : 1.2, c.centre->t), true);
    }
}

// The star's velocity where its worldline crosses the ship's slice, read in the ship's axes:
// the rest frame the velocity grid is centred on (exact at the ship's position; the star is a
// short distance away, and the grid is only a guide to the eye).
math::tangent star_rest_direction(const math::ds_frame& viewer)
{
    math::mat4 star = math::ds_relative(viewer, {math::mat4::identity(), viewer.tb});
    auto c = math::ds_slice_crossing(star);
    if (!c) return {0, 0, 1};
    math::vec4 v = (star * math::ds_time(c->t)).column(3);
    double n = v[3] * v[3] - v[0] * v[0] - v[1] * v[1];
    if (!(n > 0) || v[3] <= 0) return {0, 0, 1};
    n = std::sqrt(n);
    return {v[0] / n, v[1] / n, v[3] / n};
}

void draw_ship(spacetime::scene& s, const world& w, double scale)
{
    double c = std::cos(w.heading), sn = std::sin(w.heading), k = 0.035 * scale;
    std::vector<spacetime::vec3> dart;
    for (auto [x, y] : {std::pair{2.0, 0.0}, {-1.0, 1.0}, {-0.5, 0.0}, {-1.0, -1.0}})
        dart.push_back({k * (c * x - sn * y), k * (sn * x + c * y), 0});
    s.face(dart, {0x40E0FF, 255}, {0x40E0FF, 255}, 1);
    spacetime::vec3 axis[] = {{0, 0, -3}, {0, 0, 3}};
    s.polyline(axis, {0x40E0FF, 120}, 1);
}

// A dS point x of the ship's slice as a ghost: in perspective the direction (x0, x1, x2); in the
// Klein ball the ideal point in that direction.
std::optional<render::point> ghost_point(const spacetime::camera& cam, const math::vec4& x, bool ball)
{
    double n = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    if (ball) {
        if (auto s = cam.project({x[0] / n, x[1] / n, x[2] / n})) return render::pt(s->x, s->y);
        return std::nullopt;
    }
    if (auto s = cam.project_view({x[0] / n, x[1] / n, x[2] / n})) return render::pt(s->x, s->y);
    return std::nullopt;
}

struct body {
    math::mat4 frame;
    double radius;
    std::uint32_t rgb;
};

std::vector<body> bodies(const world& w, const params& prm, const math::ds_frame& viewer)
{
    std::vector<body> out;
    for (const object& o : w.objects) {
        if (!in_window(o, viewer.tb)) continue;
        double r = (o.kind == object_kind::pickup ? prm.pickup_radius : prm.bullet_radius) * prm.scale;
        out.push_back({math::ds_relative(viewer, {o.T, o.tb}), r, colour_of(o)});
    }
    out.push_back({math::ds_relative(viewer, {math::mat4::identity(), viewer.tb}), prm.star_radius * prm.scale, star_yellow});
    return out;
}

void draw_ghosts(render::painter& p, const spacetime::camera& cam, const std::vector<body>& all, bool ball,
                 std::uint32_t rgba)
{
    render::colour c{rgba >> 8, static_cast<std::uint8_t>(rgba & 255)};
    std::vector<render::point> poly;
    for (const body& b : all) {
        auto cross = math::ds_slice_crossing(b.frame);
        if (!cross) continue;
        math::mat4 at = b.frame * math::ds_time(cross->t);
        poly.clear();
        for (int k = 0; k < 12; ++k) {
            double a = 2 * pi * k / 12;
            math::vec4 x = body_point(at, b.radius * std::cos(a), b.radius * std::sin(a)).column(2);
            if (x[2] <= 0) break;  // only the ship's hemisphere, the one its slice view shows
            if (auto q = ghost_point(cam, x, ball)) poly.push_back(*q);
        }
        if (poly.size() == 12) p.polyline(poly, render::fixed::from_double(1), c, true);
    }
}

spacetime::camera dual_camera(bool ball, int w, int h)
{
    double side = std::min(w, h);
    if (!ball) {
        spacetime::camera c;
        c.focal = 0.5 * side, c.cx = w / 2.0, c.cy = h / 2.0, c.near = 0.01;
        return c;
    }
    return spacetime::camera::looking_at({0, 0.9, -2.6}, {0, 0, 0}, {0, 1, 0}, 1.05 * side, w / 2.0, h / 2.0);
}

// A point of H^3 (camera coordinates) as a point of the scene: its Klein coordinates.
spacetime::vec3 klein(const math::vec4& x) { return {x[0] / x[3], x[1] / x[3], x[2] / x[3]}; }

}  // namespace

namespace {

// The body's points in its own frame, R_13(vx) R_23(vy) O.
std::vector<math::vec4> body_outline(double radius, int vertices)
{
    std::vector<math::vec4> body;
    for (int v = 0; v < vertices; ++v) {
        double ang = 2 * pi * v / vertices;
        body.push_back(body_point(math::mat4::identity(), radius * std::cos(ang), radius * std::sin(ang)).column(2));
    }
    return body;
}

// One copy of a body whose frame (relative to the viewer) is `at` at its proper time s.
stack_copy copy_at(const math::mat4& at, double s, const std::vector<math::vec4>& body)
{
    stack_copy c;
    c.proper_time = s;
    c.centre = math::ds_log(at.column(2));
    if (c.centre && spacetime::within_reach(*c.centre))  // copies beyond the picture: centre only
        for (const math::vec4& v : body) c.vertices.push_back(math::ds_log(at * v));
    return c;
}

// The ship's recorded worldline as copies every `step` of its proper time into the past: each
// from the record of the tick it falls in, coasting from there as the ship did (T L^s).
std::vector<stack_copy> ship_stack(const world& w, const params& prm, const spacetime::options& o,
                                   const math::ds_frame& viewer)
{
    std::vector<stack_copy> out;
    std::vector<math::vec4> body = body_outline(0.035 * prm.scale, 8);
    for (int k = 1; k <= o.copies; ++k) {
        double s = w.ship_time - k * o.step;
        auto after = std::upper_bound(w.history.begin(), w.history.end(), s,
                                      [](double t, const ship_state& r) { return t < r.ship_time; });
        if (after == w.history.begin()) break;
        const ship_state& r = *std::prev(after);
        math::mat4 at = math::ds_relative(viewer, r.frame) * math::ds_time(s - r.ship_time);
        out.push_back(copy_at(at, s, body));
    }
    return out;
}

}  // namespace

std::vector<stack_copy> object_stack(const math::mat4& a, double radius, int vertices, const spacetime::options& o)
{
    std::vector<stack_copy> out;
    auto cross = math::ds_slice_crossing(a);
    if (!cross) return out;
    std::vector<math::vec4> body = body_outline(radius, vertices);
    for (int k = -o.copies; k <= o.copies; ++k) {
        double s = cross->t + k * o.step;
        out.push_back(copy_at(a * math::ds_time(s), s, body));
    }
    return out;
}

void draw_spacetime(render::painter& p, const world& w, const params& prm, const spacetime::options& o,
                    const math::ds_frame& viewer)
{
    const render::image_view& t = p.target();
    p.clear(0x000000);
    spacetime::camera cam = spacetime::make_camera(o.camera, t.width, t.height);
    spacetime::scene s(cam, o.camera == spacetime::eye::ship ? 4.0 : 9.0);
    spacetime::draw_light_cone(s);
    spacetime::draw_velocity_grid(s, star_rest_direction(viewer), 1.0, {0xC0A020, 110});
    for (const body& b : bodies(w, prm, viewer)) draw_stack(s, object_stack(b.frame, b.radius, 12, o), b.rgb);
    draw_stack(s, ship_stack(w, prm, o, viewer), 0x40E0FF);
    draw_ship(s, w, prm.scale);
    s.flush(p);
    if (o.camera == spacetime::eye::ship) spacetime::draw_eye_overlay(p, cam);
    spacetime::draw_caption(p, o.camera == spacetime::eye::ship ? "spacetime: the ship's future, by geodesic direction"
                                                                : "spacetime: time up, the ship at the centre");
}

math::mat4 dual_view(const math::ds_frame& viewer)
{
    const spacetime::honeycomb& h = spacetime::honeycomb::around_origin();
    // L^{-tb} = L^{-r} L^{-2 d n} with d the distance from the centre of C0 to a face: L^{2d} is
    // the product of the reflections in x2 = 0 and x2 = b x3, a symmetry of the honeycomb.
    double period = 2 * std::atanh(h.b);
    double r = std::fmod(viewer.tb, period);
    math::mat4 view = math::isometry_inverse(math::ds_signature, viewer.T) * math::ds_time(-r);
    h.reduce(view);
    return view;
}

void draw_dual(render::painter& p, const world& w, const params& prm, const dual_options& o, const math::ds_frame& viewer)
{
    const render::image_view& t = p.target();
    p.clear(0x000000);
    spacetime::camera cam = dual_camera(o.klein_ball, t.width, t.height);
    const std::vector<body> all = bodies(w, prm, viewer);
    draw_ghosts(p, cam, all, o.klein_ball, o.ghost_rgba);
    spacetime::scene s(cam, o.klein_ball ? 4.0 : 0.8);
    math::mat4 view = dual_view(viewer);
    const spacetime::honeycomb& h = spacetime::honeycomb::around_origin();
    // Edges farther from the camera than this are left out: in perspective they are a few pixels
    // long; in the Klein ball only whole edges near the centre are kept, which would crowd the rim.
    double reach = std::cosh(o.klein_ball ? 2.4 : 3.2);
    for (const auto& e : h.edges) {
        math::vec4 a = view * e[0], z = view * e[1];
        if (o.klein_ball ? (a[3] > reach || z[3] > reach) : (a[3] > reach && z[3] > reach)) continue;
        spacetime::vec3 line[] = {klein(a), klein(z)};
        s.polyline(line, {0xFFFFFF, 150}, 1);
    }
    std::vector<spacetime::vec3> outline;
    for (const body& b : all) {
        outline.clear();
        for (int k = 0; k < 12; ++k) {
            double a = 2 * pi * k / 12;
            math::mat4 v = b.frame * math::boost(0, 3, b.radius * std::cos(a)) * math::boost(1, 3, b.radius * std::sin(a));
            outline.push_back(klein(v * h3_origin));
        }
        std::uint8_t alpha = b.rgb == star_yellow ? 255 : 64;
        s.face(outline, {b.rgb, alpha}, {b.rgb, 255}, 1);
    }
    if (o.klein_ball) {  // the ship at the centre of the ball, looking along +x2
        spacetime::vec3 ahead[] = {{0, 0, 0}, {0, 0, 0.25}};
        s.polyline(ahead, {0x40E0FF, 255}, 2);
        s.dot({0, 0, 0}, 3, {0x40E0FF, 255});
    }
    s.flush(p);
    if (o.klein_ball) {
        auto c = cam.project({0, 0, 0});
        // The outline of the unit sphere seen from distance D: tangent cone of half-angle asin(1/D).
        spacetime::vec3 e = cam.position;
        double r = c ? cam.focal / std::sqrt(std::fmax(1e-9, spacetime::dot(e, e) - 1)) : 0;
        if (c) p.stroke_circle(render::pt(c->x, c->y), render::fixed::from_double(r), render::fixed::from_double(1.5), {0x8080FF, 200});
    }
    spacetime::draw_caption(p, o.klein_ball ? "H3 dual view: the Klein ball from outside"
                                            : "H3 dual view: time moves the camera forward, thrust sideways");
}

}  // namespace ds
