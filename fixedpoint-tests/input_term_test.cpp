// Terminal key decoding: escape sequences, reads cut mid-sequence, held
// keys bridging the autorepeat delay, Ctrl-C.
#include <gtest/gtest.h>

#include <string_view>

#include "input/action_map.h"
#include "input/term_keys.h"

using namespace input;

namespace {

constexpr std::int64_t ms = 1'000'000;

void feed(term_decoder& d, std::string_view s, std::int64_t t)
{
    d.feed(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), t);
}

}  // namespace

TEST(InputTerminal, SequencesBecomeKeyCodes)
{
    term_decoder d;
    feed(d, "\x1b[A\x1bOB\x1b[C\x1b[1;5D \r\tQ7\x1b[21~\x1b[3~\x1bOP", 0);
    auto p = d.take_pressed();
    for (const char* k : {"up", "down", "right", "left", "space", "enter", "tab", "q", "7", "f10", "delete", "f1"})
        EXPECT_TRUE(p[key_of_name(k)]) << k;
    EXPECT_EQ(p.count(), 12u);
    EXPECT_EQ(d.unknown(), 0u);
    EXPECT_FALSE(d.interrupted());
}

TEST(InputTerminal, SequenceCutBetweenReadsAndLoneEscape)
{
    term_decoder d;
    feed(d, "\x1b[2", 0);
    EXPECT_TRUE(d.take_pressed().none());
    feed(d, "4~", 1 * ms);
    EXPECT_TRUE(d.take_pressed()[key_of_name("f12")]);
    feed(d, "\x1b", 2 * ms);
    EXPECT_TRUE(d.take_pressed()[ev::key_esc]);
    feed(d, "\x1bx", 1000 * ms);  // Alt-x: Escape then x (the first Escape has been let go)
    auto p = d.take_pressed();
    EXPECT_TRUE(p[ev::key_esc] && p[key_of_name("x")]);
    feed(d, "\x1b[99999999999999A", 1001 * ms);  // overlong: dropped, counted
    EXPECT_GE(d.unknown(), 1u);
}

TEST(InputTerminal, HeldAcrossTheAutorepeatDelayThenReleased)
{
    term_decoder d;
    action_map map = default_action_map();
    feed(d, " ", 0);
    EXPECT_EQ(actions_from_keys(d.take_pressed(), map), bit(action::fire));
    EXPECT_TRUE(d.held(500 * ms)[ev::key_space]);   // before the first repeat
    feed(d, " ", 520 * ms);                          // repeat: not a new press
    EXPECT_TRUE(d.take_pressed().none());
    feed(d, " ", 553 * ms);
    EXPECT_TRUE(d.held(600 * ms)[ev::key_space]);
    EXPECT_FALSE(d.held(700 * ms)[ev::key_space]);  // repeats stopped: released
    feed(d, " ", 2000 * ms);
    EXPECT_TRUE(d.take_pressed()[ev::key_space]);   // a new press
    feed(d, "\x03", 2001 * ms);
    EXPECT_TRUE(d.interrupted());
}

// Recorded from a terminal with the kitty keyboard protocol (flags 11: all
// keys as CSI ... u, with event types): its answer to CSI ? u, then W held
// for five seconds with autorepeat, and let go.
TEST(InputTerminal, KittyKeyIsHeldFromItsPressToItsRelease)
{
    term_decoder d;
    action_map map = default_action_map();
    feed(d, "\x1b[?11u", 0);
    EXPECT_TRUE(d.reports_releases());
    feed(d, "\x1b[119u", 10 * ms);
    EXPECT_EQ(actions_from_keys(d.take_pressed(), map), bit(action::thrust_up) | bit(action::menu_up));
    feed(d, "\x1b[119;1:2u", 510 * ms);
    feed(d, "\x1b[119;1:2u\x1b[119;1:2u", 543 * ms);
    EXPECT_TRUE(d.take_pressed().none());  // repeats are no new presses
    EXPECT_TRUE(d.held(4000 * ms)[key_of_name("w")]);  // no repeat for 3.5 s: still held
    feed(d, "\x1b[119;1:3u", 5000 * ms);
    EXPECT_FALSE(d.held(5000 * ms)[key_of_name("w")]);  // released at once, not 120 ms later
    EXPECT_TRUE(d.take_pressed().none());
    EXPECT_EQ(d.unknown(), 0u);
}

// Every kind of key in that encoding: functional keys with the event in the
// modifier field, modifier keys, Enter and Escape as codes, F3 as 13~, a
// sequence cut between two reads, Ctrl-C as c with the ctrl bit, and a
// focus loss letting every held key go.
TEST(InputTerminal, KittySequencesBecomeKeyCodes)
{
    term_decoder d;
    feed(d, "\x1b[?11u\x1b[A\x1b[57442;5u\x1b[13u\x1b[27u\x1b[13~\x1b[97;2u\x1b[32u\x1b[5744", 0);
    feed(d, "1;2u", 1 * ms);
    auto p = d.take_pressed();
    for (const char* k : {"up", "left_ctrl", "enter", "esc", "f3", "a", "space", "left_shift"})
        EXPECT_TRUE(p[key_of_name(k)]) << k;
    EXPECT_EQ(p.count(), 8u);
    feed(d, "\x1b[1;1:3A\x1b[57442;1:3u", 2 * ms);
    auto h = d.held(3 * ms);
    EXPECT_FALSE(h[ev::key_up]);
    EXPECT_FALSE(h[key_of_name("left_ctrl")]);
    EXPECT_TRUE(h[ev::key_space]);
    EXPECT_FALSE(d.interrupted());
    feed(d, "\x1b[O", 4 * ms);  // focus lost
    EXPECT_TRUE(d.held(5 * ms).none());
    feed(d, "\x1b[I\x1b[99;5u", 6 * ms);
    EXPECT_TRUE(d.interrupted());
    EXPECT_EQ(d.unknown(), 0u);
}

// A terminal that never answers CSI ? u (no kitty protocol, or flags without
// event types): a CSI u press is held as a legacy press is, until its repeats
// stop, and legacy bytes work as before.
TEST(InputTerminal, WithoutTheAnswerKeysFallBackToTheRepeatTimeout)
{
    term_decoder d;
    feed(d, "\x1b[119u", 0);
    EXPECT_FALSE(d.reports_releases());
    EXPECT_TRUE(d.take_pressed()[key_of_name("w")]);
    EXPECT_TRUE(d.held(500 * ms)[key_of_name("w")]);
    EXPECT_FALSE(d.held(700 * ms)[key_of_name("w")]);
    feed(d, "\x1b[?1u", 800 * ms);  // disambiguation only: still no releases
    EXPECT_FALSE(d.reports_releases());
    feed(d, "w", 900 * ms);
    EXPECT_TRUE(d.take_pressed()[key_of_name("w")]);
    EXPECT_FALSE(d.held(1600 * ms)[key_of_name("w")]);
}
