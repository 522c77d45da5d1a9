// AdS turrets: what they see, the closed-form intercept, and the first shot at a coasting ship.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "ads/turret.h"
#include "ads_support.h"
#include "math/crossing.h"

namespace {

using input::action;
constexpr double pi = std::numbers::pi;

math::shift_matrix random_geodesic(std::mt19937_64& g, double max_distance, double max_rapidity)
{
    std::uniform_real_distribution<double> angle(0, 2 * pi), dist(0, max_distance), rap(0, max_rapidity);
    return math::lift(math::left_translation(ads_test::slice_point(dist(g), angle(g)))) * math::time_shift(angle(g)) *
           math::lift(ads::spin_to(angle(g))) * math::lift(math::boost(0, 2, rap(g)));
}

// The intercept's missile event and the target's event are the same point of the cover.
TEST(AdsTurret, TheInterceptMeetsTheTargetAtThePredictedProperTimes)
{
    std::mt19937_64 g(5);
    int solved = 0;
    for (int i = 0; i < 300; ++i) {
        math::shift_matrix from = random_geodesic(g, 0.5, 0.2), target = random_geodesic(g, 1.5, 1.5);
        auto aim = ads::solve_intercept(from, target, 3);
        if (!aim) continue;
        ++solved;
        EXPECT_GT(aim->missile_time, 0);
        EXPECT_LT(aim->missile_time, pi);
        EXPECT_GE(aim->target_time, 0);
        math::shift_matrix missile = from * math::lift(ads::spin_to(aim->direction) * math::boost(0, 2, 3));
        math::shift_point a = math::worldline_event(missile, math::shift::of(aim->missile_time));
        math::shift_point b = math::worldline_event(target, math::shift::of(aim->target_time));
        math::vec4 pa = math::wrapped(a), pb = math::wrapped(b);
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(pa[k], pb[k], 1e-9) << i;
        EXPECT_NEAR(a.h.value(), b.h.value(), 1e-9) << i;  // the same sheet of the cover
    }
    EXPECT_GT(solved, 200);
}

// With a long, thrust-made history (a record per thrust tick), the sighting is the state on
// the past light cone, as a plain backward scan of the records finds it.
TEST(AdsTurret, SightingsFromALongHistory)
{
    ads::world w;
    ads_test::start(w, {{"ads.rock_density", "0"}, {"ads.accel", "1"}});
    for (int t = 0; t < 900; ++t) {
        double a = 0.02 * t;
        ads::step(w, ads_test::command({}, t % 2 ? std::cos(a) : 0, t % 2 ? std::sin(a) : 0));
    }
    ASSERT_GT(w.history.size(), 400u);
    int checked = 0;
    for (double k : {-1.0, 0.5, 1.5, 2.5, 3.5, 4.5}) {
        math::shift_matrix eye = math::lift(math::left_translation(ads_test::slice_point(0.4, 0.3))) * math::time_shift(k);
        eye = *ads::near_frame(w, tiling::origin_tile) * eye;
        auto seen = ads::latest_seen(w, eye);
        // the oracle: the last record in the eye's past, scanning from the end
        math::shift_point e = math::apply(eye, math::shift_point{});
        int last = -1;
        for (std::size_t i = w.history.size(); i-- > 0;) {
            const math::shift_matrix* tile = ads::near_frame(w, w.history[i].state.tile);
            if (!tile) continue;
            if (math::relation(e, math::apply(*tile * w.history[i].state.at, math::shift_point{})) == math::causal::past) {
                last = static_cast<int>(i);
                break;
            }
        }
        ASSERT_EQ(seen.has_value(), last >= 0) << k;
        if (!seen) continue;
        ++checked;
        EXPECT_GE(seen->pt, w.history[last].pt);
        if (last + 1 < static_cast<int>(w.history.size())) {
            EXPECT_LE(seen->pt, w.history[last + 1].pt + 1e-12);
        }
        math::shift_point p = math::apply(math::inverse(eye), math::apply(seen->frame, math::shift_point{}));
        EXPECT_NEAR(math::wrapped(p)[3], 1, 1e-9) << k;
    }
    EXPECT_GE(checked, 4);
}

// A turret at slice distance 0.9 from a ship that coasts (at rest, or after one push): the
// ship's state it sees is on its past light cone, and its first missile hits the ship at the
// predicted proper time (a little before: the contact is at the sum of the radii).
TEST(AdsTurret, AFirstShotAtACoastingShipHitsIt)
{
    for (double push : {0.0, 0.5}) {
        ads::world w;
        std::string fuel = std::to_string(push);
        ads_test::start(w, {{"ads.invincibility", "0"}, {"ads.rock_density", "0"}, {"game.creature_scale", "0.2"}, {"ads.max_fuel", fuel.c_str()},
                            {"ads.accel", "30"}});
        ads::object turret;
        turret.what = ads::kind::turret;
        turret.where = {tiling::origin_tile, math::lift(math::left_translation(ads_test::slice_point(0.9, 1.0)))};
        std::int32_t t_index = ads::add_object(w, turret);
        ads::refresh_near(w);
        if (push > 0) ads::step(w, ads_test::command({action::thrust_up}));
        double predicted = -1;
        std::int32_t first_missile = -1;
        for (int t = 0; t < 3000 && w.events.empty(); ++t) {
            ads::step(w, {});
            if (first_missile < 0 && w.objects.back().what == ads::kind::turret_missile) {
                first_missile = static_cast<std::int32_t>(w.objects.size() - 1);
                double k = w.objects[t_index].last_shot;
                math::shift_matrix eye = *ads::near_frame(w, tiling::origin_tile) * turret.where.at * math::time_shift(k);
                auto seen = ads::latest_seen(w, eye);
                ASSERT_TRUE(seen);
                math::shift_point s = math::apply(math::inverse(eye), math::apply(seen->frame, math::shift_point{}));
                EXPECT_NEAR(math::wrapped(s)[3], 1, 1e-9);  // null: on the light cone
                EXPECT_LE(s.h.value(), 0);                  // and in the past
                EXPECT_GT(s.h.value(), -pi / 2);
                auto aim = ads::solve_intercept(eye, seen->frame, w.r.missile_rapidity);
                ASSERT_TRUE(aim);
                predicted = seen->pt + aim->target_time;
                EXPECT_EQ(k, 1.0);  // its first whole unit of proper time after it came into view
            }
        }
        ASSERT_EQ(w.events.size(), 1u) << push;
        const ads::event& e = w.events[0];
        EXPECT_EQ(e.what, ads::event::type::ship_hit);
        EXPECT_EQ(e.b, first_missile);
        EXPECT_LE(e.time_a, predicted + 1e-9);
        EXPECT_GT(e.time_a, predicted - 0.03);
        EXPECT_EQ(w.hp, w.r.max_hp - 1);
        EXPECT_EQ(w.last_crash, "hit by a missile");
    }
}

// At most one shot per unit of the turret's own proper time, at its whole times.
TEST(AdsTurret, FiresAtMostOncePerUnitOfItsProperTime)
{
    ads::world w;
    ads_test::start(w, {{"ads.invincibility", "6"}});
    ads::object turret;
    turret.what = ads::kind::turret;
    turret.where = {tiling::origin_tile, math::lift(math::left_translation(ads_test::slice_point(0.6, 2.0)))};
    std::int32_t t_index = ads::add_object(w, turret);
    ads::refresh_near(w);
    std::vector<double> shots;
    double last = w.objects[t_index].last_shot;
    while (w.ship_pt < 10) {
        ads::step(w, {});
        if (w.objects[t_index].last_shot != last) shots.push_back(last = w.objects[t_index].last_shot);
    }
    ASSERT_GE(shots.size(), 8u);
    for (std::size_t i = 0; i < shots.size(); ++i) {
        EXPECT_EQ(shots[i], std::floor(shots[i]));
        if (i > 0) {
            EXPECT_GE(shots[i] - shots[i - 1], 1.0);
        }
    }
    std::size_t missiles = 0;
    for (const ads::object& o : w.objects) missiles += o.what == ads::kind::turret_missile;
    EXPECT_EQ(missiles, shots.size());
    // Ship and turret at rest: every shot leaves in the same direction of the turret's body
    // frame, and the barrel (aim, tracked every tick) points that way too.
    const ads::object& last_missile = w.objects.back();
    math::mat4 v = math::wrapped(math::inverse(turret.where.at * math::time_shift(shots.back())) * last_missile.where.at);
    double fired = std::atan2(v[1][2], v[0][2]);
    EXPECT_NEAR(std::remainder(w.objects[t_index].aim - fired, 2 * pi), 0, 1e-9);
    EXPECT_GT(std::hypot(v[0][2], v[1][2]), 1);  // a fast missile: sinh 3
}

}  // namespace
