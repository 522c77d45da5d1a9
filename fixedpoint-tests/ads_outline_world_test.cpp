// The ship collides by its hull: a rock through a wing tip (beyond the old disk of 0.07) crashes
// it, one past the gap between the nose and a wing (inside that disk) does not, and an enemy
// missile likewise; the same at 30, 60 and 240 ticks per second. A player's missile meets a
// rock by its drawn outline, not by the disk about it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "ads/collide.h"
#include "ads/world.h"
#include "ads_outline_oracle.h"
#include "ads_support.h"
#include "math/crossing.h"

namespace {

constexpr double pi = std::numbers::pi;
const double wing_tip = std::atan2(0.0699568, -0.0630665);  // its direction from the centre

// A body whose centre passes the static point at slice distance d and angle `angle` at time
// angle 0.3 (its own time 0.3), moving at rapidity v in direction `heading`: the ship at rest
// at the origin meets it about its proper time 0.3.
math::shift_matrix passing(double d, double angle, double heading, double v)
{
    const double meet = 0.3;
    return math::lift(math::left_translation(ads_test::slice_point(d, angle))) * math::time_shift(meet) *
           math::lift(ads::spin_to(heading) * math::boost(0, 2, v)) * math::time_shift(-meet);
}

struct run {
    std::vector<ads::event> events;
};

run fly_past(const math::shift_matrix& body, ads::kind what, const char* rate)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"game.tick_rate", rate}});
    if (what == ads::kind::rock) {
        ads_test::place_rock(w, body);
    } else if (what == ads::kind::resource) {
        ads::object r;
        r.what = ads::kind::resource;
        r.holds = ads::content::fuel;
        r.where = {tiling::origin_tile, body};
        ads::add_object(w, r);
        ads::refresh_near(w);
    } else {
        ads::object m;
        m.what = ads::kind::turret_missile;
        m.where = {tiling::origin_tile, body};
        m.s_at = math::present_crossing(body).t.value();  // where the ship's present slice meets it
        m.life_start = m.s_at;
        m.life_end = m.s_at + pi;
        w.flying.push_back(ads::add_object(w, m));
    }
    while (w.ship_pt < 1 && w.events.empty()) ads::step(w, {});
    return {w.events};
}

// The old disk test (the ship's centre against the body's disk grown by 0.07) on [0, 1].
bool old_disk_hits(const math::shift_matrix& body, double radius)
{
    return ads::first_contact(math::wrapped(math::inverse(body)), radius + 0.07, 0, 1).has_value();
}

TEST(AdsOutlineWorld, ARockThroughAWingTipCrashesTheShipAtTheOraclesTime)
{
    for (double side : {1.0, -1.0}) {
        // Its centre passes 0.185 from the ship's: its outline (0.094 to 0.11 from its centre)
        // reaches the wing tip (0.094 out), not the old disk (0.07 + 0.11).
        math::shift_matrix rock = passing(0.185, wing_tip, wing_tip + side * pi / 2, 0.5);
        ASSERT_FALSE(old_disk_hits(rock, 0.11));
        ads_test::oracle_body hull(ads::ship_outline(1), 8), shape(ads::rock_outline(0.11), 8);
        auto expected = ads_test::first_overlap(math::mat4::identity(), hull, math::wrapped(rock), shape, 0.35, 0, 1, 2e-4);
        ASSERT_TRUE(expected.has_value());
        std::vector<double> times;
        for (const char* rate : {"30", "60", "240"}) {
            run r = fly_past(rock, ads::kind::rock, rate);
            ASSERT_EQ(r.events.size(), 1u) << rate;
            EXPECT_EQ(r.events[0].what, ads::event::type::ship_crash);
            EXPECT_NEAR(r.events[0].time_a, *expected, 1e-7) << rate;
            times.push_back(r.events[0].time_a);
            EXPECT_NEAR(r.events[0].time_b, run{fly_past(rock, ads::kind::rock, "30")}.events[0].time_b, 1e-9);
        }
        EXPECT_NEAR(times[0], times[1], 1e-9);
        EXPECT_NEAR(times[0], times[2], 1e-9);
    }
}

TEST(AdsOutlineWorld, ARockPastTheGapBetweenNoseAndWingMisses)
{
    // Diagonally ahead the hull reaches only 0.05 from its centre (between the nose, 0.07 ahead,
    // and the wing tip, 0.094 to the side and behind): a rock whose centre passes 0.165 away
    // there is inside the old disk (0.18) and clear of the hull.
    math::shift_matrix rock = passing(0.165, pi / 4, -pi / 4, 0.5);
    ASSERT_TRUE(old_disk_hits(rock, 0.11));
    ads_test::oracle_body hull(ads::ship_outline(1), 8), shape(ads::rock_outline(0.11), 8);
    EXPECT_FALSE(ads_test::first_overlap(math::mat4::identity(), hull, math::wrapped(rock), shape, 0.35, 0, 1, 2e-4));
    for (const char* rate : {"30", "60", "240"}) EXPECT_TRUE(fly_past(rock, ads::kind::rock, rate).events.empty()) << rate;
}

// Resources are collected by the hull too, against their round pickup area (radius 0.10): one
// passing 0.175 from the centre towards a wing tip (beyond the old disk, 0.07 + 0.10) is taken
// at the oracle's time, at every tick rate; one passing 0.155 away diagonally ahead (inside the
// old disk, clear of the hull, which reaches 0.05 there) is not.
TEST(AdsOutlineWorld, TheHullCollectsAResourceByItsPickupArea)
{
    ads_test::oracle_body hull(ads::ship_outline(1), 8), area(ads::pickup_outline(0.10), 8);
    math::shift_matrix at_tip = passing(0.175, wing_tip, wing_tip + pi / 2, 0.5);
    ASSERT_FALSE(old_disk_hits(at_tip, 0.10));
    auto expected = ads_test::first_overlap(math::mat4::identity(), hull, math::wrapped(at_tip), area, 0.35, 0, 1, 2e-4);
    ASSERT_TRUE(expected.has_value());
    for (const char* rate : {"30", "60", "240"}) {
        run r = fly_past(at_tip, ads::kind::resource, rate);
        ASSERT_EQ(r.events.size(), 1u) << rate;
        EXPECT_EQ(r.events[0].what, ads::event::type::pickup);
        EXPECT_NEAR(r.events[0].time_a, *expected, 1e-7) << rate;
    }
    math::shift_matrix past_gap = passing(0.155, pi / 4, -pi / 4, 0.5);
    ASSERT_TRUE(old_disk_hits(past_gap, 0.10));
    EXPECT_FALSE(ads_test::first_overlap(math::mat4::identity(), hull, math::wrapped(past_gap), area, 0.35, 0, 1, 2e-4));
    for (const char* rate : {"30", "60", "240"})
        EXPECT_TRUE(fly_past(past_gap, ads::kind::resource, rate).events.empty()) << rate;
}

TEST(AdsOutlineWorld, AnEnemyMissileMeetsTheHullNotTheOldDisk)
{
    // The missile (radius 0.02) passing 0.1 from the centre: beyond the old disk (0.07 + 0.02),
    // through the wing tip; diagonally ahead, passing 0.085 away, past the gap (0.05 + 0.02), it
    // misses.
    math::shift_matrix at_tip = passing(0.1, wing_tip, wing_tip + pi / 2, 1);
    ASSERT_FALSE(old_disk_hits(at_tip, 0.02));
    std::vector<double> times;
    for (const char* rate : {"30", "60", "240"}) {
        run r = fly_past(at_tip, ads::kind::turret_missile, rate);
        ASSERT_EQ(r.events.size(), 1u) << rate;
        EXPECT_EQ(r.events[0].what, ads::event::type::ship_hit);
        times.push_back(r.events[0].time_a);
    }
    EXPECT_NEAR(times[0], times[1], 1e-9);
    EXPECT_NEAR(times[0], times[2], 1e-9);
    math::shift_matrix past_gap = passing(0.085, pi / 4, -pi / 4, 1);
    ASSERT_TRUE(old_disk_hits(past_gap, 0.02));
    for (const char* rate : {"30", "60", "240"})
        EXPECT_TRUE(fly_past(past_gap, ads::kind::turret_missile, rate).events.empty()) << rate;
}


// Player's missiles fired past a rock at rest (slice distance 1, turned at random), grazing it at
// up to about 1.1 of its radius: each hits exactly when the sampling oracle finds its centre
// entering the rock's outline, at the oracle's proper time, and misses otherwise; some of the
// misses pass through the disk of the rock's radius, which the missile met before.
TEST(AdsOutlineWorld, PlayersMissilesMeetARockByItsOutline)
{
    const double d = 1.0, v = 3;
    double s_centre = std::asin(std::sinh(d) / std::sinh(v));
    double tau_centre = std::atan2(std::sin(s_centre) * std::cosh(v), std::cos(s_centre));
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(0, 1);
    int hits = 0, misses = 0, through_disk_only = 0;
    for (int trial = 0; trial < 120; ++trial) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"game.tick_rate", "120"}});
        double phi = 2 * pi * u(rng);
        math::shift_matrix rock_at = math::lift(math::left_translation(ads_test::slice_point(d, phi))) *
                                     math::lift(ads::spin_to(2 * pi * u(rng)));
        std::int32_t rock = ads_test::place_rock(w, rock_at);
        w.heading = phi - tau_centre + 0.14 * (2 * u(rng) - 1);
        math::shift_matrix path = w.ship.at * math::lift(ads::spin_to(w.heading) * math::boost(0, 2, v));
        math::mat4 rel = math::wrapped(math::inverse(rock_at) * path);
        auto expected = ads_test::first_inside(ads_test::oracle_body(ads::rock_outline(w.r.rock_radius()), 4), rel, 0, 0.5);
        bool disk = ads::first_contact(ads::contact_rows(math::mat4::identity(), rel), w.r.rock_radius(), 0, 0.5).has_value();
        ads::step(w, ads_test::command({input::action::fire}));
        while (w.ship_pt < 1.5 && w.events.empty()) ads::step(w, {});
        if (expected) {
            ASSERT_EQ(w.events.size(), 1u) << trial;
            EXPECT_EQ(w.events[0].what, ads::event::type::missile_hit);
            EXPECT_EQ(w.events[0].b, rock);
            EXPECT_NEAR(w.events[0].time_a, *expected, 1e-9) << trial;
            ++hits;
        } else {
            EXPECT_TRUE(w.events.empty()) << trial;
            ++misses;
            through_disk_only += disk;
        }
    }
    EXPECT_GT(hits, 20);
    EXPECT_GT(misses, 20);
    EXPECT_GT(through_disk_only, 3) << "no path went through the disk but not the outline";
}

}  // namespace
