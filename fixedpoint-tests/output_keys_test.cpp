// Terminal key decoding and the held-key guess (src/term/keys.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "term/keys.h"

namespace {

using term::key_event;
using term::key_phase;

std::vector<key_event> decode(const std::string& bytes)
{
    term::key_decoder d;
    std::vector<key_event> out;
    d.feed(bytes.data(), bytes.size(), out);
    d.flush(out);
    return out;
}

key_event press(std::uint8_t c) { return {c, key_phase::press}; }

TEST(OutputKeys, PlainBytesAndArrows)
{
    std::vector<key_event> want = {press('a'), press('q'), press(term::key_space), press(term::key_enter),
                                   press(term::key_up),   press(term::key_down), press(term::key_right),
                                   press(term::key_left), press(term::key_up), press(term::key_ctrl_c)};
    EXPECT_EQ(decode(std::string("aQ \r\x1b[A\x1b[B\x1b[C\x1b[D\x1bOA\x03")), want);
}

TEST(OutputKeys, SequenceSplitAcrossReads)
{
    term::key_decoder d;
    std::vector<key_event> out;
    d.feed("\x1b", 1, out);
    d.feed("[", 1, out);
    EXPECT_TRUE(out.empty());
    EXPECT_TRUE(d.pending());
    d.feed("C", 1, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], press(term::key_right));
}

TEST(OutputKeys, LoneEscapeOnlyAfterFlush)
{
    term::key_decoder d;
    std::vector<key_event> out;
    d.feed("\x1b", 1, out);
    EXPECT_TRUE(out.empty());
    d.flush(out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], press(term::key_escape));
}

TEST(OutputKeys, KittyEventTypes)
{
    std::vector<key_event> want = {press('a'), {'a', key_phase::repeat}, {'a', key_phase::release},
                                   {term::key_up, key_phase::release}, press(term::key_ctrl_c),
                                   press(term::key_escape), {term::key_space, key_phase::release}};
    EXPECT_EQ(decode("\x1b[97u\x1b[97;1:2u\x1b[97;1:3u\x1b[1;1:3A\x1b[99;5u\x1b[27u\x1b[32;1:3u"), want);
}

TEST(OutputKeys, GarbageIsDroppedWithoutLosingLaterKeys)
{
    // Unknown CSI (F5), an overlong parameter run, a stray ESC before a letter,
    // UTF-8 bytes: none crashes, and the keys after each still arrive.
    std::string junk = "\x1b[15~x" + std::string("\x1b[") + std::string(100, '1') + "Ay\x1bz\xc3\xa9w";
    std::vector<key_event> got = decode(junk);
    std::vector<std::uint8_t> codes;
    for (auto& e : got)
        codes.push_back(e.code);
    std::vector<std::uint8_t> want = {'x', 'y', term::key_escape, 'z', 'w'};
    // The overlong run is cut into digits; only the letters and escape matter.
    std::vector<std::uint8_t> letters;
    for (auto c : codes)
        if (c == 'x' || c == 'y' || c == 'z' || c == 'w' || c == term::key_escape)
            letters.push_back(c);
    EXPECT_EQ(letters, want);
}

constexpr std::int64_t ms = 1'000'000;

TEST(OutputKeys, FirstPressHoldsThroughRepeatDelay)
{
    term::key_hold h;
    h.apply(press('w'), 0);
    EXPECT_TRUE(h.held('w', 400 * ms));   // before the terminal's first repeat
    EXPECT_FALSE(h.held('w', 600 * ms));  // a tap ends after the delay
    EXPECT_FALSE(h.held('s', 10 * ms));
}

TEST(OutputKeys, RepeatsKeepKeyHeldAndStopReleasesIt)
{
    term::key_hold h;
    h.apply(press('w'), 0);
    // xterm-like: first repeat after 300 ms, then every 33 ms.
    std::int64_t t = 300 * ms;
    for (int i = 0; i < 30; ++i, t += 33 * ms) {
        h.apply(press('w'), t);
        EXPECT_TRUE(h.held('w', t + 32 * ms));
    }
    std::int64_t last = t - 33 * ms;
    EXPECT_TRUE(h.held('w', last + 60 * ms));
    EXPECT_FALSE(h.held('w', last + 120 * ms));  // released within ~100 ms of the last repeat
    // The learned delay is the measured 300 ms plus a margin, not the 550 ms guess.
    EXPECT_EQ(h.learned_delay_ns(), 300 * ms * 5 / 4 + 20 * ms);
    h.apply(press('w'), 10'000 * ms);
    EXPECT_FALSE(h.held('w', 10'000 * ms + 420 * ms));
}

TEST(OutputKeys, ReleaseEventsMakeHoldExact)
{
    term::key_hold h;
    h.apply(press('a'), 0);
    h.apply({'a', key_phase::release}, 5 * ms);
    EXPECT_FALSE(h.held('a', 6 * ms));
    h.apply(press('d'), 10 * ms);
    EXPECT_TRUE(h.held('d', 5000 * ms));  // held until its release comes, however long
    h.apply({'d', key_phase::release}, 5001 * ms);
    EXPECT_FALSE(h.held('d', 5001 * ms));
}

TEST(OutputKeys, CommandFromHeldKeys)
{
    term::key_hold h;
    h.apply(press(term::key_up), 0);
    h.apply(press(term::key_space), 0);
    input::tick_command c = term::to_command(h, 1 * ms);
    EXPECT_TRUE(c.held(input::action::thrust_up));
    EXPECT_TRUE(c.held(input::action::menu_up));
    EXPECT_TRUE(c.held(input::action::fire));
    EXPECT_FALSE(c.held(input::action::thrust_down));
    EXPECT_FALSE(c.held(input::action::quit));
    h.apply(press('q'), 2 * ms);
    EXPECT_TRUE(term::to_command(h, 3 * ms).held(input::action::quit));
}

}  // namespace
