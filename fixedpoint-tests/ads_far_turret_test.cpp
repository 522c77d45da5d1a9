// Turret missiles whose home the ship has left behind: a missile is homed in the tile it was
// fired from, and the ship may fly more than near_radius steps away from it while it flies. It
// still hits the ship at the predicted proper time and stops at walls beyond the near tiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <numbers>
#include <vector>

#include "ads/collide.h"
#include "ads/game.h"
#include "ads/turret.h"
#include "ads/view.h"
#include "ads/world.h"
#include "ads/world_parts.h"
#include "ads_support.h"
#include "render/canvas.h"
#include "render/painter.h"

namespace {

using input::action;

const double pi = std::numbers::pi;

// A turret missile fired at proper time 0 from `at` (relative to the origin tile, its home).
std::int32_t place_turret_missile(ads::world& w, const math::shift_matrix& at)
{
    ads::object m;
    m.what = ads::kind::turret_missile;
    m.where = {tiling::origin_tile, at};
    m.life_start = 0;
    m.life_end = pi;
    std::int32_t index = ads::add_object(w, m);
    w.flying.push_back(index);
    return index;
}

math::shift_matrix fired(double from_distance, double from_angle, double direction, double rapidity)
{
    return math::lift(math::left_translation(ads_test::slice_point(from_distance, from_angle))) *
           math::lift(ads::spin_to(direction) * math::boost(0, 2, rapidity));
}

// The missile's proper time at which it first meets the coasting ship's hull, solved directly
// over its whole path from the ship's starting frame (whose hull moves by M^u: ads::ship_body),
// and the ship's proper time there (the event's time angle in that frame). The hull's contact
// geometry itself is checked against the sampling oracle (ads_outline_test); here it is the
// far-homed missile's way to it that is tested.
std::pair<double, double> hull_entry_direct(const ads::world& w, const math::shift_matrix& missile_at, double s_end)
{
    math::mat4 in_hull = math::wrapped(math::inverse(ads::ship_body(w, w.ship.at)) * missile_at);
    auto s = ads::first_entry(w.shapes.ship, in_hull, w.r.missile_radius(), 0, s_end);
    EXPECT_TRUE(s) << "the missile on the intercept meets the hull";
    double hit = s.value_or(s_end);
    math::mat4 rel = math::wrapped(math::inverse(w.ship.at) * missile_at);
    math::vec4 x = std::cos(hit) * rel.column(3) + std::sin(hit) * rel.column(2);
    return {hit, std::atan2(x[2], x[3])};
}

// The ship coasts from the origin at rapidity 3; a turret's missile fired at proper time 0 from
// a point of the origin tile on the closed-form intercept hits it after the ship has gone more
// than 4 steps from the missile's home, at the predicted proper times, at 30, 120 and 1000 ticks
// per second. While the missiles of far homes waited, it was never hit there.
TEST(AdsFarTurret, AMissileHomedBehindTheShipHitsItAtThePredictedProperTime)
{
    const double ship_rapidity = 3, ship_direction = 0.3;
    double first = -1;
    for (const char* rate : {"30", "120", "1000"}) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"game.tick_rate", rate}});
        w.ship.at = math::lift(ads::spin_to(ship_direction) * math::boost(0, 2, ship_rapidity));
        math::shift_matrix eye = fired(0.3, 2.0, 0, 0);
        auto aim = ads::solve_intercept(eye, w.ship.at, w.r.missile_rapidity);
        ASSERT_TRUE(aim);
        math::shift_matrix missile_at = eye * math::lift(ads::spin_to(aim->direction) * math::boost(0, 2, w.r.missile_rapidity));
        std::int32_t missile = place_turret_missile(w, missile_at);
        auto [s_hit, u_hit] = hull_entry_direct(w, missile_at, aim->missile_time);
        int steps_at_hit = -1;
        for (int t = 0; t < 20000 && w.events.empty(); ++t) {
            ads::step(w, {});
            steps_at_hit = w.tiles.distance(w.ship.tile);
        }
        ASSERT_EQ(w.events.size(), 1u) << rate;
        const ads::event& e = w.events[0];
        EXPECT_EQ(e.what, ads::event::type::ship_hit);
        EXPECT_EQ(e.b, missile);
        EXPECT_NEAR(e.time_a, u_hit, 1e-9) << rate;
        EXPECT_NEAR(e.time_b, s_hit, 1e-9) << rate;
        EXPECT_EQ(w.objects[missile].life_end, e.time_b);
        EXPECT_GT(steps_at_hit, ads::near_radius) << "the missile's home is beyond the near tiles";
        EXPECT_EQ(ads::near_frame(w, tiling::origin_tile), nullptr);
        if (first < 0) first = e.time_a;
        // The home's frame is carried along other tile crossings at each rate (rounding).
        EXPECT_NEAR(e.time_a, first, 1e-11) << "the hit does not depend on the tick rate";
    }
}

// The pixels that differ between two frames, within `r` pixels of the centre and farther out.
std::pair<int, int> differing_pixels(const render::canvas& a, const render::canvas& b, int r)
{
    int near = 0, far = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (a.row(y)[x] == b.row(y)[x]) continue;
            bool centre = std::abs(x - a.width() / 2) < r && std::abs(y - a.height() / 2) < r;
            ++(centre ? near : far);
        }
    return {near, far};
}

// The same chase, drawn just before the hit: the missile next to the ship is drawn from its
// carried home frame (and not without it), though its home is far beyond the near tiles.
TEST(AdsFarTurret, AMissileHomedFarIsDrawnNextToTheShip)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}});
    w.ship.at = math::lift(ads::spin_to(0.3) * math::boost(0, 2, 3));
    math::shift_matrix eye = fired(0.3, 2.0, 0, 0);
    auto aim = ads::solve_intercept(eye, w.ship.at, w.r.missile_rapidity);
    ASSERT_TRUE(aim);
    math::shift_matrix missile_at = eye * math::lift(ads::spin_to(aim->direction) * math::boost(0, 2, w.r.missile_rapidity));
    place_turret_missile(w, missile_at);
    double u_hit = hull_entry_direct(w, missile_at, aim->missile_time).second;
    while (w.ship_pt + 2 * w.r.tick_time() < u_hit) ads::step(w, {});
    ASSERT_TRUE(w.events.empty());
    ASSERT_EQ(ads::near_frame(w, tiling::origin_tile), nullptr);
    ads::view_options v;
    auto draw = [&](const ads::world& world) {
        render::canvas c(320, 240);
        render::painter p(c.view());
        ads::draw_view(p, world, v, ads::ship_observer(world, v), {});
        return c;
    };
    ads::world without = w;
    without.missile_homes.clear();
    auto [near, far] = differing_pixels(draw(w), draw(without), 20);
    EXPECT_GT(near, 3) << "the missile next to the ship";
    EXPECT_EQ(far, 0);
}

// A turret missile flying away from the ship, which coasts the other way at rapidity 4: a solid
// wall on its path 5 or more steps from its home stops it where the path enters that tile, while
// both its home and the wall are beyond the near tiles.
TEST(AdsFarTurret, AMissileHomedFarStopsAtAWallBeyondTheNearTiles)
{
    for (const char* rate : {"30", "120", "1000"}) {
        ads::world w;
        ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.invincibility", "0"}, {"game.tick_rate", rate}});
        w.ship.at = math::lift(ads::spin_to(0) * math::boost(0, 2, 4));
        math::shift_matrix missile_at = fired(0.2, pi, pi, w.r.missile_rapidity);
        auto [wall, enter] = ads_test::solid_wall_on_path(w, tiling::origin_tile, missile_at, 5);
        ASSERT_GE(wall, 0);
        std::int32_t missile = place_turret_missile(w, missile_at);
        bool home_near = true, wall_near = true;
        for (int t = 0; t < 20000 && w.events.empty(); ++t) {
            ads::step(w, {});
            home_near = ads::near_frame(w, tiling::origin_tile) != nullptr;
            wall_near = ads::near_frame(w, wall) != nullptr;
        }
        ads_test::expect_wall_hit(w, missile, wall, enter, rate);
        EXPECT_FALSE(home_near) << rate;
        EXPECT_FALSE(wall_near) << rate;
    }
}

struct far_run {
    std::vector<std::uint64_t> hashes;
    int far_ticks = 0;   // ticks with a turret missile in flight homed beyond the near tiles
    int far_hits = 0;    // turret missiles that hit the ship or a wall while homed there
    int ended_at = -1;   // the tick at which the game ended (hull spent), if it did
    std::int64_t forgotten = 0;
};

// A burst of thrust for 0.5 s every 7.5 s, in directions turning by 0.7 from burst to burst,
// and a shot every 2 s (60 ticks per second).
input::tick_command among_turrets_script(int t)
{
    input::tick_command c;
    if (t % 450 < 30) {
        double a = 0.7 * (t / 450);
        c.stick_x = static_cast<std::int16_t>(30000 * std::cos(a));
        c.stick_y = static_cast<std::int16_t>(30000 * std::sin(a));
    }
    if (t % 120 == 0) c.buttons |= input::bit(action::fire);
    return c;
}

bool homed_far(const ads::world& w, std::int32_t k)
{
    return w.objects[k].what == ads::kind::turret_missile && !ads::near_frame(w, w.objects[k].where.tile);
}

// Ten minutes at 60 ticks per second with six turrets placed round the start. The ship swings out
// of the turrets' tiles and back through them (its geodesics refocus every pi); the turrets fire
// while it is near, and their missiles fly on when it has gone.
far_run play_among_turrets(std::int64_t forget_above, int keep_radius)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"game.tick_rate", "60"}, {"ads.max_fuel", "100tau"}, {"ads.max_oxygen", "100tau"},
                                     {"ads.max_hp", "100"}, {"ads.max_ammo", "1000"}}),
            3);
    ads::world& w = g.state();
    w.r.forget_above = forget_above;
    w.r.keep_radius = keep_radius;
    for (int i = 0; i < 6; ++i) {
        ads::object turret;
        turret.what = ads::kind::turret;
        math::vec4 at = ads_test::slice_point(0.6 + 0.3 * (i % 3), 1.0 * i);
        turret.where = tiling::locate(w.tiles, math::lift(math::left_translation(at)));
        ads::add_object(w, turret);
    }
    ads::refresh_near(w);
    far_run r;
    for (int t = 0; t < 36000; ++t) {
        std::size_t seen = w.events.size();
        g.step(among_turrets_script(t));
        r.far_ticks += std::any_of(w.flying.begin(), w.flying.end(), [&](std::int32_t k) { return homed_far(w, k); });
        for (std::size_t i = seen; i < w.events.size(); ++i) {
            const ads::event& e = w.events[i];
            if (e.what == ads::event::type::ship_hit) r.far_hits += homed_far(w, e.b);
            if (e.what == ads::event::type::wall_hit) r.far_hits += homed_far(w, e.a);
        }
        if (t % 600 == 0) r.hashes.push_back(g.state_hash());
        if (w.game_over && r.ended_at < 0) r.ended_at = t;
    }
    r.hashes.push_back(g.state_hash());
    r.forgotten = w.forgotten;
    std::printf("among turrets: %d ticks with far-homed turret missiles, %d of them hit, %zu events, %lld tiles "
                "forgotten, %s at tick %d\n",
                r.far_ticks, r.far_hits, w.events.size(), static_cast<long long>(r.forgotten),
                w.game_over ? w.reason.c_str() : "still playing", r.ended_at);
    return r;
}

// The game above twice, and once forgetting far tiles at 3000 (keeping only the near tiles):
// bit-identical hashes all along, with turret missiles flying, and hitting, while homed far.
TEST(AdsFarTurret, TenMinutesAmongTurretsAreBitIdenticalTwiceAndWhenForgetting)
{
    far_run a = play_among_turrets(40000, 6), b = play_among_turrets(40000, 6), c = play_among_turrets(3000, ads::near_radius);
    EXPECT_EQ(a.hashes, b.hashes);
    EXPECT_EQ(a.hashes, c.hashes);
    EXPECT_GT(a.far_ticks, 120);
    EXPECT_GE(a.far_hits, 3);
    EXPECT_GT(a.ended_at, 36000 / 2) << "the turrets fired for more than half of the game";
    EXPECT_GT(c.forgotten, 0);
}

}  // namespace
