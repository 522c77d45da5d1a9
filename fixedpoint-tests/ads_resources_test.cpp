// AdS resources and endings: pickups and their caps, treasures and expiry, what a destroyed rock
// leaves, every game-over reason, auto-rotate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ads/turret.h"
#include "ads_support.h"
#include "math/crossing.h"

namespace {

using input::action;
constexpr double pi = std::numbers::pi;

std::int32_t place(ads::world& w, ads::kind k, ads::content c, double distance, double angle)
{
    ads::object o;
    o.what = k;
    o.holds = c;
    o.where = {tiling::origin_tile, math::lift(math::left_translation(ads_test::slice_point(distance, angle)))};
    std::int32_t i = ads::add_object(w, o);
    ads::refresh_near(w);
    return i;
}

TEST(AdsResources, PickupsAddATankUpToTheMaximum)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}});
    w.ammo = 10, w.fuel = 70, w.oxygen = 1;
    place(w, ads::kind::resource, ads::content::ammo, 0.05, 0);
    place(w, ads::kind::resource, ads::content::fuel, 0.05, 2);
    place(w, ads::kind::resource, ads::content::oxygen, 0.05, 4);
    ads::step(w, {});
    EXPECT_EQ(w.ammo, 10 + w.r.tank_ammo);
    EXPECT_EQ(w.fuel, w.r.max_fuel);  // 70 + 4 tau is capped at 12 tau
    EXPECT_NEAR(w.oxygen, 1 + w.r.tank_oxygen - w.r.tick_time(), 1e-12);
    ASSERT_EQ(w.events.size(), 3u);
    for (const ads::event& e : w.events) EXPECT_EQ(e.what, ads::event::type::pickup);
    ads::step(w, {});
    EXPECT_EQ(w.events.size(), 3u);  // collected once
}

// A treasure counts 1; once the player holds more of a treasure than an object's threshold,
// the object of that treasure's land is empty (the reference's expiry ramp).
TEST(AdsResources, TreasuresAndExpiry)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}});
    w.treasure[1] = 3;
    std::int32_t full = place(w, ads::kind::resource, ads::content::plasteel, 0.05, 0);
    std::int32_t empty = place(w, ads::kind::resource, ads::content::hull, 0.05, 3);
    w.objects[full].slot = 1, w.objects[full].expires_above = 5;
    w.objects[empty].slot = 1, w.objects[empty].expires_above = 2.5;
    w.hp = 1;
    EXPECT_EQ(ads::current_content(w.objects[empty], w.treasure), ads::content::none);
    ads::step(w, {});
    EXPECT_EQ(w.treasure[1], 4);
    EXPECT_EQ(w.hp, 1);  // the hull tank had expired: collected, but empty
    EXPECT_EQ(w.events.size(), 2u);
}

// A missile destroys a rock holding fuel: the fuel goes on along the rock's geodesic from the
// event, and the ship can collect it.
TEST(AdsResources, ADestroyedRockReleasesItsContent)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}});
    std::int32_t rock = place(w, ads::kind::rock, ads::content::fuel, 0.5, 0);
    w.heading = ads::solve_intercept(w.ship.at, w.objects[rock].where.at, w.r.missile_rapidity)->direction;
    ads::step(w, ads_test::command({action::fire}));
    for (int t = 0; t < 100 && w.events.empty(); ++t) ads::step(w, {});
    ASSERT_EQ(w.events.size(), 1u);
    const ads::object& r = w.objects.back();
    EXPECT_EQ(r.what, ads::kind::resource);
    EXPECT_EQ(r.holds, ads::content::fuel);
    EXPECT_EQ(r.life_start, 0);
    math::shift_matrix expected = w.objects[rock].where.at * math::time_shift(w.objects[rock].life_end);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_EQ(r.where.at.T[i][j], expected.T[i][j]);
}

// The ship at rest in the origin tile made a wall of each kind, with one hull point.
TEST(AdsResources, EveryGameOverReason)
{
    struct wall_case {
        ads::wall kind;
        const char* reason;
    };
    for (auto [kind, reason] : {wall_case{ads::wall::solid, "crashed into a wall"},
                                {ads::wall::destructible, "crashed into a wall"},
                                {ads::wall::great_wall, "hit a Great Wall"},
                                {ads::wall::gate, "crashed into a gate"}}) {
        ads::world w;
        ads_test::start(w, {{"ads.max_hp", "1"}, {"ads.invincibility", "0"}, {"ads.rock_density", "0"}});
        w.tile_info[tiling::origin_tile].kind = kind;
        ads::refresh_near(w);
        ads::step(w, {});
        EXPECT_TRUE(w.game_over);
        EXPECT_EQ(w.reason, reason);
    }
    for (auto [k, reason] : {std::pair{ads::kind::rock, "crashed into an asteroid"}, {ads::kind::turret, "crashed into a turret"}}) {
        ads::world w;
        ads_test::start(w, {{"ads.max_hp", "1"}, {"ads.invincibility", "0"}, {"ads.rock_density", "0"}, {"ads.max_ammo", "0"}});
        place(w, k, ads::content::none, 0.1, 1);
        ads::step(w, {});
        EXPECT_EQ(w.reason, std::string(reason) + " while out of ammo");
    }
    ads::world w;
    ads_test::start(w, {{"ads.max_oxygen", "0.1"}, {"ads.max_fuel", "0"}, {"ads.rock_density", "0"}});
    while (!w.game_over) ads::step(w, {});
    EXPECT_EQ(w.reason, "suffocated while out of fuel");
    // after the end nothing more happens to the ship, and the first reason stays
    std::size_t events = w.events.size();
    for (int t = 0; t < 100; ++t) ads::step(w, ads_test::command({action::fire, action::thrust_up}));
    EXPECT_EQ(w.events.size(), events);
    EXPECT_EQ(w.reason, "suffocated while out of fuel");
}

// Auto-rotate: the ship's frame turns with M^t, so a static point of the map stays where it is
// in the ship's frame; by default (R^t_34) it turns about the ship by -t, and so does the heading.
TEST(AdsResources, AutoRotateStopsTheMapSpinning)
{
    for (bool autorotate : {false, true}) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.auto_rotate", autorotate ? "true" : "false"}});
        math::shift_matrix mark = math::lift(math::left_translation(ads_test::slice_point(0.3, 0.5)));
        w.heading = 1.0;
        for (int t = 0; t < 240; ++t) ads::step(w, {});
        math::vec4 seen = math::present_crossing(math::inverse(w.ship.at) * mark).event.y;
        double angle = std::atan2(seen[1], seen[0]);
        double expected = autorotate ? 0.5 : 0.5 - w.ship_pt;
        EXPECT_NEAR(std::remainder(angle - expected, 2 * pi), 0, 1e-9) << autorotate;
        EXPECT_NEAR(std::remainder(w.heading - (autorotate ? 1.0 : 1.0 - w.ship_pt), 2 * pi), 0, 1e-9);
        EXPECT_NEAR(std::acosh(seen[3]), 0.3, 1e-9);
    }
}

}  // namespace
