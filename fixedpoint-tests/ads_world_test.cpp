// The AdS world's physics: oxygen, thrust, missiles refocusing, intercepts, crashes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>
#include "tiling/explore.h"

#include "ads/collide.h"
#include "ads/generate.h"
#include "ads/world.h"
#include "ads_outline_oracle.h"
#include "ads_support.h"
#include "math/crossing.h"

namespace {

using input::action;
constexpr double pi = std::numbers::pi;

double g(const math::vec4& a, const math::vec4& b) { return math::inner(math::ads_signature, a, b); }

// Proper time along the geodesic between two events of a timelike geodesic in AdS:
// g(p - q, p - q) = -4 sin^2(tau / 2), free of the cancellation of acos(-g(p, q)).
double geodesic_time(const math::vec4& p, const math::vec4& q)
{
    math::vec4 d = p - q;
    return 2 * std::asin(std::sqrt(std::fmax(0.0, -g(d, d))) / 2);
}

TEST(AdsWorld, OxygenDrainsByTheShipsProperTime)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}});
    math::vec4 before = ads_test::in_origin_frame(w, w.ship).column(3);
    double measured = 0;
    for (int t = 0; t < 1200; ++t) {
        double a = 0.01 * t;  // a turning stick, with thrust on for a third of the ticks
        auto c = ads_test::command({}, t % 3 == 0 ? std::cos(a) : 0, t % 3 == 0 ? std::sin(a) : 0);
        ads::step(w, c);
        math::vec4 now = ads_test::in_origin_frame(w, w.ship).column(3);
        measured += geodesic_time(before, now);
        before = now;
    }
    EXPECT_LT(w.fuel, w.r.max_fuel - 1);  // the ship really thrust
    EXPECT_GT(w.tiles.distance(w.ship.tile), 0);
    EXPECT_NEAR(w.r.max_oxygen - w.oxygen, measured, 1e-9);
    EXPECT_NEAR(w.ship_pt, measured, 1e-9);
    EXPECT_NEAR(measured, 1200 * w.r.tick_time(), 1e-9);
}

TEST(AdsWorld, SuffocatesWhenTheOxygenIsGone)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.max_oxygen", "1"}});
    int ticks = 0;
    while (!w.game_over && ticks < 100000) ads::step(w, {}), ++ticks;
    EXPECT_EQ(ticks, static_cast<int>(std::ceil(1 / w.r.tick_time() - 1e-9)));
    EXPECT_EQ(w.reason, "suffocated");
}

// A full tank spent in one tick (it holds less than one tick of thrust) buys exactly its
// rapidity against the coasting twin at the same event, and nothing more afterwards.
TEST(AdsWorld, AFullTankBuysThePredictedRapidity)
{
    for (double tank : {0.5, 2.0, 4.0}) {
        std::string fuel = std::to_string(tank);
        ads::world thrusting, coasting;
        auto changes = {std::pair{"ads.rock_density", "0"}, {"ads.accel", "30"}, {"ads.simspeed", "2tau"},
                        {"game.tick_rate", "30"}, {"ads.max_fuel", fuel.c_str()}};
        ads_test::start(thrusting, changes);
        ads_test::start(coasting, changes);
        ads::step(thrusting, ads_test::command({action::thrust_up, action::thrust_right}));
        ads::step(coasting, {});
        double dt = thrusting.r.tick_time();
        math::mat4 a = math::wrapped(tiling::frame_from_origin(thrusting.tiles, thrusting.ship.tile) * thrusting.ship.at *
                                     math::ship_clock(-dt));
        math::mat4 b = math::wrapped(tiling::frame_from_origin(coasting.tiles, coasting.ship.tile) * coasting.ship.at *
                                     math::ship_clock(-dt));
        for (int i = 0; i < 4; ++i) ASSERT_NEAR(a[i][3], b[i][3], 1e-12);  // the same event
        EXPECT_NEAR(-g(a.column(2), b.column(2)), std::cosh(tank), 1e-9 * std::cosh(tank));
        EXPECT_EQ(thrusting.fuel, 0);
        EXPECT_NEAR(thrusting.heading, pi / 4 - dt, 1e-15);  // then it turns with the map
        math::shift_matrix after_one = thrusting.ship.at;
        tiling::tile_id tile = thrusting.ship.tile;
        ads::step(thrusting, ads_test::command({action::thrust_up}));
        if (thrusting.ship.tile == tile) {
            math::mat4 coast = math::wrapped(after_one * math::ship_clock(dt)), now = math::wrapped(thrusting.ship.at);
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) EXPECT_NEAR(coast[i][j], now[i][j], 1e-12);
        }
    }
}

// Where the missile's worldline crosses the ship's present slice, in the ship's frame.
math::vec4 missile_seen(const ads::world& w, const ads::object& m)
{
    const math::shift_matrix* tile = ads::near_frame(w, m.where.tile);
    EXPECT_NE(tile, nullptr);
    return math::present_crossing(math::inverse(w.ship.at) * *tile * m.where.at).event.y;
}

TEST(AdsWorld, ACoastingShipMeetsItsMissileAgainAtProperTimePi)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.simspeed", "pi/2"}, {"game.tick_rate", "100"}});
    w.heading = 1.1;
    ads::step(w, ads_test::command({action::fire}));
    ASSERT_EQ(w.objects.size(), 1u);
    double farthest = 0;
    while (w.ship_pt < pi - 1e-9) {
        ads::step(w, {});
        farthest = std::fmax(farthest, std::acosh(missile_seen(w, w.objects[0])[3]));
    }
    const ads::object& m = w.objects[0];
    EXPECT_NEAR(w.ship_pt, pi, 1e-12);
    EXPECT_NEAR(m.s_at, pi, 1e-9);      // its life ends as it comes back
    EXPECT_GT(farthest, 2.9);           // it flew out to its rapidity, 3, and back
    EXPECT_LT(std::acosh(missile_seen(w, m)[3]), 1e-6);
}

// A rock kept still at slice distance d in direction phi: a missile of rapidity 3 from O passes
// through its centre at proper time s* = asin(sinh d / sinh 3) if aimed at phi - tau*, tau* the
// angle of that event, atan2(sin s* cosh 3, cos s*) (the static rock turns with M^t).
TEST(AdsWorld, AMissileOnAComputedInterceptHitsAtThePredictedProperTime)
{
    const double d = 1.0, phi = 0.7;
    double s_centre = std::asin(std::sinh(d) / std::sinh(3.0));
    double tau_centre = std::atan2(std::sin(s_centre) * std::cosh(3.0), std::cos(s_centre));
    double first = -1;
    for (const char* rate : {"30", "120", "1000"}) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"game.tick_rate", rate}});
        math::shift_matrix rock_at = math::lift(math::left_translation(ads_test::slice_point(d, phi)));
        std::int32_t rock = ads_test::place_rock(w, rock_at);
        w.heading = phi - tau_centre;
        double aim = w.heading;
        ads::step(w, ads_test::command({action::fire}));
        auto missile = static_cast<std::int32_t>(w.objects.size() - 1);
        for (int t = 0; t < 2000 && w.events.empty(); ++t) ads::step(w, {});
        ASSERT_EQ(w.events.size(), 1u) << rate;
        const ads::event& e = w.events[0];
        EXPECT_EQ(e.what, ads::event::type::missile_hit);
        EXPECT_EQ(e.a, missile);
        EXPECT_EQ(e.b, rock);
        // Entering the rock's outline comes a little before the centre: predicted by the
        // sampling oracle along the missile's path (ads_outline_oracle.h).
        math::mat4 rel = math::wrapped(math::inverse(rock_at) * math::lift(ads::spin_to(aim) * math::boost(0, 2, 3)));
        auto entry = ads_test::first_inside(ads_test::oracle_body(ads::rock_outline(w.r.rock_radius()), 4), rel, 0, s_centre);
        ASSERT_TRUE(entry);
        double hi = *entry;
        EXPECT_NEAR(e.time_a, hi, 1e-9) << rate;
        EXPECT_LT(e.time_a, s_centre);
        math::vec4 x = std::cos(hi) * rel.column(3) + std::sin(hi) * rel.column(2);
        EXPECT_NEAR(e.time_b, std::atan2(x[2], x[3]), 1e-9);  // the rock's own clock at the event
        EXPECT_LT(e.time_b, tau_centre);
        EXPECT_EQ(w.objects[missile].life_end, e.time_a);
        EXPECT_EQ(w.objects[rock].life_end, e.time_b);
        if (first < 0) first = e.time_a;
        EXPECT_NEAR(e.time_a, first, 1e-12) << "the hit does not depend on the tick rate";
    }
}

// The ship spends a tank of exactly 1 in its first tick and coasts nose first into a still rock
// on its path (at the fibre its centre passes at proper time 0.4, slice distance 0.44): the
// crash comes at the proper time where its hull first overlaps the rock's outline (the sampling
// oracle of ads_outline_oracle.h), whatever the tick rate; the hull loses one point.
TEST(AdsWorld, TheShipCrashesIntoARockAtThePredictedProperTime)
{
    math::mat4 ship = math::wrapped(math::lift(math::boost(0, 2, 1)));
    math::vec4 on_path = ads_test::fibre_in_slice(ship * (math::time_rotation(0.4) * math::ads_origin));
    math::shift_matrix rock_at = math::lift(math::left_translation(on_path));
    ads_test::oracle_body hull(ads::ship_outline(1), 8), rock(ads::rock_outline(0.11), 8);
    auto first = ads_test::first_overlap(ship, hull, math::wrapped(rock_at), rock, 0.35, 0, 1, 2e-4);
    ASSERT_TRUE(first.has_value());
    double hi = *first;
    for (const char* rate : {"30", "240"}) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"ads.accel", "30"},
                            {"ads.simspeed", "2tau"}, {"ads.max_fuel", "1"}, {"game.tick_rate", rate}});
        ads_test::place_rock(w, rock_at);
        ads::step(w, ads_test::command({action::thrust_right}));
        for (int t = 0; t < 1000 && w.events.empty(); ++t) ads::step(w, {});
        ASSERT_EQ(w.events.size(), 1u) << rate;
        EXPECT_EQ(w.events[0].what, ads::event::type::ship_crash);
        EXPECT_NEAR(w.events[0].time_a, hi, 1e-9) << rate;
        EXPECT_EQ(w.hp, w.r.max_hp - 1);
    }
}

std::map<std::string, std::vector<math::shift_matrix>> rocks_by_address(ads::world& w)
{
    std::map<std::string, std::vector<math::shift_matrix>> out;
    for (const ads::object& o : w.objects)
        if (o.what == ads::kind::rock) out[w.tiles.address(o.where.tile)].push_back(o.where.at);
    return out;
}

// The same seed gives the same rocks in the same tiles (named by address) even when the map
// was explored in another order; another seed gives others.
TEST(AdsWorld, RocksAreGeneratedFromTheSeedWhateverTheOrder)
{
    ads::world a, b, c;
    ads_test::start(a, {{"ads.rock_density", "2"}}, 5);
    ads_test::start(b, {{"ads.rock_density", "2"}}, 5);
    ads_test::start(c, {{"ads.rock_density", "2"}}, 6);
    // b: a fresh map grown far along one side first, then the same tiles generated again.
    b.tiles = tiling::tessellation();
    tiling::walker walk;
    for (int k : {0, 3, 4, 3, 4, 3, 2, 4}) walk = tiling::step(b.tiles, walk, k);
    b.objects.clear(), b.at_tile.clear(), b.tile_info.clear();
    for (const tiling::placed_tile& p : tiling::tiles_around(b.tiles, tiling::origin_tile, ads::near_radius))
        ads::generate_tile(b, p.tile);
    for (ads::world* w : {&a, &c})
        for (const tiling::placed_tile& p : w->near) ads::generate_tile(*w, p.tile);
    auto ra = rocks_by_address(a), rb = rocks_by_address(b), rc = rocks_by_address(c);
    ASSERT_GT(ra.size(), 20u);
    ASSERT_EQ(ra.size(), rb.size());
    for (const auto& [address, frames] : ra) {
        ASSERT_EQ(rb[address].size(), frames.size()) << address;
        for (std::size_t i = 0; i < frames.size(); ++i)
            for (int r = 0; r < 4; ++r)
                for (int k = 0; k < 4; ++k) EXPECT_EQ(frames[i].T[r][k], rb[address][i].T[r][k]);
    }
    bool same = ra.size() == rc.size();
    for (const auto& [address, frames] : ra)
        same = same && rc.count(address) && rc[address].size() == frames.size() &&
               rc[address][0].T[0][3] == frames[0].T[0][3];
    EXPECT_FALSE(same);
}

}  // namespace
