// dS view: per-vertex projection, back-face culling, and a headless frame of the game.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string_view>

#include "ds/draw.h"
#include "ds/game.h"
#include "ds/spans.h"
#include "ds/view.h"
#include "ds/waves.h"
#include "../platform/png.h"
#include "shell/game_settings.h"

using namespace ds;

namespace {

bool yellowish(std::uint32_t px)
{
    int r = (px >> 16) & 255, g = (px >> 8) & 255, b = px & 255;
    return r > 200 && g > 150 && b < 80;
}

}  // namespace

// An object at rest at the ship's position: vertex (vx, vy) is R_13(vx) R_23(vy) O =
// (sin vx cos vy, sin vy, cos vx cos vy, 0), drawn at (x0, x1) / (1 + x2), facing front.
TEST(DsView, ShapeAtTheCentreProjectsInClosedForm)
{
    auto disc = disc_shape(0.1, 24);
    shape sh = make_shape(disc, 1);
    std::vector<flat> out;
    ASSERT_TRUE(project_shape(math::mat4::identity(), sh, slice::present, out));
    for (std::size_t i = 0; i < disc.size(); ++i) {
        double vx = disc[i].x, vy = disc[i].y, den = 1 + std::cos(vx) * std::cos(vy);
        EXPECT_NEAR(out[i].x, std::sin(vx) * std::cos(vy) / den, 1e-12);
        EXPECT_NEAR(out[i].y, std::sin(vy) / den, 1e-12);
    }
    // Mirrored (a reflection x0 -> -x0), the image is back-facing and culled.
    math::mat4 mirror = math::mat4::identity();
    mirror[0][0] = -1;
    EXPECT_FALSE(project_shape(mirror, sh, slice::present, out));
}

// A fast object is drawn Lorentz-contracted along its motion: each vertex on its own geodesic.
TEST(DsView, MovingShapeIsContractedAlongItsMotion)
{
    shape sh = make_shape(disc_shape(0.1, 24), 1);
    std::vector<flat> out;
    ASSERT_TRUE(project_shape(math::boost(0, 3, 1.5), sh, slice::present, out));
    double wx = 0, wy = 0;
    for (const flat& f : out) wx = std::fmax(wx, std::fabs(f.x)), wy = std::fmax(wy, std::fabs(f.y));
    EXPECT_NEAR(wx / wy, 1 / std::cosh(1.5), 0.02);
}

// A headless frame of a new game: the yellow star where the ship sees it (0.2 to its left),
// and nothing yellow far from it; saved as build/ds_present.png.
TEST(DsView, HeadlessFrameShowsTheStarBesideTheShip)
{
    shell::settings s;
    shell::define_game_settings(s);
    auto g = make_game();
    g->reset(s, 7);
    for (int i = 0; i < 240; ++i) g->step({});
    auto* d = dynamic_cast<shell::drawable*>(g.get());
    ASSERT_TRUE(d);
    render::canvas frame(640, 480);
    render::painter p(frame.view());
    d->draw(p);
    const world& w = static_cast<game*>(g.get())->state();
    auto star = math::ds_slice_crossing(relative_to_ship(w, math::mat4::identity(), w.ship.tb));
    ASSERT_TRUE(star);
    auto f = stereographic(star->event);
    double r = 0.95 * 240, cx = 320 + r * f->x, cy = 240 - r * f->y;
    EXPECT_LT(cx, 320 - 15);  // the star is to the left of the ship
    int near = 0, far = 0;
    for (int y = 60; y < 470; ++y)
        for (int x = 0; x < 640; ++x) {
            if (!yellowish(frame.row(y)[x])) continue;
            (std::hypot(x + 0.5 - cx, y + 0.5 - cy) < 16 ? near : far) += 1;
        }
    EXPECT_GT(near, 40);
    EXPECT_EQ(far, 0);
    std::string error;
    EXPECT_TRUE(platform::write_png("build/ds_present.png", frame.view(), error)) << error;
}

namespace {

double coverage(const render::canvas& c)
{
    double sum = 0;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) sum += (c.row(y)[x] & 255) / 255.0;
    return sum;
}

}  // namespace

// Bullets are drawn as pixel runs: a circle and an ellipse cover their areas, and a fast
// bullet's image (the ellipse through four vertices on their own geodesics) spans what the full
// 24-vertex per-vertex polygon spans.
TEST(DsView, BulletRunsCoverTheirShapes)
{
    const double pi = std::acos(-1.0);
    render::canvas c(120, 100);
    render::painter p(c.view());
    p.clear(0);
    fill_ellipse(p, 50.3, 40.7, 20, 0, 0, 20, {0xFFFFFF, 255});
    EXPECT_NEAR(coverage(c), pi * 400, 0.01 * pi * 400);
    p.clear(0);
    fill_ellipse(p, 60, 50, 30, 10, -5, 12, {0xFFFFFF, 255});
    EXPECT_NEAR(coverage(c), pi * 410, 0.015 * pi * 410);
    p.clear(0);
    fill_ring(p, 60, 50, 30, 31, {0xFFFFFF, 255});
    EXPECT_NEAR(coverage(c), pi * (31 * 31 - 30 * 30), 0.05 * pi * 61);

    // One bullet 0.3 to the ship's right, moving up at rapidity 2: drawn contracted.
    params prm;
    world w = new_world(prm, 1);
    w.objects.clear();
    object o;
    o.T = math::rotation(0, 2, prm.start_offset + 0.3) * math::boost(1, 3, 2.0);
    w.objects.push_back(o);
    render::canvas frame(640, 480);
    render::painter fp(frame.view());
    draw_view(fp, w, prm, {}, {w.ship, true});
    int x0 = 640, x1 = -1, y0 = 480, y1 = -1;
    for (int y = 100; y < 400; ++y)
        for (int x = 340; x < 640; ++x)
            if ((frame.row(y)[x] & 255) > 127 && (frame.row(y)[x] >> 16 & 255) > 127) {
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
    std::vector<flat> poly;
    ASSERT_TRUE(project_shape(relative_to_ship(w, o.T, o.tb), make_shape(disc_shape(prm.bullet_radius, 24), 1),
                              slice::present, poly));
    double r = 0.95 * 240, px0 = 1e9, px1 = -1e9, py0 = 1e9, py1 = -1e9;
    for (const flat& f : poly) {
        px0 = std::min(px0, 320 + r * f.x), px1 = std::max(px1, 320 + r * f.x);
        py0 = std::min(py0, 240 - r * f.y), py1 = std::max(py1, 240 - r * f.y);
    }
    EXPECT_NEAR(x0, px0, 1.5);
    EXPECT_NEAR(x1 + 1, px1, 1.5);
    EXPECT_NEAR(y0, py0, 1.5);
    EXPECT_NEAR(y1 + 1, py1, 1.5);
    EXPECT_LT((py1 - py0) * 2.5, px1 - px0);  // contracted along its motion (y), cosh 2 = 3.76
}

// Hairlines (ellipses whose rows are all narrower than a pixel: bullets contracted by their
// speed, most of a heavy frame) go a branch-free way of their own; their pixels are those of the
// general row loop exactly, for every direction, length, width and sub-pixel position, opaque and
// translucent, blended over a background that is not black; and they cover their areas.
TEST(DsView, HairlinesAreTheRowLoopsPixels)
{
    const double pi = std::acos(-1.0);
    std::mt19937 gen(77);
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (gen() / 4294967296.0); };
    render::canvas fast(200, 160), rows(200, 160);
    for (int y = 0; y < 160; ++y)
        for (int x = 0; x < 200; ++x) fast.row(y)[x] = rows.row(y)[x] = static_cast<std::uint32_t>(gen()) & 0xFFFFFFu;
    render::painter pf(fast.view()), pr(rows.view());
    int hairlines = 0;
    for (int i = 0; i < 400; ++i) {
        double len = uniform(0.5, 60), wid = uniform(0.005, 0.5), th = uniform(0, 2 * pi), skew = uniform(-0.5, 0.5);
        double ax = len * std::cos(th), ay = len * std::sin(th);
        double bx = -wid * std::sin(th) + skew * wid * std::cos(th), by = wid * std::cos(th) + skew * wid * std::sin(th);
        double cx = uniform(-10, 210), cy = uniform(-10, 170);
        render::colour c{static_cast<std::uint32_t>(gen()) & 0xFFFFFFu, static_cast<std::uint8_t>(i % 2 ? 255 : 140)};
        double det = ax * by - ay * bx, n11 = (ay * ay + by * by) / (det * det);
        double reach_x = std::hypot(ax, bx);
        hairlines += n11 > 4 && cx - reach_x >= 1 && cx + reach_x <= 199 ? 1 : 0;  // inside the columns
        fill_ellipse(pf, cx, cy, ax, ay, bx, by, c);
        fill_ellipse_by_rows(pr, cx, cy, ax, ay, bx, by, c);
    }
    EXPECT_GT(hairlines, 150);  // and the others, near-horizontal or clipped
    int differ = 0;
    for (int y = 0; y < 160; ++y)
        for (int x = 0; x < 200; ++x) differ += fast.row(y)[x] != rows.row(y)[x] ? 1 : 0;
    EXPECT_EQ(differ, 0);

    // A hairline 40 px long and 0.1 px wide at 30 degrees covers its area, 4 pi.
    render::canvas one(120, 100);
    render::painter po(one.view());
    po.clear(0);
    double s30 = 0.5, c30 = std::sqrt(0.75);
    fill_ellipse(po, 60.3, 50.6, 40 * c30, 40 * s30, -0.1 * s30, 0.1 * c30, {0xFFFFFF, 255});
    EXPECT_NEAR(coverage(one), 4 * pi, 0.05 * 4 * pi);
}

// The game draws over the frame background the shell starts every frame from (the screen's
// last copy leaves it in the canvas) and does not clear it again; draw_view left to itself
// clears to its colour of space.
TEST(DsView, TheGameDrawsOverTheFrameBackground)
{
    shell::settings s;
    shell::define_game_settings(s);
    ASSERT_EQ(s.set("view.ds_texture", "off"), "");
    auto g = make_game();
    g->reset(s, 7);
    render::canvas frame(320, 240);
    render::painter p(frame.view());
    p.clear(shell::frame_background);
    frame.row(239)[319] = 0x123456;  // far from everything drawn: left as it is
    dynamic_cast<shell::drawable*>(g.get())->draw(p);
    EXPECT_EQ(frame.row(239)[319], 0x123456u);
    EXPECT_EQ(frame.row(235)[4], shell::frame_background);
    int yellow = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) yellow += yellowish(frame.row(y)[x]) ? 1 : 0;
    EXPECT_GT(yellow, 10);  // the star

    const world& w = static_cast<game*>(g.get())->state();
    view_options v;
    v.space = 0x203040;
    draw_view(p, w, {}, v, {w.ship, true});
    EXPECT_EQ(frame.row(239)[319], 0x203040u);
}

namespace {

// What one bullet 0.3 to the ship's right, moving right at `rapidity`, adds to a present-slice
// frame (its channel sum over 255 around it), and whether it changes any pixel at all.
std::pair<double, bool> drawn_bullet(double rapidity)
{
    params prm;
    world w = new_world(prm, 1);
    w.objects.clear();
    auto frame_of = [&](bool with_bullet) {
        world v = w;
        if (with_bullet) {
            object o;
            o.T = math::rotation(0, 2, prm.start_offset + 0.3) * math::boost(0, 3, rapidity);
            v.objects.push_back(o);
        }
        render::canvas frame(640, 480);
        render::painter p(frame.view());
        draw_view(p, v, prm, {}, {v.ship, true});
        return frame;
    };
    render::canvas with = frame_of(true), without = frame_of(false);
    double added = 0;
    bool changed = false;
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 640; ++x) {
            changed |= with.row(y)[x] != without.row(y)[x];
            if (x >= 340 && x < 500) added += ((with.row(y)[x] & 255) - (without.row(y)[x] & 255)) / 255.0;
        }
    return {added, changed};
}

}  // namespace

// A moving bullet's image is contracted along its motion by its Lorentz factor against the
// observer: it covers pi rad^2 / gamma. At rapidity 4 it is a hairline (under a pixel wide) of
// that area; at rapidity 28 (gamma 7e11, as far in star time near the horizon) its area is a
// tiny fraction of a pixel and it changes no pixel at all.
TEST(DsView, ContractedBulletsCoverTheirArea)
{
    auto [at_rest, rest_changed] = drawn_bullet(0);
    ASSERT_TRUE(rest_changed);
    ASSERT_GT(at_rest, 200);  // a disc of radius about 10 px
    for (double r : {2.0, 4.0, 6.0}) {
        auto [area, changed] = drawn_bullet(r);
        EXPECT_TRUE(changed);
        EXPECT_NEAR(area, at_rest / std::cosh(r), 0.1 * at_rest / std::cosh(r)) << "rapidity " << r;
    }
    auto [far, far_changed] = drawn_bullet(28);
    EXPECT_FALSE(far_changed);
    EXPECT_EQ(far, 0);
}

// A static starry field 29.5 units of star time ahead of the ship: its bullets cross the ship's
// present slice near the horizon, on the screen, contracted by gamma ~ 1e12 to images a tiny
// fraction of a pixel in area. They change no pixel (the width the four vertex images would
// give them there is round-off of products with cosh 29.5 ~ 3e12, up to a tenth of a pixel).
TEST(DsView, BulletsContractedToNothingChangeNoPixel)
{
    params prm;
    world w = new_world(prm, 1);
    w.objects.clear();
    w.pickup_cursor = 1e9;
    const pattern* field = nullptr;
    for (const pattern& p : default_patterns())
        if (std::string_view(p.name) == "static starry field") field = &p;
    ASSERT_TRUE(field);
    shell::rng r(5, shell::gameplay_stream);
    emit(*field, 0, w.ship.tb + 29.5, 1, r, w.objects);
    int on_screen = 0;
    for (const object& o : w.objects) {
        auto x = math::ds_slice_crossing(relative_to_ship(w, o.T, o.tb));
        auto f = x ? stereographic(x->event) : std::nullopt;
        on_screen += in_window(o, w.ship.tb) && f && std::fabs(f->x) < 1.3 && std::fabs(f->y) < 1 ? 1 : 0;
    }
    EXPECT_GT(on_screen, 20);
    world empty = w;
    empty.objects.clear();
    render::canvas with(640, 480), without(640, 480);
    render::painter pw(with.view()), po(without.view());
    draw_view(pw, w, prm, {}, {w.ship, true});
    draw_view(po, empty, prm, {}, {empty.ship, true});
    int changed = 0;
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 640; ++x) changed += with.row(y)[x] != without.row(y)[x] ? 1 : 0;
    EXPECT_EQ(changed, 0);
}
