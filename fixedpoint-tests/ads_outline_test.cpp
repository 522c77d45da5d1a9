// Outline collisions (collide_shape.h): the shapes' pieces, the fibre map, a point entering an
// outline's tube, and two outlines' first contact against a sampling oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "ads/collide.h"
#include "ads/collide_shape.h"
#include "ads/world.h"
#include "ads_outline_oracle.h"
#include "ads_support.h"

namespace {

constexpr double pi = std::numbers::pi;

std::pair<double, double> klein(const math::vec4& y) { return {y[0] / y[3], y[1] / y[3]}; }

double area(const std::vector<math::vec4>& poly)
{
    double a = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        auto [x0, y0] = klein(poly[i]);
        auto [x1, y1] = klein(poly[(i + 1) % poly.size()]);
        a += x0 * y1 - x1 * y0;
    }
    return a / 2;
}

void expect_pieces_tile_the_outline(const ads::outline& o, const char* name)
{
    double total = 0;
    for (const std::vector<math::vec4>& piece : o.pieces) {
        for (std::size_t i = 0; i < piece.size(); ++i) {  // convex, counter-clockwise
            auto [ax, ay] = klein(piece[i]);
            auto [bx, by] = klein(piece[(i + 1) % piece.size()]);
            auto [cx, cy] = klein(piece[(i + 2) % piece.size()]);
            EXPECT_GT((bx - ax) * (cy - by) - (by - ay) * (cx - bx), 1e-7) << name;
        }
        total += area(piece);
    }
    EXPECT_NEAR(total, area(o.points), 1e-12) << name;  // with convex pieces inside: no overlap, no gap
    EXPECT_GT(area(o.points), 0) << name;
    // Each piece's base half-planes hold its other corners.
    ads::outline_tube t = ads::tube_of(o);
    for (std::size_t p = 0; p < o.pieces.size(); ++p)
        for (const ads::base_point& n : t.pieces[p])
            for (const math::vec4& y : o.pieces[p]) {
                ads::base_point b = ads::fibre_of(y);
                EXPECT_GT(n[0] * b[0] + n[1] * b[1] - n[2] * b[2], -1e-12) << name;
            }
}

TEST(AdsOutline, ThePiecesAreConvexAndFillTheOutline)
{
    expect_pieces_tile_the_outline(ads::ship_outline(1), "ship");
    expect_pieces_tile_the_outline(ads::ship_outline(2), "ship at scale 2");
    expect_pieces_tile_the_outline(ads::rock_outline(0.11), "rock");
    expect_pieces_tile_the_outline(ads::turret_outline(0.15), "turret");
    EXPECT_EQ(ads::ship_outline(1).points.size(), 20u);
    EXPECT_NEAR(ads::tube_of(ads::ship_outline(1)).circumradius, std::atanh(std::hypot(0.0630665, 0.0699568)), 1e-9);
}

TEST(AdsOutline, TheFibreIsTheBasePointOfTheOrbit)
{
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> u(-3, 3), r(0, 2);
    for (int i = 0; i < 100; ++i) {
        double d = r(g), a = u(g);
        math::vec4 y = ads_test::slice_point(d, a);
        ads::base_point b = ads::fibre_of(y);
        EXPECT_NEAR(b[2], std::cosh(2 * d), 1e-9 * std::cosh(2 * d));
        EXPECT_NEAR(b[0], std::sinh(2 * d) * std::cos(a), 1e-9 * std::cosh(2 * d));
        math::vec4 x = math::wrapped(math::lift(math::boost(0, 2, r(g)))) * y;  // any point of AdS
        ads::base_point bx = ads::fibre_of(x), bm = ads::fibre_of(math::time_rotation(u(g)) * x);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(bx[k], bm[k], 1e-9 * bx[2]);
        EXPECT_NEAR(bx[0] * bx[0] + bx[1] * bx[1] - bx[2] * bx[2], -1, 1e-9 * bx[2] * bx[2]);
    }
}

math::shift_matrix random_body_frame(std::mt19937_64& g, double spread, double rapidity, double meet)
{
    std::uniform_real_distribution<double> angle(0, 2 * pi), dist(0, spread), rap(0, rapidity);
    return math::lift(math::left_translation(ads_test::slice_point(dist(g), angle(g)))) * math::time_shift(meet) *
           math::lift(ads::spin_to(angle(g)) * math::boost(0, 2, rap(g))) * math::time_shift(-angle(g) / 10);
}

// A point (a geodesic of rapidity up to 3 through a point near the body) entering a rock's and
// the hull's tube, against the oracle's membership scanned in steps of 1e-4 and bisected.
TEST(AdsOutline, APointEntersTheTubeWhereTheOracleSays)
{
    std::mt19937_64 g(11);
    int hits = 0, misses = 0;
    for (int i = 0; i < 400; ++i) {
        ads::outline o = i % 2 ? ads::rock_outline(0.11) : ads::ship_outline(1);
        ads_test::oracle_body oracle(o, 1);
        ads::outline_tube tube = ads::tube_of(o);
        math::mat4 path = math::wrapped(random_body_frame(g, 0.2, 3, 0.3));
        auto inside = [&](double s) { return oracle.holds(std::cos(s) * path.column(3) + std::sin(s) * path.column(2)); };
        std::optional<double> scanned;
        for (double s = 0; s < 1 && !scanned; s += 1e-4) {
            if (!inside(s + 1e-4)) continue;
            double a = s, b = s + 1e-4;
            for (int k = 0; k < 50; ++k) (inside((a + b) / 2) ? b : a) = (a + b) / 2;
            scanned = inside(0) ? 0 : b;
        }
        auto found = ads::first_entry(tube, path, 0, 0, 1);
        ASSERT_EQ(found.has_value(), scanned.has_value()) << i;
        if (!found) {
            ++misses;
            continue;
        }
        ++hits;
        EXPECT_NEAR(*found, *scanned, 1e-9) << i;
    }
    EXPECT_GT(hits, 50);
    EXPECT_GT(misses, 50);
}

// The hull (at rest or moving at rapidity up to 1, any heading) against rocks and turrets
// moving at rapidity up to 2 through points near it: the first contact (broad phase, then the
// corners both ways) against the oracle's first overlap in the hull's slices, both outcomes.
TEST(AdsOutline, TwoOutlinesFirstTouchWhereTheOracleFindsTheFirstOverlap)
{
    std::mt19937_64 g(5);
    ads::outline ship = ads::ship_outline(1);
    ads::outline_tube ship_tube = ads::tube_of(ship);
    ads_test::oracle_body ship_oracle(ship, 8);
    int hits = 0, misses = 0;
    double worst = 0;
    for (int i = 0; i < 300; ++i) {
        double radius = i % 2 ? 0.15 : 0.11;
        ads::outline body = i % 2 ? ads::turret_outline(radius) : ads::rock_outline(radius);
        ads::outline_tube body_tube = ads::tube_of(body);
        ads_test::oracle_body body_oracle(body, 8);
        math::shift_matrix f = random_body_frame(g, 0.1, 1, 0.5), a = random_body_frame(g, 0.3, 2, 0.5);
        const double lo = 0, hi = 1;
        math::mat4 k = math::wrapped(math::inverse(a) * f);
        std::optional<ads::outline_contact> found;
        if (auto start = ads::broad_start(k, body_tube.cosh_r, ship_tube.sinh_r, lo, hi))
            found = ads::first_outline_contact(f, ship_tube, a, body_tube, *start, hi);
        double reach = 1.5 * (ship_tube.circumradius + radius) + 0.02;
        auto oracle = ads_test::first_overlap(math::wrapped(f), ship_oracle, math::wrapped(a), body_oracle, reach, lo, hi, 2e-4);
        ASSERT_EQ(found.has_value(), oracle.has_value()) << i;
        if (!found) {
            ++misses;
            continue;
        }
        ++hits;
        worst = std::fmax(worst, std::fabs(found->u - *oracle));
        EXPECT_NEAR(found->u, *oracle, 1e-7) << i;
        // The body's time is that of the touching event on the body's worldline.
        EXPECT_TRUE(std::isfinite(found->body_time));
    }
    std::printf("outline pairs: %d hits, %d misses, largest difference from the oracle %.3g\n", hits, misses, worst);
    EXPECT_GT(hits, 50);
    EXPECT_GT(misses, 50);
}

}  // namespace
