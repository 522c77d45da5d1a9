// What a view keeps from frame to frame (the wrapped tile frames, the disk's rim, the bodies'
// shapes) changes nothing that is drawn: a view drawn frame after frame gives the pixels a view
// drawn once from scratch gives, also after the ship changed tile and the rules changed size.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "ads/draw_scene.h"
#include "ads/game.h"
#include "ads_support.h"
#include "render/canvas.h"

namespace {

using input::action;

// The view from the ship in `v` (its kept memory as it is) into a fresh canvas.
render::canvas frame(const ads::game& g, const ads::view_options& v, int w, int h)
{
    render::canvas c(w, h);
    render::painter p(c.view());
    ads::draw_view(p, g.state(), v, ads::ship_observer(g.state(), v), {});
    return c;
}

std::size_t differing(const render::canvas& a, const render::canvas& b)
{
    std::size_t n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) n += a.row(y)[x] != b.row(y)[x];
    return n;
}

std::size_t lit(const render::canvas& a)
{
    std::size_t n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) n += a.row(y)[x] != 0;
    return n;
}

TEST(AdsViewCache, KeptMemoryDrawsWhatAFreshViewDraws)
{
    for (const char* scale : {"1", "1.5"}) {
        ads::game g;
        g.reset(ads_test::game_settings({{"ads.rock_density", "1"}, {"game.creature_scale", scale}}), 11);
        ads::view_options kept = g.view();  // drawn every few ticks, as a running game does
        tiling::tile_id first_tile = g.state().ship.tile;
        bool changed_tile = false;
        for (int t = 0; t < 1200; ++t) {
            bool thrust = t % 300 < 40;
            g.step(thrust ? ads_test::command({t < 600 ? action::thrust_up : action::thrust_left}) : input::tick_command{});
            if (t % 100 != 99) continue;
            changed_tile = changed_tile || g.state().ship.tile != first_tile;
            for (int size = 0; size < 2; ++size) {
                int w = size ? 800 : 320, h = size ? 480 : 200;
                render::canvas warm = frame(g, kept, w, h);
                ads::view_options fresh = g.view();  // a copy keeps nothing
                render::canvas cold = frame(g, fresh, w, h);
                EXPECT_GT(lit(cold), static_cast<std::size_t>(w * h / 10)) << "tick " << t;
                EXPECT_EQ(differing(warm, cold), 0u) << "tick " << t << ", " << w << "x" << h << ", scale " << scale;
            }
        }
        EXPECT_TRUE(changed_tile) << "the ship should have crossed into another tile";
    }
}

// The kept memory follows a change of the world it draws: a view kept from one game draws
// another game (other rules, other tiles) as a fresh view does.
TEST(AdsViewCache, KeptMemoryFollowsAnotherWorld)
{
    ads::game a, b;
    a.reset(ads_test::game_settings({{"ads.rock_density", "1"}}), 3);
    b.reset(ads_test::game_settings({{"ads.rock_density", "1"}, {"game.creature_scale", "2"}}), 8);
    for (int t = 0; t < 200; ++t) b.step(t < 30 ? ads_test::command({action::thrust_right}) : input::tick_command{});
    ads::view_options kept = a.view();
    render::canvas seen_a = frame(a, kept, 640, 480);
    render::canvas warm = frame(b, kept, 640, 480);
    ads::view_options fresh = b.view();
    render::canvas cold = frame(b, fresh, 640, 480);
    EXPECT_GT(differing(seen_a, cold), 1000u);
    EXPECT_EQ(differing(warm, cold), 0u);
}

}  // namespace

namespace {

// The life cull of timed bodies never hides a body whose exact time is inside its life: for
// times t of a wide range, the wrapped time remainder(t, 2 pi) passes for every life that holds
// t or t plus or minus whole turns, and is refused for a short life just after t.
TEST(AdsViewCache, TheLifeCullKeepsEveryTimeInsideTheLife)
{
    constexpr double turn = 2 * std::numbers::pi;
    std::size_t cases = 0;
    for (int i = 0; i < 20000; ++i) {
        double t = -500 + 1000 * ((i * 7919) % 20000) / 20000.0 + 1e-3 * (i % 7);
        double wrapped = std::remainder(t, turn);
        double length = 0.01 + 0.5 * (i % 13);  // 0.01 to 6.01, all shorter than a turn
        for (double before : {0.0, 0.3 * length, length - 1e-9})  // t at the start, inside, at the end
            for (int turns : {-2, 0, 1}) {
                double start = t + turns * turn - before;
                ++cases;
                EXPECT_TRUE(ads::may_read(wrapped, start, start + length)) << t << " " << length << " " << turns;
            }
        // Starting 0.005 after t, shorter than a turn less 0.005: no whole turn from t reaches it.
        EXPECT_FALSE(ads::may_read(wrapped, t + 0.005, t + 0.005 + length)) << t << " " << length;
        EXPECT_TRUE(ads::may_read(wrapped, t - 1e9, t + 1e9));  // longer than a turn
        EXPECT_TRUE(ads::may_read(wrapped, -std::numeric_limits<double>::infinity(), t - 10));
    }
    EXPECT_EQ(cases, 180000u);
}

}  // namespace
