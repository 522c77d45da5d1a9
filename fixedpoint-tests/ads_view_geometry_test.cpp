// The AdS views against the math core: every drawn point is where its worldline meets the
// observer's slice or cone, the Klein view shows the tiles as regular heptagons, and the
// light-cone views show what light brings.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "ads/view.h"
#include "ads_support.h"
#include "math/crossing.h"

namespace {

constexpr double pi = std::numbers::pi;

math::vec4 normalised(const ads::slice_ray& r)
{
    double n = std::sqrt(r.w * r.w - r.x * r.x - r.y * r.y);
    return {{r.x / n, r.y / n, 0, r.w / n}};
}

// The event as a point of R^4, carried to S along the observer's own time flow R_34.
math::vec4 seen(const math::shift_point& e)
{
    math::vec4 p = math::wrapped(e);
    return {{p[0], p[1], 0, std::hypot(p[2], p[3])}};
}

void expect_near(const math::vec4& a, const math::vec4& b, double tol)
{
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], tol * std::fmax(1.0, std::fabs(b[i]))) << i;
}

// Frames of every kind: turns, boosts up to rapidity 3 (missiles), slides up to 2.5 along S,
// and time shifts of many turns of the cover.
math::shift_matrix random_frame(std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> u(0, 1);
    math::vec4 y = ads_test::slice_point(2.5 * u(rng), 2 * pi * u(rng));
    return math::time_shift(100 * (u(rng) - 0.5)) * math::lift(math::slice_translation(y)) *
           math::lift(math::rotation(0, 1, 2 * pi * u(rng)) * math::boost(0, 2, 3 * u(rng)) *
                      math::rotation(0, 1, 2 * pi * u(rng)));
}

TEST(AdsViewGeometry, EveryBodyPointIsWhereItsWorldlineMeetsTheSliceOrCone)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int n = 0; n < 300; ++n) {
        math::shift_matrix a = random_frame(rng);
        ads::body_lines lines = ads::lines_of(math::wrapped(a));
        math::vec4 y = ads_test::slice_point(0.4 * u(rng), 2 * pi * u(rng));
        math::shift_matrix point = a * math::lift(math::left_translation(y));
        math::crossing now = math::present_crossing(point);
        expect_near(normalised(ads::cross(lines, y, ads::view_mode::present)), now.event.y, 1e-9);
        double wrapped_t = std::remainder(now.t.value(), 2 * pi);
        EXPECT_NEAR(std::remainder(ads::present_time(lines, y) - wrapped_t, 2 * pi), 0, 1e-9);
        for (auto [mode, which] : {std::pair{ads::view_mode::past_cone, math::cone::past},
                                   {ads::view_mode::future_cone, math::cone::future}}) {
            auto c = math::cone_crossing(point, which);
            ASSERT_TRUE(c.has_value());
            expect_near(normalised(ads::cross(lines, y, mode)), seen(c->event), 1e-8);
        }
    }
}

TEST(AdsViewGeometry, DiskCoordinatesOfRaysAreThoseOfTheirPoints)
{
    for (double r : {0.0, 0.3, 1.7, 4.0})
        for (double scale : {1.0, 0.01, 250.0}) {
            math::vec4 y = ads_test::slice_point(r, 0.7);
            ads::slice_ray ray{scale * y[0], scale * y[1], scale * y[3]};
            for (ads::projection m : {ads::projection::poincare, ads::projection::klein}) {
                auto [u, v] = ads::disk_point(ray, m);
                auto [pu, pv] = ads::disk_point(y, m);
                EXPECT_NEAR(u, pu, 1e-12);
                EXPECT_NEAR(v, pv, 1e-12);
            }
        }
}

// The Klein disk of S is the Poincare disk of the H^2 the map tiles (a point of S at distance
// r stands for the H^2 point at 2r, and tanh r is both): hyperbolic circles are Euclidean
// circles there, so each tile's corners are concyclic for a ship at rest. In the Poincare view
// of S the map co-moves with M^t and the far tiles are contracted: not concyclic.
double concyclic_error(const std::vector<std::pair<double, double>>& p)
{
    auto [ax, ay] = p[0];
    auto [bx, by] = p[2];
    auto [cx, cy] = p[4];
    double d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
    double ux = ((ax * ax + ay * ay) * (by - cy) + (bx * bx + by * by) * (cy - ay) + (cx * cx + cy * cy) * (ay - by)) / d;
    double uy = ((ax * ax + ay * ay) * (cx - bx) + (bx * bx + by * by) * (ax - cx) + (cx * cx + cy * cy) * (bx - ax)) / d;
    double r = std::hypot(ax - ux, ay - uy), worst = 0;
    for (auto [x, y] : p) worst = std::fmax(worst, std::fabs(std::hypot(x - ux, y - uy) - r) / r);
    return worst;
}

TEST(AdsViewGeometry, TheKleinViewShowsEveryTileAsARegularHeptagon)
{
    ads::world w;
    ads_test::start(w);
    ads::view_options v;
    std::vector<std::size_t> tiles = ads::tiles_in_view(w, v, ads::ship_observer(w));
    ASSERT_GE(tiles.size(), 200u);
    math::shift_matrix eye = math::inverse(w.ship.at);
    double worst_klein = 0, worst_poincare = 0;
    for (std::size_t i : tiles) {
        std::vector<std::pair<double, double>> klein, poincare;
        for (const math::vec4& c : ads::tile_corners()) {
            math::vec4 y = ads::tile_point_on_slice(eye, w.near[i].frame, c);
            klein.push_back(ads::disk_point(y, ads::projection::klein));
            poincare.push_back(ads::disk_point(y, ads::projection::poincare));
        }
        worst_klein = std::fmax(worst_klein, concyclic_error(klein));
        if (w.near[i].steps >= 2) worst_poincare = std::fmax(worst_poincare, concyclic_error(poincare));
    }
    EXPECT_LT(worst_klein, 1e-9);
    EXPECT_GT(worst_poincare, 1e-3);
}

// Seen by a ship at rest, the map turns at 1 radian per unit of time (M^t = R^t_34 R^t_12):
// light from a tile centre at slice distance r left it gd(r) = atan(sinh r) earlier, so the
// past cone shows it at the same distance, turned back by gd(r); the future cone turned on.
// (The test fails for a view that swaps the cones or ignores the light's travel time.)
TEST(AdsViewGeometry, ThePastConeShowsTheMapAsLightLeftIt)
{
    ads::world w;
    ads_test::start(w);
    math::mat4 eye = math::wrapped(math::inverse(w.ship.at));
    int checked = 0;
    for (const tiling::placed_tile& t : w.near) {
        if (t.steps == 0) continue;
        ads::body_lines lines = ads::lines_of(eye * math::wrapped(t.frame));
        math::vec4 now = normalised(ads::cross(lines, math::ads_origin, ads::view_mode::present));
        double r = std::acosh(now[3]), angle = std::atan2(now[1], now[0]);
        double turned[2];
        int k = 0;
        for (ads::view_mode m : {ads::view_mode::past_cone, ads::view_mode::future_cone}) {
            math::vec4 y = normalised(ads::cross(lines, math::ads_origin, m));
            EXPECT_NEAR(std::acosh(y[3]), r, 1e-9);
            turned[k++] = std::remainder(std::atan2(y[1], y[0]) - angle, 2 * pi);
        }
        // M^t turns directions by -t (clockwise from +y1 towards -y2): earlier, the map stood
        // turned the other way.
        EXPECT_NEAR(turned[0], std::atan(std::sinh(r)), 1e-9);
        EXPECT_NEAR(turned[1], -std::atan(std::sinh(r)), 1e-9);
        ++checked;
    }
    EXPECT_GT(checked, 200);
}

// What the past-cone view shows of a coasting body is an event that light connects to the
// ship: a light ray sent from it towards the ship meets the ship's present slice at the ship.
TEST(AdsViewGeometry, ThePastConeViewOfACoastingRockIsWhereLightReachesTheShip)
{
    std::mt19937_64 rng(3);
    for (int n = 0; n < 100; ++n) {
        math::shift_matrix rock = random_frame(rng);
        auto c = math::cone_crossing(rock, math::cone::past);
        ASSERT_TRUE(c.has_value());
        math::vec4 drawn = normalised(ads::cross(ads::lines_of(math::wrapped(rock)), math::ads_origin, ads::view_mode::past_cone));
        expect_near(drawn, seen(c->event), 1e-8);
        // The ray from the event towards O: in the event's own frame O is on its future cone.
        math::shift_matrix at = math::frame_at(c->event);
        math::shift_point o = math::inverse(at) * math::shift_point{};
        math::vec4 q = math::wrapped(o);
        math::shift_matrix ray = at * math::lift(ads::spin_to(std::atan2(q[1], q[0])));
        auto hit = math::light_crossing(ray);
        ASSERT_TRUE(hit.has_value());
        EXPECT_NEAR(hit->event.y[0], 0, 1e-8);
        EXPECT_NEAR(hit->event.y[1], 0, 1e-8);
        EXPECT_NEAR(hit->event.h.value(), 0, 1e-8);
        EXPECT_GT(hit->t.value(), 0);  // future-directed: the light goes from the rock to the ship
    }
}

TEST(AdsViewGeometry, TheDrawBudgetTakesTheNearestTilesAndTheTies)
{
    ads::world w;
    ads_test::start(w);
    ads::view_options v;
    v.draw_per_frame = 30;
    v.draw_per_frame_equal = 0;
    EXPECT_EQ(ads::tiles_in_view(w, v, ads::ship_observer(w)).size(), 30u);
    v.draw_per_frame_equal = 100;
    std::vector<std::size_t> tiles = ads::tiles_in_view(w, v, ads::ship_observer(w));
    // The ship at the origin tile's centre: 1 + 7 + 21 tiles, then ring 3's nearest ties.
    EXPECT_GE(tiles.size(), 30u);
    EXPECT_LE(tiles.size(), 130u);
    int last_steps = 0;
    for (std::size_t i : tiles) {
        EXPECT_GE(w.near[i].steps, last_steps);
        last_steps = w.near[i].steps;
    }
    v.draw_per_frame = 0;
    EXPECT_TRUE(ads::tiles_in_view(w, v, ads::ship_observer(w)).empty());
}

}  // namespace
