// The AdS spacetime and dual spacetime views (see spacetime_view.h).
#include "ads/spacetime_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ads/generate.h"
#include "ads/view.h"
#include "math/crossing.h"

namespace ads {

namespace {

constexpr double pi = std::numbers::pi;
constexpr int rock_vertices = 12;
constexpr int floor_tiles = 60;    // tiles of the present slice drawn as the floor
constexpr double stack_reach = 2;  // objects farther than this (slice distance) are not stacked
constexpr double max_outline_radius = 0.5;  // in log coordinates; bodies are 0.11 across

math::vec4 at_distance(double r, double angle)
{
    return {{std::sinh(r) * std::cos(angle), std::sinh(r) * std::sin(angle), 0, std::cosh(r)}};
}

// The frames (commuting with M^t) taking O to the vertices of a body, as in the slice view.
std::vector<math::shift_matrix> body(kind what, const rules& r)
{
    std::vector<math::shift_matrix> out;
    bool missile = what == kind::missile || what == kind::turret_missile;
    int n = missile ? 3 : what == kind::turret ? 8 : what == kind::resource ? 6 : rock_vertices;
    double radius = missile ? 0.03 * r.scale
                    : what == kind::turret ? r.turret_radius()
                    : what == kind::resource ? r.resource_radius() * 0.6
                                             : r.rock_radius();
    for (int k = 0; k < n; ++k) {
        double bump = what == kind::rock ? 1 - 0.15 * (k % 2) : missile ? (k == 0 ? 1.5 : 0.8) : 1;
        out.push_back(math::lift(math::left_translation(at_distance(radius * bump, 2 * pi * k / n))));
    }
    return out;
}

// D X D with D the swap of (x0, x1) and (x2, x3), as a wrapped isometry lifted at angle 0.
math::shift_matrix dual_of(const math::shift_matrix& x)
{
    math::mat4 a = math::wrapped(x), r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] = a[i ^ 2][j ^ 2];
    return math::lift(r);
}

std::optional<math::tangent> log_of(const math::shift_matrix& frame, double s, bool dual)
{
    math::shift_point e = math::worldline_event(frame, math::shift::of(s));
    if (dual) e = math::canonical(math::wrapped(e));
    return math::ads_log(e);
}

// The frame of an object relative to the ship (nothing when its tile is not near).
std::optional<math::shift_matrix> ship_relative(const world& w, const object& o, const math::shift_matrix& ship_inverse)
{
    const math::shift_matrix* tile = near_frame(w, o.where.tile);
    if (!tile) return std::nullopt;
    return ship_inverse * *tile * o.where.at;
}

std::uint32_t colour_of(const world& w, const object& o)
{
    static constexpr std::uint32_t by_content[] = {0xB06020, 0xE0C0A0, 0xFF6020, 0x60C000,
                                                   0xB060E0, 0xE0E0F0, 0x80C0FF, 0x60FF60};
    switch (o.what) {
    case kind::missile: return 0xFF4040;
    case kind::turret_missile: return 0xFF9020;
    case kind::turret: return 0xC0C0C0;
    case kind::rock:
    case kind::resource: break;
    }
    return by_content[std::min(static_cast<int>(current_content(o, w.treasure)), 7)];
}

// The reference's block colours: solid walls, destructible walls, gates (and Great Walls).
std::uint32_t block_colour(wall k)
{
    switch (k) {
    case wall::destructible: return 0x301800;
    case wall::gate: return 0x080828;
    case wall::great_wall: return 0x505058;
    case wall::solid:
    case wall::none: break;
    }
    return 0x603000;
}

// Whether a copy's outline is worth drawing: every vertex reached by a geodesic, and the outline
// not torn apart. Near the events no geodesic reaches (spacelike, beyond the refocusing
// antipode -O) the log map is singular and a small body's vertices scatter over the picture.
bool drawable(const stack_copy& c, std::vector<spacetime::vec3>& outline)
{
    outline.clear();
    if (!c.centre || !spacetime::within_reach(*c.centre)) return false;
    for (const auto& v : c.vertices) {
        if (!v) return false;
        outline.push_back(spacetime::point_of(*v));
    }
    spacetime::vec3 centre = spacetime::point_of(*c.centre);
    for (const spacetime::vec3& v : outline)
        if (spacetime::dot(v - centre, v - centre) > max_outline_radius * max_outline_radius) return false;
    return true;
}

void draw_stack(spacetime::scene& s, const std::vector<stack_copy>& stack, std::uint32_t rgb)
{
    std::vector<spacetime::vec3> outline;
    for (const stack_copy& c : stack) {
        if (!drawable(c, outline)) continue;
        bool present = std::fabs(c.centre->t) < 1e-9;
        double width = spacetime::width_at(present ? 2.5 : 1.2, c.centre->t);
        s.polyline(outline, {rgb, static_cast<std::uint8_t>(present ? 255 : 130)}, width, true);
    }
}

// The present slice's tiles (corners and edge midpoints) at t = 0: the floor of the picture.
void draw_floor(spacetime::scene& s, const world& w, const math::shift_matrix& ship_inverse)
{
    std::vector<math::shift_matrix> outline;
    const auto& corners = tile_corners();
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const math::vec4 &a = corners[i], &b = corners[(i + 1) % corners.size()];
        math::vec4 mid = a + b;
        double n = std::sqrt(-math::inner(math::ads_signature, mid, mid));
        outline.push_back(math::lift(math::left_translation(a)));
        outline.push_back(math::lift(math::left_translation((1 / n) * mid)));
    }
    std::vector<spacetime::vec3> poly;
    std::size_t count = std::min<std::size_t>(floor_tiles, w.near.size());
    for (std::size_t i = 0; i < count; ++i) {
        math::shift_matrix rel = ship_inverse * w.near[i].frame;
        poly.clear();
        for (const math::shift_matrix& v : outline)
            if (auto t = math::ads_log(math::present_crossing(rel * v).event)) poly.push_back(spacetime::point_of(*t));
        if (poly.size() == outline.size()) s.polyline(poly, {0x6070A0, 150}, 1, true);
    }
}

// Walls and gates as solid blocks: a tile's wall stands on the tile's whole tube along M^t, for
// the tile times at which it stands (a gate while closed, a destructible wall until its hit).
// Each block is the tile's heptagon at tile times t0 + k dt (t0 at the ship's present): side
// faces between consecutive times, caps where a standing stretch begins and ends, and the
// corners' worldlines as its edges.
void draw_walls(spacetime::scene& s, const world& w, const math::shift_matrix& ship_inverse)
{
    constexpr int steps = 5;
    constexpr double dt = 0.3;
    constexpr double block_reach = 1.5;  // slice distance of the tile centres drawn as blocks
    std::vector<math::shift_matrix> corners;
    for (const math::vec4& c : tile_corners()) corners.push_back(math::lift(math::left_translation(c)));
    const std::size_t n = corners.size();
    std::vector<std::vector<spacetime::vec3>> rings(2 * steps + 1);
    std::vector<char> standing(2 * steps + 1);
    std::vector<spacetime::vec3> strip, edge;
    for (const world::near_wall& nw : w.walls_near) {
        const tiling::placed_tile& t = w.near[static_cast<std::size_t>(nw.near)];
        math::shift_matrix rel = ship_inverse * t.frame;
        math::crossing now = math::present_crossing(rel);
        if (now.event.y[3] > std::cosh(block_reach)) continue;
        const tile_state& state = tile_at(w, t.tile);
        render::colour fill{block_colour(state.kind), 220}, line{0xC08040, 200};
        double t0 = now.t.value();
        for (int k = 0; k <= 2 * steps; ++k) {
            double time = t0 + (k - steps) * dt;
            rings[k].clear();
            for (const math::shift_matrix& c : corners)
                if (auto v = math::ads_log(math::worldline_event(rel * c, math::shift::of(time))))
                    if (spacetime::within_reach(*v)) rings[k].push_back(spacetime::point_of(*v));
            standing[k] = rings[k].size() == n && wall_stands(w, t.tile, time);
        }
        // Each standing stretch k0..k1: its two caps, and per side one face from k0 to k1 (a strip
        // of the block's wall) and one edge along the corner's worldline.
        for (int k0 = 0; k0 <= 2 * steps; ++k0) {
            if (!standing[k0] || (k0 > 0 && standing[k0 - 1])) continue;
            int k1 = k0;
            while (k1 < 2 * steps && standing[k1 + 1]) ++k1;
            s.face(rings[k0], fill, line, 1);
            if (k1 == k0) continue;
            s.face(rings[k1], fill, line, 1);
            for (std::size_t i = 0; i < n; ++i) {
                strip.clear(), edge.clear();
                for (int k = k0; k <= k1; ++k) strip.push_back(rings[k][i]), edge.push_back(rings[k][i]);
                for (int k = k1; k >= k0; --k) strip.push_back(rings[k][(i + 1) % n]);
                s.face(strip, fill, {0, 0}, 0);
                s.polyline(edge, line, 1);
            }
        }
    }
}

// The ship at the origin: its hull in the present (t = 0) and its time axis.
void draw_ship(spacetime::scene& s, const world& w)
{
    double r = w.r.ship_radius();
    std::vector<spacetime::vec3> hull;
    for (auto [f, da] : {std::pair{1.0, 0.0}, {0.8, 2.5}, {0.3, pi}, {0.8, -2.5}})
        hull.push_back({f * r * std::cos(w.heading + da), f * r * std::sin(w.heading + da), 0});
    s.face(hull, {0xE0E0FF, 255}, {0xE0E0FF, 255}, 1);
    spacetime::vec3 axis[] = {{0, 0, -pi}, {0, 0, pi}};
    s.polyline(axis, {0xE0E0FF, 120}, 1);
}

// The ship's recorded worldline as a stack of round outlines every `step` of its proper time
// into the past (from the present on when someone else looks): each from the record of the tick
// it falls in, coasting from there on time_shift as the ship did.
std::vector<stack_copy> ship_stack(const world& w, const spacetime::options& o, bool dual,
                                   const math::shift_matrix& viewer, bool with_present)
{
    std::vector<stack_copy> out;
    math::shift_matrix inverse = math::inverse(viewer);
    std::vector<math::shift_matrix> ring;
    for (int k = 0; k < rock_vertices; ++k)
        ring.push_back(math::lift(math::left_translation(at_distance(w.r.ship_radius(), 2 * pi * k / rock_vertices))));
    for (int k = with_present ? 0 : 1; k <= o.copies; ++k) {
        double s = w.ship_pt - k * o.step;
        auto after = std::upper_bound(w.history.begin(), w.history.end(), s,
                                      [](double t, const ship_record& r) { return t < r.pt; });
        if (after == w.history.begin()) break;
        const ship_record& r = *std::prev(after);
        const math::shift_matrix* tile = near_frame(w, r.state.tile);
        if (!tile) continue;
        math::shift_matrix rel = inverse * *tile * r.state.at;
        math::shift_matrix frame = dual ? dual_of(rel) : rel;
        stack_copy c;
        c.proper_time = s;
        c.centre = log_of(frame, s - r.pt, dual);
        if (c.centre && spacetime::within_reach(*c.centre))
            for (const math::shift_matrix& v : ring) c.vertices.push_back(log_of(dual ? dual_of(rel * v) : frame * v, s - r.pt, dual));
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace

std::vector<stack_copy> object_stack(const world& w, std::int32_t index, const spacetime::options& o, bool dual,
                                     const math::shift_matrix& viewer)
{
    std::vector<stack_copy> out;
    const object& obj = w.objects[static_cast<std::size_t>(index)];
    auto rel = ship_relative(w, obj, math::inverse(viewer));
    if (!rel) return out;
    math::shift_matrix frame = dual ? dual_of(*rel) : *rel;
    std::vector<math::shift_matrix> vertices;
    for (const math::shift_matrix& v : body(obj.what, w.r)) vertices.push_back(dual ? dual_of(*rel * v) : frame * v);
    double s0 = math::present_crossing_time(frame).value();
    for (int k = -o.copies; k <= o.copies; ++k) {
        double s = s0 + k * o.step;
        if (s < obj.life_start || s >= obj.life_end) continue;
        stack_copy c;
        c.proper_time = s;
        c.centre = log_of(frame, s, dual);
        // Copies beyond the picture keep their centre only (they are not drawn).
        if (c.centre && spacetime::within_reach(*c.centre))
            for (const math::shift_matrix& v : vertices) c.vertices.push_back(log_of(v, s, dual));
        out.push_back(std::move(c));
    }
    return out;
}

// The static worldline through the ship's event x = F O is M^t x = cos t x + sin t J x, with J
// the derivative of M^t at 0: (J x)_i = x_j, (J x)_j = -x_i for the pairs (i, j) = (0, 1),
// (2, 3). Its velocity there is J x, and F^-1 J x is that velocity in the ship's frame (a
// unit timelike vector tangent at O, so its x3 is 0).
math::tangent map_rest_direction(const math::shift_matrix& viewer)
{
    math::mat4 f = math::wrapped(viewer), finv = math::isometry_inverse(math::ads_signature, f);
    math::vec4 x = f.column(3);
    math::vec4 jx{{x[1], -x[0], x[3], -x[2]}};
    math::vec4 u = finv * jx;
    return {u[0], u[1], u[2]};
}

void draw_spacetime(render::painter& p, const world& w, const spacetime::options& o, bool dual)
{
    draw_spacetime(p, w, o, dual, w.ship.at, true);
}

void draw_spacetime(render::painter& p, const world& w, const spacetime::options& o, bool dual,
                    const math::shift_matrix& viewer, bool viewer_is_ship)
{
    const render::image_view& t = p.target();
    p.clear(0x000000);
    spacetime::camera cam = spacetime::make_camera(o.camera, t.width, t.height);
    spacetime::scene s(cam, o.camera == spacetime::eye::ship ? 4.0 : 9.0);
    math::shift_matrix ship_inverse = math::inverse(viewer);
    if (!dual) draw_floor(s, w, ship_inverse);
    spacetime::draw_light_cone(s);
    if (!dual) spacetime::draw_velocity_grid(s, map_rest_direction(viewer), 1.0, {0x40C080, 110});
    if (!dual) draw_walls(s, w, ship_inverse);
    for (const world::near_body& n : w.bodies_near) {
        math::shift_matrix rel = ship_inverse * n.frame;
        if (math::present_crossing(rel).event.y[3] > std::cosh(stack_reach)) continue;
        draw_stack(s, object_stack(w, n.index, o, dual, viewer), colour_of(w, w.objects[n.index]));
    }
    for (std::int32_t k : w.flying) draw_stack(s, object_stack(w, k, o, dual, viewer), colour_of(w, w.objects[k]));
    draw_stack(s, ship_stack(w, o, dual, viewer, !viewer_is_ship), 0xE0E0FF);
    if (viewer_is_ship) draw_ship(s, w);
    s.flush(p);
    if (o.camera == spacetime::eye::ship) spacetime::draw_eye_overlay(p, cam);
    spacetime::draw_caption(p, dual ? "dual spacetime (left and right actions exchanged)"
                                    : o.camera == spacetime::eye::ship ? "spacetime: the ship's future, by geodesic direction"
                                                                       : "spacetime: time up, the ship at the centre");
}

}  // namespace ads
