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
