// dS world: the star's clock as the ship sees it, thrust, the horizon, collisions, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ds/collide.h"
#include "ds/game.h"
#include "ds/pilot.h"
#include "ds/world.h"
#include "math/ds.h"
#include "shell/game_settings.h"

using namespace ds;

namespace {

params quiet()
{
    params p;
    p.waves = false;
    p.invincibility = 0;
    return p;
}

// Runs until the ship's proper time reaches each of `times` and returns the score there.
std::vector<double> scores_at(world& w, const params& p, const std::vector<double>& times, std::vector<double>& when)
{
    std::vector<double> out;
    for (double t : times) {
        while (w.ship_time + 1e-12 < t) step(w, p, {});
        out.push_back(w.score);
        when.push_back(w.ship_time);
    }
    return out;
}

}  // namespace

// A ship at rest beside the star (comoving at angle a): on the ship's slice at its proper time
// tau the star's worldline L^t O is crossed where tanh t = cos a tanh tau.
TEST(DsWorld, ShipAtRestSeesStarTimeAtPredictedRate)
{
    params p = quiet();
    world w = new_world(p, 1);
    double a = p.start_offset;
    std::vector<double> when;
    auto got = scores_at(w, p, {0.01, 0.5, 1, 2, 3}, when);
    for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_NEAR(got[i], std::atanh(std::cos(a) * std::tanh(when[i])), 1e-9) << "tau " << when[i];
    // The rate at the start is cos a, slower than the ship's own clock.
    world v = new_world(p, 1);
    step(v, p, {});
    EXPECT_NEAR(v.score / v.ship_time, std::cos(a), 1e-5);
    EXPECT_TRUE(w.star_visible);
}

// Boosted across the line to the star with rapidity r: tanh t = cos a tanh tau / cosh r, so
// the score falls behind the ship's proper time by tau - t.
TEST(DsWorld, BoostedShipScoreFallsBehindItsProperTime)
{
    params p = quiet();
    for (double r : {0.5, 1.0, 2.0}) {
        world w = new_world(p, 2);
        double a = p.start_offset;
        w.ship.T = math::rotation(0, 2, a) * math::boost(1, 3, r);
        std::vector<double> when;
        auto got = scores_at(w, p, {0.3, 1, 2.5}, when);
        for (std::size_t i = 0; i < got.size(); ++i) {
            double predicted = std::atanh(std::cos(a) * std::tanh(when[i]) / std::cosh(r));
            EXPECT_NEAR(when[i] - got[i], when[i] - predicted, 1e-9) << "r " << r << " tau " << when[i];
            EXPECT_GT(when[i] - got[i], 0.1 * when[i]);
        }
    }
}

// Thrust is a velocity boost on the right of the ship frame: one tick of full thrust up is
// S L_24(accel dt) L_34(dt) before re-anchoring.
TEST(DsWorld, ThrustIsABoostOnTheRight)
{
    params p = quiet();
    world w = new_world(p, 3);
    math::mat4 before = w.ship.T;
    double dt = p.tick_time();
    step(w, p, {0, 1});
    math::mat4 want = math::ds_time(0) * before * math::boost(1, 3, p.accel * dt) * math::ds_time(dt);
    math::mat4 got = math::ds_time(w.ship.tb) * w.ship.T;  // undo the re-anchoring
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(got[i][j], want[i][j], 1e-12);
    EXPECT_NEAR(w.fuel, p.max_fuel - dt, 1e-12);
}

// Seen from the star, an object thrown out from it at rapidity r recedes on every later slice
// towards the horizon at pi/2, never past it, and the star's past light cone shows it ever
// older but never past its proper time atanh(1 / cosh r) (where x2 - x3 = cosh s - cosh r
// sinh s turns negative: those events are beyond the star's horizon for ever).
TEST(DsWorld, ObjectThrownAwayNeverComesBack)
{
    double r = 2.0, limit = std::atanh(1 / std::cosh(r));
    math::ds_frame thrown{math::boost(0, 3, r), 0};
    double last = 0, last_seen = -1;
    for (double t = 0.5; t <= 15; t += 0.5) {
        math::mat4 a = math::ds_relative({math::mat4::identity(), t}, thrown);
        auto c = math::ds_slice_crossing(a);
        ASSERT_TRUE(c);
        double d = std::atan2(std::hypot(c->event[0], c->event[1]), c->event[2]);
        EXPECT_GT(d, last);
        EXPECT_LT(d, std::acos(-1.0) / 2);
        last = d;
        auto seen = math::ds_cone_crossing(a, math::ds_cone::past);
        ASSERT_TRUE(seen) << t;
        EXPECT_GT(seen->t, last_seen);
        EXPECT_LT(seen->t, limit);
        last_seen = seen->t;
    }
    EXPECT_NEAR(last_seen, limit, 1e-6);
}

// The ship thrusting away until the star is beyond its horizon, then coasting: the star never
// comes back within reach, the score stays frozen, and the game ends as lost.
TEST(DsWorld, StarLostByThrustingAwayStaysLost)
{
    params p = quiet();
    p.lost_after = 1000;
    world w = new_world(p, 4);
    int ticks = 0;
    while (w.star_visible && ticks < 20000) {
        step(w, p, {1, 0});  // away: the star is in -x0
        ++ticks;
    }
    ASSERT_FALSE(w.star_visible) << "thrusting away for " << ticks << " ticks";
    double frozen = w.score;
    for (int i = 0; i < 3000; ++i) {
        step(w, p, {});
        ASSERT_FALSE(w.star_visible) << "came back after " << i << " ticks";
    }
    EXPECT_EQ(w.score, frozen);

    params q = p;
    q.lost_after = 0.5;
    world v = new_world(q, 4);
    while (!over(v) && v.ticks < 40000) step(v, q, {v.star_visible ? 1.0 : 0.0, 0});
    EXPECT_EQ(v.reason, "lost the home star");
}

// A bullet sent at the resting ship: the crash is found in the simulation at the exact contact
// time (against an independent bisection), the same at every tick rate.
TEST(DsWorld, CollisionAtExactContactTimeAtAnyTickRate)
{
    double a = 0.2, reach = 0.15;
    math::mat4 bullet = math::rotation(0, 2, 0.9) * math::boost(0, 3, -1.0);  // moving towards -x0
    // The ship's worldline in the bullet's coordinates, and the distance of its event at ship
    // time s from the bullet's centre in the bullet's rest frame (the event carried back along
    // the bullet's clock to the bullet's slice through it).
    math::mat4 ship_seen = math::isometry_inverse(math::ds_signature, bullet) * math::rotation(0, 2, a);
    auto dist = [&](double s) {
        math::vec4 y = ship_seen * math::vec4{{0, 0, std::cosh(s), std::sinh(s)}};
        math::vec4 back = math::ds_time(-std::atanh(y[3] / y[2])) * y;
        return std::atan2(std::hypot(back[0], back[1]), back[2]);
    };
    double lo = 0, hi = 1.2;  // it passes through the ship at about 1.25
    ASSERT_GT(dist(lo), reach);
    ASSERT_LT(dist(hi), reach);
    for (int i = 0; i < 200; ++i) {
        double mid = (lo + hi) / 2;
        (dist(mid) < reach ? hi : lo) = mid;
    }
    for (std::int64_t rate : {30, 60, 120, 1000}) {
        params p = quiet();
        p.tick_rate = rate;
        world w = new_world(p, 5);
        object o;
        o.T = bullet;
        o.tb = 0;
        w.objects.push_back(o);
        while (w.crashes == 0 && w.ship_time < 3) step(w, p, {});
        EXPECT_EQ(w.crashes, 1) << rate;
        EXPECT_NEAR(w.last_crash_time, hi, 1e-9) << rate;
        EXPECT_EQ(w.hp, p.max_hp - 1);
    }
}

// A seeded scripted run through the shell interface is bit-identical twice; another seed is not.
TEST(DsWorld, SeededScriptedRunIsBitIdentical)
{
    shell::settings s;
    shell::define_game_settings(s);
    auto run = [&](std::uint64_t seed) {
        auto g = make_game();
        g->reset(s, seed);
        std::vector<std::uint64_t> hashes;
        for (int t = 0; t < 7200 && !g->over(); ++t) {
            input::tick_command c;
            c.stick_x = static_cast<std::int16_t>((t / 97) % 3 == 0 ? -20000 : 9000);
            c.stick_y = static_cast<std::int16_t>((t / 131) % 2 == 0 ? 12000 : -15000);
            g->step(c);
            if (t % 60 == 0) hashes.push_back(g->state_hash());
        }
        return hashes;
    };
    auto first = run(42), second = run(42), other = run(43);
    EXPECT_EQ(first, second);
    EXPECT_NE(first, other);
}

// ds.waves turns the waves (not the pickups) off; the trace carries the dS fields.
TEST(DsWorld, WavesSettingAndTrace)
{
    shell::settings s;
    shell::define_game_settings(s);
    auto g = make_game();
    EXPECT_EQ(g->id(), "ds");
    g->reset(s, 9);
    auto& on = static_cast<game*>(g.get())->state();
    EXPECT_GT(on.objects.size(), 0u);
    ASSERT_EQ(s.set("ds.waves", "off"), "");
    g->reset(s, 9);
    for (int i = 0; i < 600; ++i) g->step({});
    int bullets = 0, pickups = 0;
    for (const object& o : static_cast<game*>(g.get())->state().objects)
        (o.kind == object_kind::bullet ? bullets : pickups) += 1;
    EXPECT_EQ(bullets, 0);
    EXPECT_GT(pickups, 0);  // pickups keep coming without waves
    shell::trace_record r;
    g->trace(r);
    EXPECT_EQ(r.game, "ds");
    EXPECT_NEAR(r.ship_pt, 600 * s.real("ds.simspeed") / 120, 1e-12);
    ASSERT_EQ(r.score.size(), 1u);
    EXPECT_NEAR(r.score[0], std::atanh(std::cos(0.2) * std::tanh(r.ship_pt)), 1e-9);
    EXPECT_FALSE(r.tile);
    EXPECT_EQ(r.hp, s.real("ds.max_hp"));
    EXPECT_FALSE(r.game_over);
    EXPECT_EQ(r.reason, "");
}

// A pickup on the ship's path is collected once: it fills its resource up to the maximum.
TEST(DsWorld, PickupIsCollectedAndCapped)
{
    params p = quiet();
    world w = new_world(p, 10);
    w.objects.clear();
    w.fuel = p.max_fuel - 1;  // a fuel tank holds more than 1: capped at the maximum
    w.oxygen = 10;
    for (resource what : {resource::fuel, resource::oxygen}) {
        object o;
        o.kind = object_kind::pickup;
        o.what = what;
        o.T = math::rotation(0, 2, 0.5) * math::boost(0, 3, -1.0);  // coming at the ship from +x0
        o.tb = 0;
        w.objects.push_back(o);
    }
    for (int i = 0; i < 600 && !w.objects.empty(); ++i) step(w, p, {});
    EXPECT_TRUE(w.objects.empty());
    EXPECT_EQ(w.fuel, p.max_fuel);
    EXPECT_NEAR(w.oxygen, 10 + p.tank_oxygen - w.ship_time, 0.01);
    EXPECT_EQ(w.crashes, 0);
}

// A seeded 10-minute game (72,000 ticks at 120 per second) through shell::game, with thrust,
// missiles, crashes and pickups, is bit-identical twice; another seed is not. Hull and oxygen
// are raised so that the game lasts the ten minutes. The pilot (keep_the_star) keeps the home
// star close and fires.
TEST(DsWorld, SeededTenMinuteGameIsBitIdentical)
{
    shell::settings s;
    shell::define_game_settings(s);
    ASSERT_EQ(s.set("ds.max_hp", "100"), "");
    ASSERT_EQ(s.set("ds.max_oxygen", "628"), "");
    ASSERT_EQ(s.set("ds.lost_after", "100"), "");
    struct outcome {
        std::vector<std::uint64_t> hashes;
        world end;
    };
    auto run = [&](std::uint64_t seed, std::int64_t ticks) {
        game g;
        g.reset(s, seed);
        outcome o;
        for (std::int64_t t = 0; t < ticks && !g.over(); ++t) {
            g.step(keep_the_star(g.state(), t));
            if (t % 600 == 599) o.hashes.push_back(g.state_hash());
        }
        o.end = g.state();
        return o;
    };
    outcome first = run(77, 72000);
    ASSERT_EQ(first.end.ticks, 72000) << first.end.reason;
    EXPECT_GT(first.end.crashes, 10);
    EXPECT_GT(first.end.hits, 0);
    EXPECT_GT(first.end.score, 100);
    // The ghosts' history covers the whole game: its states' stretches add up to the ship's
    // proper time from 0 (a figure of its memory is printed).
    double covered = 0;
    for (const ship_state& st : first.end.history) covered += st.duration;
    EXPECT_EQ(first.end.history.front().ship_time, 0);
    EXPECT_NEAR(covered, first.end.ship_time, 1e-9);
    std::printf("dS ten-minute game: %zu history states of %zu bytes (%.1f MB) for %lld ticks\n",
                first.end.history.size(), sizeof(ship_state),
                1e-6 * static_cast<double>(first.end.history.size() * sizeof(ship_state)),
                static_cast<long long>(first.end.ticks));
    outcome second = run(77, 72000);
    EXPECT_EQ(first.hashes, second.hashes);
    EXPECT_EQ(first.end.last_crash_time, second.end.last_crash_time);
    auto other = run(78, 6000).hashes;
    ASSERT_EQ(other.size(), 10u);
    for (std::size_t i = 0; i < other.size(); ++i) EXPECT_NE(other[i], first.hashes[i]);
}
