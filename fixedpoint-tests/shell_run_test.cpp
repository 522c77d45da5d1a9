// Headless runs and playback through the game interface, with a toy game
// that reads its settings, its gameplay random stream and its input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "shell/game_settings.h"
#include "shell/run.h"
#include "shell/state_hash.h"
#include "shell_toy_game.h"

namespace {

shell::settings defaults()
{
    shell::settings s;
    shell::define_game_settings(s);
    return s;
}

shell::input_script script()
{
    shell::input_script sc;
    EXPECT_TRUE(shell::parse_input_script("0 stick_x=1\n300 stick_x=-0.25 fire=1\n", "s", sc).empty());
    return sc;
}

TEST(ShellRun, HeadlessRunRecordsAReplayThatPlaysBackBitForBit)
{
    shell::settings s = defaults();
    s.set("ads.accel", "4");
    shell::input_script sc = script();
    toy_game g;
    std::vector<shell::trace_record> trace;
    shell::run_result run = shell::run_headless(g, s, {7, 1000, true, &sc, [&](const shell::trace_record& r) { trace.push_back(r); }, {}});
    EXPECT_EQ(run.ticks, 1000);
    ASSERT_EQ(trace.size(), 1000u);
    EXPECT_EQ(trace[0].tick, 1);
    EXPECT_EQ(trace.back().tick, 1000);

    // Played back with other settings: the replay's own settings apply.
    shell::decoded_replay d = shell::decode_replay(shell::encode_replay(run.recorded), "run.rhr");
    ASSERT_TRUE(d.value) << d.error;
    toy_game again;
    std::int64_t ticks_seen = 0;
    EXPECT_EQ(shell::play_back(again, defaults(), *d.value, "run.rhr", [&](std::int64_t t) { ticks_seen = t; }), "");
    EXPECT_EQ(ticks_seen, 1000);
    EXPECT_EQ(again.state_hash(), g.state_hash());
}

TEST(ShellRun, ReplayCarriesEveryGameplaySettingOfItsGame)
{
    shell::replay_header h = shell::make_replay_header(defaults(), "ads", 1);
    EXPECT_EQ(h.tick_rate, 120u);
    EXPECT_EQ(h.hash_every, 60u);
    bool has_accel = false, has_ds = false, has_view = false;
    for (const auto& [key, value] : h.settings) {
        has_accel |= key == "ads.accel";
        has_ds |= key.starts_with("ds.");
        has_view |= key.starts_with("view.");
    }
    EXPECT_TRUE(has_accel);
    EXPECT_FALSE(has_ds);
    EXPECT_FALSE(has_view);
}

TEST(ShellRun, StopsAtGameOver)
{
    shell::settings s = defaults();
    s.set("ads.max_oxygen", "1");  // lasts 128 ticks
    toy_game g;
    shell::run_result run = shell::run_headless(g, s, {1, 100000, true, nullptr, {}, {}});
    EXPECT_TRUE(run.game_over);
    EXPECT_EQ(run.ticks, 128);
    EXPECT_EQ(run.recorded.ticks, 128u);
}

TEST(ShellRun, PlaybackReportsTheFirstDifferingHashPoint)
{
    shell::settings s = defaults();
    shell::input_script sc = script();
    toy_game g;
    shell::run_result run = shell::run_headless(g, s, {7, 1000, true, &sc, {}, {}});
    toy_game glitchy(500);  // state differs from tick 501 on
    EXPECT_EQ(shell::play_back(glitchy, s, run.recorded, "run.rhr").rfind("run.rhr: replay diverges at tick 540: ", 0), 0u);
}

TEST(ShellRun, PlaybackRefusesAnotherGameOrUnknownSettings)
{
    toy_game g;
    shell::run_result run = shell::run_headless(g, defaults(), {7, 10, true, nullptr, {}, {}});
    shell::replay other = run.recorded;
    other.header.game = "ds";
    EXPECT_EQ(shell::play_back(g, defaults(), other, "x.rhr"), "x.rhr: a replay of game 'ds', not 'ads'");
    shell::replay future = run.recorded;
    future.header.settings.emplace_back("ads.warp_drive", "1");
    EXPECT_EQ(shell::play_back(g, defaults(), future, "x.rhr"),
              "x.rhr: cannot apply the recorded settings: unknown key 'ads.warp_drive'");
}

}  // namespace
