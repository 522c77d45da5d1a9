// Missiles beyond the simulated tiles: a player's missile at rapidity 3 reaches slice distance 3
// (5 to 6 tile steps) and is beyond the 4 steps of the near tiles for s in about [0.46, 2.68]; it
// still meets the rocks and walls there, at the exact proper times, whatever the tick rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ads/collide.h"
#include "ads/world.h"
#include "ads_outline_oracle.h"
#include "ads_support.h"
#include "shell/random.h"
#include "tiling/frames.h"

namespace {

using input::action;

// The proper time at which the missile path `rel` (in the rock's frame) first enters the rock's
// drawn outline, by the sampling oracle (ads_outline_oracle.h), up to `s_centre` (where it passes
// the centre).
double entry_by_oracle(const ads::world& w, const math::mat4& rel, double s_centre)
{
    ads_test::oracle_body rock(ads::rock_outline(w.r.rock_radius()), 4);
    auto s = ads_test::first_inside(rock, rel, 0, s_centre);
    EXPECT_TRUE(s) << "the path through the centre enters the outline";
    return s.value_or(s_centre);
}

// A rock at rest at slice distance 2.8 (homed 5 steps away), on the intercept of a missile fired
// from the ship at the origin: it is hit at the predicted proper times at 30, 120 and 1000 ticks
// per second. Before missiles were followed beyond the near tiles it was never hit.
TEST(AdsFar, AMissileHitsARockHomedBeyondTheNearTilesAtThePredictedProperTime)
{
    const double d = 2.8, phi = 0.4, v = 3;
    double s_centre = std::asin(std::sinh(d) / std::sinh(v));
    double tau_centre = std::atan2(std::sin(s_centre) * std::cosh(v), std::cos(s_centre));
    double first = -1;
    for (const char* rate : {"30", "120", "1000"}) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"game.tick_rate", rate}});
        math::shift_matrix rock_at = math::lift(math::left_translation(ads_test::slice_point(d, phi)));
        ads::object rock;
        rock.where = tiling::locate(w.tiles, rock_at);
        int steps = w.tiles.distance(rock.where.tile);
        ASSERT_GE(steps, 5);
        ASSERT_LE(steps, 6);
        std::int32_t index = ads::add_object(w, rock);
        ads::refresh_near(w);
        ASSERT_EQ(ads::near_frame(w, rock.where.tile), nullptr) << "homed beyond the near tiles";
        w.heading = phi - tau_centre;
        double aim = w.heading;
        ads::step(w, ads_test::command({action::fire}));
        auto missile = static_cast<std::int32_t>(w.objects.size() - 1);
        for (int t = 0; t < 4000 && w.events.empty(); ++t) ads::step(w, {});
        ASSERT_EQ(w.events.size(), 1u) << rate;
        const ads::event& e = w.events[0];
        EXPECT_EQ(e.what, ads::event::type::missile_hit);
        EXPECT_EQ(e.a, missile);
        EXPECT_EQ(e.b, index);
        math::mat4 rel = math::wrapped(math::inverse(rock_at) * math::lift(ads::spin_to(aim) * math::boost(0, 2, v)));
        double entry = entry_by_oracle(w, rel, s_centre);
        EXPECT_NEAR(e.time_a, entry, 1e-9) << rate;
        EXPECT_GT(e.time_a, 0.46) << "beyond the near tiles";
        math::vec4 x = std::cos(entry) * rel.column(3) + std::sin(entry) * rel.column(2);
        EXPECT_NEAR(e.time_b, std::atan2(x[2], x[3]), 1e-9);  // the rock's own clock at the event
        EXPECT_EQ(w.objects[index].life_end, e.time_b);
        EXPECT_EQ(w.objects[missile].life_end, e.time_a);
        if (first < 0) first = e.time_a;
        EXPECT_NEAR(e.time_a, first, 1e-12) << "the hit does not depend on the tick rate";
    }
}

// A solid wall on a tile 5 or more steps away, on the missile's path, stops it where the path
// enters that tile (its first tile that far), and the missile does not come back to the ship.
TEST(AdsFar, AMissileStopsAtAWallBeyondTheNearTiles)
{
    for (const char* rate : {"30", "120", "1000"}) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"game.tick_rate", rate}});
        w.heading = 1.1;
        math::shift_matrix path = w.ship.at * math::lift(ads::spin_to(w.heading) * math::boost(0, 2, 3));
        auto [wall, enter] = ads_test::solid_wall_on_path(w, w.ship.tile, path, 5);
        ASSERT_GE(wall, 0);
        ads::step(w, ads_test::command({action::fire}));
        auto missile = static_cast<std::int32_t>(w.objects.size() - 1);
        for (int t = 0; t < 4000 && w.events.empty(); ++t) ads::step(w, {});
        ads_test::expect_wall_hit(w, missile, wall, enter, rate);
        if (HasFatalFailure()) return;
        EXPECT_EQ(ads::near_frame(w, wall), nullptr) << "beyond the near tiles";
        EXPECT_LT(w.events[0].time_a, std::numbers::pi / 2);
    }
}

// Moving rocks homed 5 or more steps away whose worldlines pass through an event of the missile's
// path (so some part of the rock meets it, often in another tile than the rock's home): the world
// finds the first contact that a direct solve over the whole flight gives (collide.h), for 120
// cases of position, phase, orientation and rapidity up to 1.5.
TEST(AdsFar, MovingRocksHomedFarAreMetWhereverTheirBodiesGo)
{
    shell::rng g(77, 3);
    int cases = 0, elsewhere = 0;
    for (int trial = 0; trial < 400 && cases < 120; ++trial) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"game.tick_rate", "30"}});
        w.heading = g.uniform(0, 2 * std::numbers::pi);
        math::shift_matrix path = w.ship.at * math::lift(ads::spin_to(w.heading) * math::boost(0, 2, 3));
        double meet = g.uniform(0.5, 2.6), phase = g.uniform(0, 2 * std::numbers::pi);
        // The static frame at the missile's event (its point of S lifted, times its shift), then
        // the rock's own turn, rapidity and phase: its worldline passes through that event.
        math::shift_matrix event = path * math::time_shift(meet);
        math::shift_matrix at_event = math::lift(math::left_translation(event.T.column(3))) * math::time_shift(event.h);
        math::shift_matrix rock_at = at_event * math::lift(tiling::turn(g.uniform(0, 6.3))) *
                                     math::lift(math::boost(0, 2, g.uniform(0, 1.5))) * math::time_shift(-phase);
        ads::object rock;
        rock.where = tiling::locate(w.tiles, rock_at);
        if (w.tiles.distance(rock.where.tile) < 5) continue;
        std::int32_t index = ads::add_object(w, rock);
        ads::refresh_near(w);
        math::mat4 rel = math::wrapped(math::inverse(rock_at) * path);
        std::optional<double> expected = entry_by_oracle(w, rel, meet);
        ads::step(w, ads_test::command({action::fire}));
        for (int t = 0; t < 200 && w.events.empty(); ++t) ads::step(w, {});
        ASSERT_EQ(w.events.size(), 1u) << trial;
        EXPECT_EQ(w.events[0].what, ads::event::type::missile_hit);
        EXPECT_EQ(w.events[0].b, index);
        EXPECT_NEAR(w.events[0].time_a, *expected, 1e-7) << trial;  // frames composed along other tile paths
        // Where the missile was at the contact: not always the rock's home.
        tiling::anchored hit = tiling::locate(w.tiles, path * math::time_shift(w.events[0].time_a));
        elsewhere += hit.tile != rock.where.tile;
        ++cases;
    }
    EXPECT_EQ(cases, 120);
    EXPECT_GT(elsewhere, 30);
}

}  // namespace
