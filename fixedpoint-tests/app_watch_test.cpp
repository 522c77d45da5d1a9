// Watching replays in the application: pause, one tick back and forward,
// speeds, reverse play, the end and a divergence (paused there, left with
// back), the Replays menu entry, and the observers (ship, objects, free
// camera flown with the direction keys) of a watchable game.
#include <gtest/gtest.h>

#include "app_driver.h"
#include "shell/replay.h"

namespace {

using input::action;

// A finished toy game of 128 ticks (its recording kept in /data).
struct recorded_game {
    app_fixture player;
    shell::replay replay;
    recorded_game()
    {
        player.settings.set("ads.max_oxygen", "1");
        player.press(action::menu_ok);
        player.press(action::menu_ok);
        for (int t = 0; t < 200; ++t) {
            input::tick_command c;
            c.stick_x = static_cast<std::int16_t>(t * 300 - 20000);
            player.app->tick(c);
        }
        replay = *player.app->last_replay();
    }
};

std::uint64_t hash_after(const shell::replay& r, const shell::settings& s, std::int64_t ticks)
{
    toy_game g;
    g.reset(s, r.header.seed);
    shell::replay_player p(r);
    for (std::int64_t t = 0; t < ticks; ++t) g.step(p.next());
    return g.state_hash();
}

std::int64_t tick_of(const app_fixture& f) { return f.app->watching()->line->tick(); }

void hold(app_fixture& f, action a, int ticks)
{
    input::tick_command c;
    c.buttons = input::bit(a);
    for (int i = 0; i < ticks; ++i) f.app->tick(c);
}

TEST(AppWatch, PauseStepsBackAndForwardToTheRecordedStates)
{
    recorded_game g;
    ASSERT_EQ(g.replay.ticks, 128u);
    app_fixture v;
    v.settings.set("ads.max_oxygen", "1");
    ASSERT_EQ(v.app->watch(g.replay, "r.rhr"), "");
    v.idle(50);
    EXPECT_EQ(tick_of(v), 50);
    v.press(action::pause);  // the press's own tick already counts as paused
    EXPECT_TRUE(v.app->watching()->control.paused());
    std::int64_t at = tick_of(v);
    v.idle(30);
    EXPECT_EQ(tick_of(v), at);
    v.press(action::rotate_left);
    v.press(action::rotate_left);
    EXPECT_EQ(tick_of(v), at - 2);
    EXPECT_EQ(v.app->watching()->line->current().state_hash(), hash_after(g.replay, v.settings, at - 2));
    v.press(action::rotate_right);
    EXPECT_EQ(tick_of(v), at - 1);
    EXPECT_EQ(v.app->watching()->line->current().state_hash(), hash_after(g.replay, v.settings, at - 1));
    // Held, a step repeats after the delay.
    hold(v, action::rotate_left, 100);
    v.idle();
    EXPECT_LT(tick_of(v), at - 5);
}

TEST(AppWatch, SpeedsAndReversePlay)
{
    recorded_game g;
    app_fixture v;
    ASSERT_EQ(v.app->watch(g.replay, "r.rhr"), "");
    v.idle(10);
    v.press(action::rotate_right);  // 2x
    EXPECT_EQ(v.app->watching()->control.speed_text(), "2x");
    std::int64_t at = tick_of(v);
    v.idle(10);
    EXPECT_EQ(tick_of(v), at + 20);
    for (int i = 0; i < 5; ++i) v.press(action::rotate_left);  // down to 1/4x
    EXPECT_EQ(v.app->watching()->control.speed_text(), "1/4x");
    at = tick_of(v);
    v.idle(40);
    EXPECT_EQ(tick_of(v), at + 10);
    v.press(action::rotate_right);
    v.press(action::rotate_right);  // 1x
    v.press(action::fire);           // backwards
    EXPECT_TRUE(v.app->watching()->control.reverse());
    at = tick_of(v);
    v.idle(20);
    EXPECT_EQ(tick_of(v), at - 20);
    EXPECT_EQ(v.app->watching()->line->current().state_hash(), hash_after(g.replay, g.player.settings, at - 20));
    v.idle(200);  // stops at tick 0
    EXPECT_EQ(tick_of(v), 0);
    EXPECT_FALSE(v.app->quit());
}

TEST(AppWatch, ADivergenceStopsThereAndBackLeaves)
{
    recorded_game g;
    shell::replay bad = g.replay;
    bad.hashes[1] ^= 1;  // the state after 60 ticks
    app_fixture v;
    ASSERT_EQ(v.app->watch(bad, "bad.rhr"), "");
    v.idle(300);
    EXPECT_TRUE(v.app->diverged());
    EXPECT_EQ(tick_of(v), 60);
    EXPECT_TRUE(v.app->watching()->control.paused());
    EXPECT_FALSE(v.app->quit());
    v.press(action::rotate_left);  // what led to it can be looked at
    EXPECT_EQ(tick_of(v), 59);
    v.press(action::menu_back);
    EXPECT_TRUE(v.app->quit());
}

TEST(AppWatch, TheReplaysMenuShowsTheLastGameAndReturnsToTheTitle)
{
    recorded_game g;
    app_fixture f;
    f.files.files = g.player.files.files;  // the same data directory
    for (int i = 0; i < 10 && f.app->flow().items()[f.app->flow().cursor()] != "Replays"; ++i)
        f.press(action::menu_down);
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->flow().current(), shell::screen::replays);
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->current_view(), app::view::demo);
    f.idle(20);
    EXPECT_GT(tick_of(f), 10);
    f.press(action::menu_back);
    EXPECT_FALSE(f.app->quit());
    EXPECT_EQ(f.app->current_view(), app::view::menu);
    EXPECT_EQ(f.app->flow().current(), shell::screen::replays);
    f.press(action::menu_down);
    f.press(action::menu_ok);  // no dS game recorded: a notice, no replay
    EXPECT_EQ(f.app->current_view(), app::view::menu);
}

TEST(AppWatch, ObserversCycleAndTheFreeCameraFlies)
{
    recorded_game g;
    app_fixture v;
    ASSERT_EQ(v.app->watch(g.replay, "r.rhr"), "");
    v.press(action::pause);
    using kind = shell::observer::kind;
    auto seen = [&] { return v.app->watching()->seen_by; };
    auto picture = [&] {
        guarded_canvas c(320, 240);
        render::painter p(c.picture());
        v.app->draw(p);
        EXPECT_TRUE(c.guard_intact());
        std::vector<std::uint32_t> px;
        for (int y = 0; y < 240; ++y)
            for (int x = 0; x < 320; ++x) px.push_back(c.picture().row(y)[x]);
        return px;
    };
    EXPECT_EQ(seen().what, kind::ship);
    auto from_ship = picture();
    v.press(action::projection);
    EXPECT_EQ(seen().what, kind::object);
    EXPECT_EQ(seen().object, 0u);
    EXPECT_NE(picture(), from_ship);
    v.press(action::projection);
    EXPECT_EQ(seen().object, 1u);
    v.press(action::projection);
    EXPECT_EQ(seen().what, kind::free_camera);
    ASSERT_NE(v.app->watching()->camera, nullptr);
    auto still = picture();
    hold(v, action::thrust_right, 120);  // paused replay, moving camera
    v.idle(60);
    EXPECT_NE(picture(), still);
    v.press(action::projection);
    EXPECT_EQ(seen().what, kind::ship);
    EXPECT_EQ(v.app->watching()->camera, nullptr);
}

TEST(AppWatch, ThePauseMenuReviewsTheGameSoFarAndResumesIt)
{
    app_fixture f;
    f.press(action::menu_ok);
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->current_view(), app::view::playing);
    input::tick_command c;
    c.stick_x = 12000;
    for (int i = 0; i < 90; ++i) f.app->tick(c);
    std::uint64_t live = f.app->running()->state_hash();
    f.press(action::pause);
    ASSERT_EQ(f.app->flow().current(), shell::screen::pause_menu);
    f.press(action::menu_down);
    ASSERT_EQ(f.app->flow().items()[f.app->flow().cursor()], "Review");
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->current_view(), app::view::demo);
    const auto* w = f.app->watching();
    std::int64_t end = w->line->end();
    EXPECT_EQ(w->line->tick(), end);
    EXPECT_EQ(w->line->current().state_hash(), live);
    f.press(action::rotate_left);
    f.press(action::rotate_left);
    EXPECT_EQ(f.app->watching()->line->tick(), end - 2);
    f.press(action::rotate_right);
    f.press(action::rotate_right);
    EXPECT_EQ(f.app->watching()->line->current().state_hash(), live) << "re-simulated to the paused state";
    f.press(action::menu_back);
    EXPECT_EQ(f.app->current_view(), app::view::menu);
    EXPECT_EQ(f.app->flow().current(), shell::screen::pause_menu);
    EXPECT_EQ(f.app->running()->state_hash(), live) << "the paused game did not move";
    EXPECT_FALSE(f.app->quit());
    f.press(action::menu_up);
    f.press(action::menu_ok);  // Resume
    EXPECT_EQ(f.app->current_view(), app::view::playing);
}

}  // namespace
