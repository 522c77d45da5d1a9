// Software debounce against synthetic bouncing edges, and the hub: player
// slots, latched taps, disconnect hold and resume.
#include <gtest/gtest.h>

#include <vector>

#include "input/debounce.h"
#include "input/hub.h"

using namespace input;

namespace {

constexpr std::int64_t ms = 1'000'000;
constexpr std::int64_t us = 1'000;

// A contact closing at `t` with `bounces` chatter edges 200 us apart.
void bouncing_edge(debouncer& d, std::int64_t t, bool to, int bounces)
{
    for (int i = 0; i < bounces; ++i) d.edge(t + i * 200 * us, (i % 2 == 0) == to);
    d.edge(t + bounces * 200 * us, to);
}

}  // namespace

TEST(InputDebounce, BouncingPressAndReleaseCountOnce)
{
    debouncer d(5 * ms);
    bouncing_edge(d, 100 * ms, true, 7);
    EXPECT_TRUE(d.level());  // taken at the first edge: no added latency
    d.update(110 * ms);
    debouncer::counts c = d.take();
    EXPECT_EQ(c.presses, 1);
    EXPECT_EQ(c.releases, 0);
    bouncing_edge(d, 200 * ms, false, 9);
    EXPECT_FALSE(d.level());
    d.update(210 * ms);
    c = d.take();
    EXPECT_EQ(c.presses, 0);
    EXPECT_EQ(c.releases, 1);
}

TEST(InputDebounce, TapShorterThanTheIntervalIsNeverLost)
{
    debouncer d(5 * ms);
    d.edge(0, true);
    d.edge(1 * ms, false);  // released inside the lock
    EXPECT_TRUE(d.level());
    d.update(4 * ms);
    EXPECT_TRUE(d.level());
    d.update(5 * ms);  // the lock ends: the release is taken
    EXPECT_FALSE(d.level());
    debouncer::counts c = d.take();
    EXPECT_EQ(c.presses, 1);
    EXPECT_EQ(c.releases, 1);
}

TEST(InputDebounce, ReleaseInsideTheLockSurvivesANewPressAfterIt)
{
    // Press, release within the lock, no poll, then a new press after the
    // lock: the release between them must still be counted.
    debouncer d(5 * ms);
    d.edge(0, true);
    d.edge(2 * ms, false);
    d.edge(20 * ms, true);
    debouncer::counts c = d.take();
    EXPECT_EQ(c.presses, 2);
    EXPECT_EQ(c.releases, 1);
    EXPECT_TRUE(d.level());
}

TEST(InputDebounce, ChatterEndingReleasedEndsReleased)
{
    // Worst case: edges every 1 ms for 50 ms, the last one a release.
    debouncer d(5 * ms);
    bool level = false;
    for (int i = 0; i < 50; ++i) d.edge(i * ms, level = !level);
    d.edge(50 * ms, false);
    d.update(60 * ms);
    EXPECT_FALSE(d.level());
    debouncer::counts c = d.take();
    EXPECT_EQ(c.presses, c.releases);
    EXPECT_GE(c.presses, 1);
    EXPECT_LE(c.presses, 10);  // at most one change per 5 ms lock
}

TEST(InputDebounce, ClockGoingBackIsClamped)
{
    debouncer d(5 * ms);
    d.edge(10 * ms, true);
    d.edge(3 * ms, false);  // earlier than the last edge: treated as 10 ms
    d.update(15 * ms);
    EXPECT_FALSE(d.level());
    EXPECT_EQ(d.take().releases, 1);
}

TEST(InputDebounce, ZeroIntervalFollowsEveryEdge)
{
    debouncer d(0);
    d.edge(0, true);
    d.edge(0, false);
    d.edge(1, true);
    debouncer::counts c = d.take();
    EXPECT_EQ(c.presses, 2);
    EXPECT_EQ(c.releases, 1);
}

namespace {

gamepad_state pressing(pad_button b)
{
    gamepad_state g;
    g.buttons = 1u << static_cast<unsigned>(b);
    return g;
}

}  // namespace

TEST(InputHub, TwoPadsTwoPlayersAndATapBetweenTicks)
{
    hub h(default_action_map());
    h.pad_added(1, "pad one");
    h.pad_added(2, "pad two");
    h.pad_added(3, "pad three");
    EXPECT_EQ(h.player_of(1), 0);
    EXPECT_EQ(h.player_of(2), 1);
    EXPECT_EQ(h.player_of(3), -1);
    h.pad_state(2, pressing(pad_button::a));
    h.pad_state(2, gamepad_state{});  // released before the tick
    h.pad_state(1, pressing(pad_button::start));
    tick_input in = h.take();
    EXPECT_FALSE(in.hold);
    EXPECT_EQ(in.player[0].buttons, bit(action::pause) | bit(action::start));
    EXPECT_EQ(in.player[1].buttons, bit(action::fire) | bit(action::menu_ok));
    in = h.take();
    EXPECT_EQ(in.player[1].buttons, 0u);
    EXPECT_EQ(in.player[0].buttons, bit(action::pause) | bit(action::start));  // still held
}

TEST(InputHub, DisconnectHoldsUntilThePadReturnsAndAButtonIsPressed)
{
    hub h(default_action_map());
    h.pad_added(1, "DualSense");
    h.digital_actions(0, bit(action::fire), 0);
    EXPECT_EQ(h.take().player[0].buttons, bit(action::fire));
    h.pad_removed(1);
    tick_input in = h.take();
    EXPECT_TRUE(in.hold);
    EXPECT_EQ(in.notice, "player 1: pad disconnected - plug it back in (Enter goes on without it)");
    EXPECT_EQ(in.player[0].buttons, 0u);  // nothing reaches the game while held
    h.digital_actions(0, bit(action::quit), bit(action::quit));
    EXPECT_EQ(h.take().player[0].buttons, bit(action::quit));  // except quit
    h.digital_actions(0, 0, 0);
    h.pad_added(7, "DualSense");
    in = h.take();
    EXPECT_TRUE(in.hold);
    EXPECT_EQ(in.notice, "player 1: DualSense connected - press a button to go on");
    h.pad_state(7, pressing(pad_button::x));
    in = h.take();
    EXPECT_FALSE(in.hold);
    EXPECT_EQ(h.player_of(7), 0);
}

TEST(InputHub, SparePadTakesOverAndEnterGivesUpASlot)
{
    hub h(default_action_map());
    h.pad_added(1, "one");
    h.pad_added(2, "two");
    h.pad_added(3, "three");
    h.pad_removed(2);
    tick_input in = h.take();
    EXPECT_TRUE(in.hold);
    EXPECT_EQ(in.notice, "player 2: three connected - press a button to go on");
    h.pad_removed(3);
    EXPECT_TRUE(h.take().hold);
    h.digital_actions(1, bit(action::menu_ok), bit(action::menu_ok));
    in = h.take();
    EXPECT_FALSE(in.hold);
    EXPECT_EQ(h.player_of(1), 0);
    h.pad_added(4, "four");  // the freed slot is empty again: taken at once
    EXPECT_EQ(h.player_of(4), 1);
}
