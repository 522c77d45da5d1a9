// The ship as the views draw it: the reference's hull turned to the heading, and the ghosts'
// headings read back from the recorded worldline.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "ads/camera.h"
#include "ads/game.h"
#include "ads/view_ship.h"
#include "ads_support.h"
#include "render/canvas.h"

namespace {

using input::action;
constexpr double pi = std::numbers::pi;

// Klein coordinates of a point of S.
std::pair<double, double> klein(const math::vec4& y) { return {y[0] / y[3], y[1] / y[3]}; }

TEST(AdsViewShip, TheHullIsTheReferenceOutlineTurnedToTheHeading)
{
    for (double heading : {0.0, 1.0, -2.5}) {
        std::vector<math::vec4> hull = ads::ship_hull(1, heading);
        ASSERT_EQ(hull.size(), 20u);
        for (const math::vec4& y : hull) EXPECT_NEAR(y[3] * y[3] - y[0] * y[0] - y[1] * y[1], 1, 1e-12);  // in S
        auto [nx, ny] = klein(hull[0]);  // the nose, straight ahead at 0.07
        EXPECT_NEAR(std::hypot(nx, ny), 0.0699706, 1e-9);
        EXPECT_NEAR(std::remainder(std::atan2(ny, nx) - heading, 2 * pi), 0, 1e-12);
        double widest = 0;  // the wing tips, swept back
        for (const math::vec4& y : hull) widest = std::fmax(widest, std::hypot(klein(y).first, klein(y).second));
        EXPECT_NEAR(widest, std::hypot(0.0630665, 0.0699568), 1e-9);
    }
    auto [x2, y2] = klein(ads::ship_hull(2, 0)[6]);  // creature scale 2: twice the size
    EXPECT_NEAR(x2, -2 * 0.0630665, 1e-12);
    EXPECT_NEAR(y2, 2 * 0.0699568, 1e-12);
}

// Whether the pixel at slice distance r (Klein) from the centre of a 1200x1200 frame, in
// direction `angle` on the screen (counter-clockwise from the right), has the ship's colour.
bool ship_at(const render::canvas& c, double slice_r, double angle)
{
    double radius = 0.95 * 600, d = radius * std::tanh(std::atanh(slice_r) / 2);  // on the Poincare disk
    int x = static_cast<int>(600 + d * std::cos(angle)), y = static_cast<int>(600 - d * std::sin(angle));
    return c.row(y)[x] == 0xE0E0FFu;
}

// A ship that thrust right, then up and left, seen in its own view at 1200x1200.
render::canvas ship_view(ads::game& g, const char* auto_angle)
{
    g.reset(ads_test::game_settings({{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"view.auto_angle", auto_angle}}),
            5);
    g.step(ads_test::command({action::thrust_right}));
    for (int t = 0; t < 30; ++t) g.step({});
    g.step(ads_test::command({action::thrust_up, action::thrust_left}));  // heading 3 pi / 4, less a tick
    render::canvas c(1200, 1200);
    render::painter p(c.view());
    g.draw(p);
    return c;
}

// Drawn at the centre: ahead of the centre the hull reaches 0.07, behind it only 0.057 (the
// tail), across it 0.038 (between cockpit and wings); a disc would reach the same all round.
TEST(AdsViewShip, TheShipIsDrawnWithItsOutline)
{
    ads::game g;
    render::canvas c = ship_view(g, "false");
    double h = g.state().heading;
    EXPECT_NEAR(h, 3 * pi / 4 - g.state().r.tick_time(), 1e-12);
    EXPECT_TRUE(ship_at(c, 0.03, h));
    EXPECT_TRUE(ship_at(c, 0.06, h));
    EXPECT_FALSE(ship_at(c, 0.065, h + pi));
    EXPECT_FALSE(ship_at(c, 0.065, h + pi / 2));
    EXPECT_FALSE(ship_at(c, 0.065, h - pi / 2));
    EXPECT_TRUE(ship_at(c, 0.05, h + pi));
}

// view.auto_angle: the ship's view turns so that the heading points up; the map turns with it.
TEST(AdsViewShip, AutoAngleKeepsTheHeadingUpTheScreen)
{
    ads::game turned, plain;
    render::canvas a = ship_view(turned, "true"), b = ship_view(plain, "false");
    EXPECT_TRUE(turned.view().auto_angle);
    EXPECT_FALSE(plain.view().auto_angle);
    // Turned, the hull is symmetric left and right and its swept wings are below the centre;
    // unturned (heading 3 pi / 4, up and left) its mass lies down and right.
    auto halves = [](const render::canvas& c) {
        std::array<int, 4> n{};  // left, right, up, down of the centre
        for (int y = 560; y < 640; ++y)
            for (int x = 560; x < 640; ++x)
                if (c.row(y)[x] == 0xE0E0FFu) ++n[x < 600 ? 0 : 1], ++n[y < 600 ? 2 : 3];
        return n;
    };
    std::array<int, 4> t = halves(a), u = halves(b);
    EXPECT_GT(t[0] + t[1], 500);
    EXPECT_LT(std::abs(t[0] - t[1]), (t[0] + t[1]) / 8);
    EXPECT_GT(t[3], 2 * t[2]);
    EXPECT_LT(std::abs(t[0] + t[1] - u[0] - u[1]), (u[0] + u[1]) / 20) << "the same hull, turned";
    EXPECT_GT(u[1], u[0] * 13 / 10);
    EXPECT_GT(u[3], u[2] * 13 / 10);
    // The picture turned by pi/2 - heading: pixels off the centre agree once rotated (both the
    // same simulation), up to the edges' anti-aliasing.
    double turn = pi / 2 - plain.state().heading;
    int same = 0, compared = 0;
    for (int k = 0; k < 400; ++k) {
        double r = 100 + 4 * (k % 100), angle = 2 * pi * k / 400 * 7;
        int xb = static_cast<int>(600 + r * std::cos(angle)), yb = static_cast<int>(600 - r * std::sin(angle));
        int xa = static_cast<int>(std::lround(600 + r * std::cos(angle + turn) - 0.5));
        int ya = static_cast<int>(std::lround(600 - r * std::sin(angle + turn) - 0.5));
        ++compared;
        same += a.row(ya)[xa] == b.row(yb)[xb];
    }
    EXPECT_GT(same, compared * 8 / 10);
    EXPECT_EQ(turned.state_hash(), plain.state_hash());  // a view setting only
    // A camera started from the ship's view looks as the ship does, turned.
    ads::camera cam;
    cam.start(turned.state(), turned.view());
    render::canvas c(1200, 1200);
    render::painter p(c.view());
    ads::draw_view(p, turned.state(), turned.view(), cam.eye(), {});
    int differing = 0;
    for (int y = 0; y < 1200; ++y)
        for (int x = 0; x < 1200; ++x) differing += c.row(y)[x] != a.row(y)[x];
    EXPECT_EQ(differing, 0);
}

// Each record after a thrust holds the heading the thrust gave, read back from the worldline;
// coasting, it turns with the map (or stays, with auto-rotate).
void check_headings(bool auto_rotate)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"ads.rock_density", "0"}, {"ads.auto_rotate", auto_rotate ? "true" : "false"}}), 7);
    const ads::world& w = g.state();
    double dt = w.r.tick_time();
    std::vector<double> given = {0};  // the heading each record was made with
    auto run = [&](const input::tick_command& c, int ticks) {
        for (int t = 0; t < ticks; ++t) {
            std::size_t before = w.history.size();
            g.step(c);
            if (w.history.size() > before) given.push_back(w.heading + (auto_rotate ? 0 : dt));
        }
    };
    run(ads_test::command({action::thrust_right}), 20);
    run({}, 200);
    run(ads_test::command({action::thrust_up, action::thrust_left}), 15);
    run({}, 300);
    run(ads_test::command({}, 0.3, -0.8), 25);
    run({}, 100);
    ASSERT_EQ(w.history.size(), given.size());
    ASSERT_EQ(given.size(), 61u);
    int known = 0;
    for (std::size_t k = 0; k < given.size(); ++k) {
        std::optional<double> h = ads::heading_at_record(w, k);
        if (!h) continue;
        ++known;
        EXPECT_NEAR(std::remainder(*h - given[k], 2 * pi), 0, 1e-9) << k;
    }
    EXPECT_GE(known, 55);
    // 1.5 after the last record: what the ship's own heading is 1.5 - (its age) earlier.
    std::size_t last = w.history.size() - 1;
    double age = w.ship_pt - w.history[last].pt;
    EXPECT_NEAR(std::remainder(ads::heading_after_record(w, last, age) - w.heading, 2 * pi), 0, 1e-9);
    EXPECT_NEAR(std::remainder(ads::heading_after_record(w, last, 1.5) - given[last] + (auto_rotate ? 0 : 1.5), 2 * pi),
                0, 1e-9);
}

TEST(AdsViewShip, GhostsHaveTheHeadingOfTheirTime) { check_headings(false); }
TEST(AdsViewShip, GhostsHaveTheHeadingOfTheirTimeWhenTheShipAutoRotates) { check_headings(true); }

}  // namespace
