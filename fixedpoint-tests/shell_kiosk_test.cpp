// The kiosk supervisor: attract mode after idling, its cycle, return on
// input, abandoned games, credits, and the service combination.
#include <gtest/gtest.h>

#include "shell/game_settings.h"
#include "shell/kiosk.h"

namespace {

using input::action;
using shell::kiosk_event;
using shell::kiosk_screen;

shell::kiosk_config small_config(bool credits = false)
{
    shell::kiosk_config c;
    c.attract_after = 100;
    c.idle_timeout = 200;
    c.scores_page = 50;
    c.demo_limit = 300;
    c.service_hold = 30;
    c.credits_required = credits;
    return c;
}

input::tick_command press(action a)
{
    input::tick_command c;
    c.buttons = input::bit(a);
    return c;
}

// Runs idle ticks; returns the tick (1-based) of the first event, or 0.
int idle_until_event(shell::kiosk& k, int limit, kiosk_event& event)
{
    for (int t = 1; t <= limit; ++t)
        if ((event = k.tick({})) != kiosk_event::none) return t;
    return 0;
}

TEST(ShellKiosk, AttractModeStartsAfterIdlingAndCycles)
{
    shell::kiosk k(small_config());
    kiosk_event e;
    EXPECT_EQ(idle_until_event(k, 1000, e), 100);
    EXPECT_EQ(e, kiosk_event::start_attract);
    EXPECT_EQ(k.screen(), kiosk_screen::attract);
    EXPECT_EQ(k.item(), shell::attract_item::demo_ads);
    EXPECT_EQ(k.demo_finished(), kiosk_event::next_attract);
    EXPECT_EQ(k.item(), shell::attract_item::scores_ads);
    EXPECT_EQ(idle_until_event(k, 1000, e), 50);  // the scores page time
    EXPECT_EQ(k.item(), shell::attract_item::demo_ds);
    EXPECT_EQ(idle_until_event(k, 1000, e), 300);  // a demo that never reports its end
    EXPECT_EQ(k.item(), shell::attract_item::scores_ds);
    EXPECT_EQ(k.demo_finished(), kiosk_event::none);  // not showing a demo
    EXPECT_EQ(idle_until_event(k, 1000, e), 50);
    EXPECT_EQ(k.item(), shell::attract_item::demo_ads);  // round again
}

TEST(ShellKiosk, AnyInputReturnsToTheTitleButStickDriftDoesNot)
{
    shell::kiosk k(small_config());
    kiosk_event e;
    idle_until_event(k, 1000, e);
    input::tick_command drift;
    drift.stick_x = 3000;
    EXPECT_EQ(k.tick(drift), kiosk_event::none);
    EXPECT_EQ(k.screen(), kiosk_screen::attract);
    EXPECT_EQ(k.tick(press(action::fire)), kiosk_event::show_title);
    EXPECT_EQ(k.screen(), kiosk_screen::title);
    EXPECT_EQ(idle_until_event(k, 1000, e), 100);  // the idle count starts again
}

TEST(ShellKiosk, IdleGameIsAbandoned)
{
    shell::kiosk k(small_config());
    ASSERT_TRUE(k.start_game());
    EXPECT_EQ(k.screen(), kiosk_screen::playing);
    for (int t = 0; t < 150; ++t) k.tick({});
    k.tick(press(action::thrust_up));  // someone is playing
    kiosk_event e;
    EXPECT_EQ(idle_until_event(k, 1000, e), 200);
    EXPECT_EQ(e, kiosk_event::abandon_game);
    EXPECT_EQ(k.screen(), kiosk_screen::title);
}

TEST(ShellKiosk, CreditsAreCountedOnCoinEdgesAndSpentPerGame)
{
    shell::kiosk k(small_config(true));
    EXPECT_FALSE(k.start_game());
    k.tick(press(action::coin));
    k.tick(press(action::coin));  // still held: one coin
    k.tick({});
    k.tick(press(action::coin));
    EXPECT_EQ(k.credits(), 2);
    EXPECT_TRUE(k.start_game());
    EXPECT_EQ(k.credits(), 1);
    EXPECT_FALSE(k.start_game());  // already playing
    k.game_finished();
    EXPECT_EQ(k.screen(), kiosk_screen::title);
    EXPECT_TRUE(k.start_game());
    k.game_finished();
    EXPECT_FALSE(k.start_game());
}

TEST(ShellKiosk, ServiceScreenNeedsTheCombinationHeld)
{
    shell::kiosk k(small_config());
    input::tick_command both = press(action::start);
    both.buttons |= input::bit(action::menu_back);
    EXPECT_FALSE(k.quit_allowed());
    for (int t = 0; t < 29; ++t) EXPECT_EQ(k.tick(both), kiosk_event::none);
    k.tick({});  // released too early
    for (int t = 0; t < 29; ++t) EXPECT_EQ(k.tick(both), kiosk_event::none);
    EXPECT_EQ(k.tick(both), kiosk_event::enter_service);
    EXPECT_TRUE(k.quit_allowed());
    for (int t = 0; t < 100; ++t) EXPECT_EQ(k.tick(both), kiosk_event::none);  // no repeat, no attract
    k.leave_service();
    EXPECT_EQ(k.screen(), kiosk_screen::title);
    EXPECT_FALSE(k.quit_allowed());
}

// A cabinet left on the service screen goes back to the title after the
// idle timeout, and on to the attract mode after the title's idle time.
TEST(ShellKiosk, ServiceScreenLeftAloneReturnsToTheTitle)
{
    shell::kiosk k(small_config());
    input::tick_command both = press(action::start);
    both.buttons |= input::bit(action::menu_back);
    for (int t = 0; t < 30; ++t) k.tick(both);
    ASSERT_EQ(k.screen(), kiosk_screen::service);
    kiosk_event e;
    EXPECT_EQ(idle_until_event(k, 150, e), 0);
    k.tick(press(action::menu_down));  // the technician is still there
    EXPECT_EQ(idle_until_event(k, 1000, e), 200);
    EXPECT_EQ(e, kiosk_event::show_title);
    EXPECT_EQ(k.screen(), kiosk_screen::title);
    EXPECT_FALSE(k.quit_allowed());
    EXPECT_EQ(idle_until_event(k, 1000, e), 100);
    EXPECT_EQ(e, kiosk_event::start_attract);
}

TEST(ShellKiosk, ConfigComesFromTheSettings)
{
    shell::settings s;
    shell::define_game_settings(s);
    s.set("kiosk.attract_after", "30");
    s.set("kiosk.credits", "true");
    shell::kiosk_config c = shell::kiosk_config_from(s, 120);
    EXPECT_EQ(c.attract_after, 3600);
    EXPECT_EQ(c.idle_timeout, 90 * 120);
    EXPECT_EQ(c.scores_page, 1200);
    EXPECT_TRUE(c.credits_required);
}

}  // namespace
