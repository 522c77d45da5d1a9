// Headless input scripts (held values, quantisation, file:line errors) and
// the JSON-lines trace (key order, numbers, escaping, invalid UTF-8).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "input/action_map.h"
#include "shell/input_script.h"
#include "shell/trace.h"

namespace {

using input::action;

TEST(ShellInputScript, ValuesHoldUntilChanged)
{
    shell::input_script s;
    auto d = shell::parse_input_script("# warm-up\n"
                                       "0 thrust_up=1\n"
                                       "60 fire=1   # one shot\n"
                                       "61 fire=0\n"
                                       "\n"
                                       "120 thrust_up=0 stick_x=-0.5 stick_y=1\n"
                                       "120 view=1\n",
                                       "run.txt", s);
    ASSERT_TRUE(d.empty()) << d[0];
    ASSERT_EQ(s.changes.size(), 4u);  // the two lines of tick 120 merge
    EXPECT_TRUE(s.at(0).held(action::thrust_up));
    EXPECT_FALSE(s.at(59).held(action::fire));
    EXPECT_TRUE(s.at(60).held(action::fire));
    EXPECT_TRUE(s.at(60).held(action::thrust_up));
    EXPECT_FALSE(s.at(61).held(action::fire));
    input::tick_command late = s.at(100000);
    EXPECT_FALSE(late.held(action::thrust_up));
    EXPECT_TRUE(late.held(action::view));
    EXPECT_EQ(late.stick_x, -16384);  // round(-0.5 * 32767)
    EXPECT_EQ(late.stick_y, 32767);
    EXPECT_EQ(s.at(-5).buttons, 0u);
}

TEST(ShellInputScript, EveryActionHasAName)
{
    for (int i = 0; i < static_cast<int>(action::count); ++i) {
        auto a = static_cast<action>(i);
        std::string_view name = input::action_name(a);
        ASSERT_FALSE(name.empty()) << i;
        ASSERT_NE(name, "?") << i;
        EXPECT_EQ(input::action_of_name(name), i) << name;
    }
    EXPECT_EQ(input::action_of_name("warp"), -1);
}

TEST(ShellInputScript, ErrorsNameTheFileAndLine)
{
    shell::input_script s;
    auto d = shell::parse_input_script("10 fire=1\n"
                                       "5 fire=0\n"
                                       "x fire=1\n"
                                       "20 warp=1\n"
                                       "30 fire=2 stick_x=1.5\n"
                                       "40\n"
                                       "50 fire\n"
                                       "-1 fire=1\n",
                                       "bad.txt", s);
    std::vector<std::string> expected = {
        "bad.txt:2: tick 5 comes after tick 10",
        "bad.txt:3: expected a tick number, not 'x'",
        "bad.txt:4: unknown action 'warp'",
        "bad.txt:5: fire: '2' is not 0 or 1",
        "bad.txt:5: stick_x: '1.5' is not a number in -1..1",
        "bad.txt:6: expected ACTION=VALUE after the tick",
        "bad.txt:7: expected ACTION=VALUE, not 'fire'",
        "bad.txt:8: expected a tick number, not '-1'",
    };
    EXPECT_EQ(d, expected);
}

TEST(ShellInputScript, DiagnosticsAreCapped)
{
    std::string text;
    for (int i = 0; i < 1000; ++i) text += "oops\n";
    shell::input_script s;
    EXPECT_EQ(shell::parse_input_script(text, "f", s).size(), 20u);
}

TEST(ShellTrace, AdsRecordHasTheKeysInOrder)
{
    shell::trace_record r;
    r.tick = 120;
    r.game = "ads";
    r.ship_pt = 0.6283185307179586;
    r.hp = 3;
    r.ammo = 49;
    r.fuel = 75.39822368615503;
    r.oxygen = 125.5;
    r.score = {2, 0, 1};
    r.tile = "a3f0:17";
    r.tile_dist = 4;
    r.objects = 12;
    EXPECT_EQ(shell::trace_line(r),
              "{\"tick\":120,\"game\":\"ads\",\"ship_pt\":0.6283185307179586,\"hp\":3,\"ammo\":49,"
              "\"fuel\":75.39822368615503,\"oxygen\":125.5,\"score\":[2,0,1],\"tile\":\"a3f0:17\",\"tile_dist\":4,"
              "\"objects\":12,\"game_over\":false,\"reason\":\"\"}\n");
}

TEST(ShellTrace, DsRecordHasNullTilesAndTheReason)
{
    shell::trace_record r;
    r.tick = 7;
    r.game = "ds";
    r.ship_pt = 1.0 / 0.0;
    r.score = {0.1};
    r.game_over = true;
    r.reason = "oxygen ran out";
    r.extra = {{"star_dist", 0.25}};
    EXPECT_EQ(shell::trace_line(r),
              "{\"tick\":7,\"game\":\"ds\",\"ship_pt\":null,\"hp\":0,\"ammo\":0,\"fuel\":0,\"oxygen\":0,"
              "\"score\":[0.1],\"tile\":null,\"tile_dist\":null,\"objects\":0,\"game_over\":true,"
              "\"reason\":\"oxygen ran out\",\"star_dist\":0.25}\n");
}

TEST(ShellTrace, StringsAreEscapedAndInvalidUtf8Replaced)
{
    EXPECT_EQ(shell::json_string("a\"b\\c\n\t\x01\x7f"), "\"a\\\"b\\\\c\\n\\t\\u0001\x7f\"");
    EXPECT_EQ(shell::json_string("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x80"), "\"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x80\"");
    EXPECT_EQ(shell::json_string("\xff"), "\"\\ufffd\"");
    EXPECT_EQ(shell::json_string("\xc3"), "\"\\ufffd\"");              // cut short
    EXPECT_EQ(shell::json_string("\xc0\xaf"), "\"\\ufffd\\ufffd\"");    // overlong '/'
    EXPECT_EQ(shell::json_string("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");  // surrogate
    EXPECT_EQ(shell::json_string("\xf4\x90\x80\x80"), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // > U+10FFFF
    EXPECT_EQ(shell::json_number(-0.0), "-0");
    EXPECT_EQ(shell::json_number(1e300), "1e+300");
    EXPECT_EQ(shell::json_number(0.0 / 0.0), "null");
}

}  // namespace
