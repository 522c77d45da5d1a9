// The AdS views: the observer, the screen, which tiles are drawn, and the order of the passes.
#include "ads/view.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "ads/draw_scene.h"
#include "ads/hud.h"
#include "math/crossing.h"

namespace ads {
namespace {

constexpr double pi = std::numbers::pi;

// The frame of the observer relative to the ship's tile, if its tile is simulated.
const math::shift_matrix* tile_frame(const world& w, tiling::tile_id t) { return near_frame(w, t); }

// The disk's boundary, the slice's infinity: a hairline through 3-pixel chords, kept in
// `points` while the disk stays where it is on the screen.
void rim(render::painter& p, const screen_map& m, frame_scratch& f)
{
    if (f.rim_points.empty() || f.rim_at != std::array{m.cx, m.cy, m.radius}) {
        int n = std::max(32, static_cast<int>(2 * pi * m.radius / 3));
        f.rim_points.clear();
        for (int k = 0; k < n; ++k)
            f.rim_points.push_back(
                render::pt(m.cx + m.radius * std::cos(2 * pi * k / n), m.cy + m.radius * std::sin(2 * pi * k / n)));
        f.rim_at = {m.cx, m.cy, m.radius};
    }
    hairline_loop(p, f.rim_points, 0x808080);
}

// Black is all zero bytes: memset, whose stores are the widest the machine has (the painter's
// clear writes any colour 16 bytes at a time), in pieces of 1 KB: below the size at which the
// C library switches to a string instruction, which callgrind would count byte by byte, so the
// instruction count stays the machine's.
void clear_black(const render::image_view& t)
{
    constexpr std::size_t piece = 1024;
    if (t.width <= 0 || t.height <= 0) return;
    std::size_t row = static_cast<std::size_t>(t.width) * sizeof(std::uint32_t);
    auto clear = [](void* at, std::size_t bytes) {
        for (std::size_t done = 0; done < bytes; done += piece)
            std::memset(static_cast<char*>(at) + done, 0, bytes - done < piece ? bytes - done : piece);
    };
    if (t.stride == t.width) return clear(t.pixels, row * static_cast<std::size_t>(t.height));
    for (int y = 0; y < t.height; ++y) clear(t.row(y), row);
}

void clear_space(render::painter& p, std::uint32_t space)
{
    if (space == 0) clear_black(p.target());
    else p.clear(space);
}

}  // namespace

scratch_holder::scratch_holder() : p_(std::make_unique<frame_scratch>()) {}
scratch_holder::~scratch_holder() = default;
scratch_holder::scratch_holder(const scratch_holder&) : scratch_holder() {}

void read_view_settings(view_options& v, const shell::settings& s)
{
    v.draw_per_frame = s.integer("view.draw_per_frame");
    v.draw_per_frame_equal = s.integer("view.draw_per_frame_equal");
    v.proper_times = s.flag("view.proper_times");
    v.auto_rotate = s.flag("ads.auto_rotate");
    v.auto_angle = s.flag("view.auto_angle");
    v.time_unit = s.real("view.ads_time_unit");
    v.label_scale = s.real("view.label_scale");
    int i = 0;
    for (const char* r : {"hp", "ammo", "fuel", "oxygen"}) v.tank[i++] = s.real(std::string("ads.tank_") + r);
}

view_mode next_mode(view_mode m)
{
    switch (m) {
    case view_mode::present: return view_mode::past_cone;
    case view_mode::past_cone: return view_mode::future_cone;
    case view_mode::future_cone: break;
    }
    return view_mode::present;
}

observer ship_observer(const world& w) { return {w.ship.tile, w.ship.at, w.ship_pt}; }

// A turn about the observer's own time axis changes neither its slice nor its cones (it
// commutes with R_34 and M^t), only which way is up: by heading - pi/2 the heading becomes
// pi/2 in the turned frame.
observer ship_observer(const world& w, const view_options& v)
{
    observer o = ship_observer(w);
    if (v.auto_angle) o.frame = o.frame * math::lift(spin_to(w.heading - pi / 2));
    return o;
}

bool screen_map::visible(double x, double y, double reach) const
{
    return x + reach >= 0 && y + reach >= 0 && x - reach <= width && y - reach <= height;
}

screen_map screen_of(const render::image_view& t, projection model)
{
    return {t.width / 2.0, t.height / 2.0, 0.95 * std::min(t.width, t.height) / 2.0, model, t.width, t.height};
}

body_lines lines_seen(const scene& s, const math::shift_matrix& f) { return lines_of(s.eye_wrapped * math::wrapped(f)); }

double body_time(const scene& s, const math::shift_matrix& f)
{
    math::shift_matrix a = s.eye_inverse * f;
    if (s.v.mode == view_mode::present) return math::present_crossing_time(a).value();
    auto c = math::cone_crossing(a, s.v.mode == view_mode::past_cone ? math::cone::past : math::cone::future);
    return c ? c->t.value() : -forever;
}

// In the Poincare disk a slice length l at disk radius q is (1 - q^2) / 2 * l long, in the Klein
// disk at most sqrt(1 - q^2) l (across the radius): a slice disc of radius r (small) about c
// is about R r times that many pixels in radius, R the disk radius in pixels.
double screen_size(const screen_map& m, const slice_ray& c, double r)
{
    auto [u, v] = disk_point(c, m.model);
    double q2 = u * u + v * v;
    q2 = q2 < 1 ? q2 : 1.0;  // 1 for NaN, as std::fmin(1, q2)
    return m.radius * r * (m.model == projection::klein ? std::sqrt(1 - q2) : (1 - q2) / 2);
}

// Three times that, and two pixels more: the cone views stretch bodies along their motion.
double screen_reach(const screen_map& m, const slice_ray& c, double r) { return 3 * screen_size(m, c, r) + 2; }

math::vec4 tile_point_on_slice(const math::shift_matrix& eye_inverse, const math::shift_matrix& tile,
                               const math::vec4& y)
{
    slice_ray r = cross(lines_of(math::wrapped(eye_inverse * tile)), y, view_mode::present);
    double n = std::sqrt(r.w * r.w - r.x * r.x - r.y * r.y);
    return {{r.x / n, r.y / n, 0, r.w / n}};
}

std::pair<double, double> disk_point(const math::vec4& y, projection model)
{
    double d = model == projection::klein ? y[3] : y[3] + 1;
    return {y[0] / d, y[1] / d};
}

// Nearest first by the slice distance of each tile centre from the observer (its crossing's
// x3 is cosh of that distance, sorted as it: acosh is increasing, and only the ties at the
// budget's end need the distance itself), as the reference's breadth-first walk by distance does.
namespace {

// Whether two frames hold the same bits (what a kept result computed from one of them needs):
// 18 words compared at once; a shift_matrix has no padding.
bool same_frame(const math::shift_matrix& a, const math::shift_matrix& b)
{
    static_assert(sizeof(math::shift_matrix) == 18 * sizeof(double));
    return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

const math::shift_matrix& composed_frames::of(std::size_t slot, const math::shift_matrix& tile, const math::shift_matrix& at)
{
    if (slot >= kept.size()) kept.resize(slot + 1);
    entry& e = kept[slot];
    if (!e.valid || !same_frame(e.tile, tile) || !same_frame(e.at, at)) e = {tile, at, tile * at, true};
    return e.product;
}

const std::vector<math::mat4>& wrapped_frames::of(const std::vector<tiling::placed_tile>& near)
{
    frames.resize(near.size());
    wrapped.resize(near.size());
    for (std::size_t i = 0; i < near.size(); ++i) {
        if (i < valid && same_frame(frames[i], near[i].frame)) continue;
        frames[i] = near[i].frame;
        wrapped[i] = math::wrapped(near[i].frame);
    }
    valid = near.size();
    return wrapped;
}

void tiles_in_view(const world& w, const view_options& v, const observer& eye, std::vector<std::size_t>& out,
                   std::vector<std::pair<double, std::size_t>>& by_distance, std::vector<body_lines>& lines)
{
    tiles_in_view(w.near, w, v, eye, out, by_distance, lines, nullptr);
}

void tiles_in_view(const std::vector<tiling::placed_tile>& placed, const world& w, const view_options& v,
                   const observer& eye, std::vector<std::size_t>& out,
                   std::vector<std::pair<double, std::size_t>>& by_distance, std::vector<body_lines>& lines,
                   wrapped_frames* cache)
{
    out.clear();
    lines.clear();
    const math::shift_matrix* home = tile_frame(w, eye.tile);
    if (!home) return;
    math::mat4 eye_wrapped = math::wrapped(math::inverse(*home * eye.frame));
    by_distance.clear();
    wrapped_frames own;
    const std::vector<math::mat4>& frames = (cache ? *cache : own).of(placed);
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const body_lines& b = lines.emplace_back(lines_of(eye_wrapped * frames[i]));
        by_distance.push_back({cosh_distance(cross(b, math::ads_origin, v.mode)), i});  // sorts as the distance
    }
    std::sort(by_distance.begin(), by_distance.end());
    std::size_t budget = static_cast<std::size_t>(std::max<std::int64_t>(0, v.draw_per_frame));
    std::size_t limit = budget + static_cast<std::size_t>(std::max<std::int64_t>(0, v.draw_per_frame_equal));
    std::size_t n = std::min(budget, by_distance.size());
    auto distance = [&](std::size_t k) { return std::acosh(by_distance[k].first); };
    while (n > 0 && n < by_distance.size() && n < limit && distance(n) - distance(n - 1) < 1e-4) ++n;
    for (std::size_t k = 0; k < n; ++k) out.push_back(by_distance[k].second);
}

std::vector<std::size_t> tiles_in_view(const world& w, const view_options& v, const observer& eye)
{
    std::vector<std::size_t> out;
    std::vector<std::pair<double, std::size_t>> by_distance;
    std::vector<body_lines> lines;
    tiles_in_view(w, v, eye, out, by_distance, lines);
    return out;
}

std::size_t tiles_to_draw(const world& w, const view_options& v) { return tiles_in_view(w, v, ship_observer(w, v)).size(); }

view_stats draw_view(render::painter& p, const world& w, const view_options& v, const observer& eye,
               const view_marks& marks)
{
    const render::image_view& t = p.target();
    if (!v.cleared) clear_space(p, v.space);
    frame_scratch& f = v.scratch.get();
    f.outline_points.clear();
    f.outline_ends.clear();
    const math::shift_matrix* home = tile_frame(w, eye.tile);
    // A camera may look beyond the tiles simulated around the ship.
    f.beyond.clear();
    if (home && marks.beyond) find_tiles_beyond(w, *home * eye.frame, f.beyond);
    const std::vector<tiling::placed_tile>* placed = &w.near;
    if (!f.beyond.tiles.empty()) {
        f.placed.assign(w.near.begin(), w.near.end());
        f.placed.insert(f.placed.end(), f.beyond.tiles.begin(), f.beyond.tiles.end());
        placed = &f.placed;
    }
    scene s{p, w, v, screen_of(t, v.model), {}, {}, f.points, *placed, f.beyond, f.tiles, f.near_lines, {},
            f.outline_points, f.outline_ends, f.fill, f.segments, f.shapes, f.shapes_for, f.bands, f.missile_frames};
    if (home) {
        s.eye_inverse = math::inverse(*home * eye.frame);
        s.eye_wrapped = math::wrapped(s.eye_inverse);
        tiles_in_view(*placed, w, v, eye, f.tiles, f.by_distance, f.near_lines, &f.near_wrapped);
    } else {
        f.tiles.clear(), f.near_lines.clear();
    }
    if (home) {
        draw_tiles(s);
    }
    rim(p, s.screen, f);
    if (home) {
        draw_objects(s);
        draw_marks(s, marks);
    }
    if (marks.hud) draw_hud(p, w, v, marks.status, marks.seer);
    return s.drawn;
}

void draw_world(render::painter& p, const world& w, const view_options& v)
{
    draw_view(p, w, v, ship_observer(w, v), view_marks{});
}

}  // namespace ads
