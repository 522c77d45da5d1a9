// The shell's command-line options: both value forms, repeated --set,
// other parts' options passed through, and one-line errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shell/options.h"

namespace {

std::string parse(std::vector<const char*> args, shell::shell_options& o)
{
    args.insert(args.begin(), "relhell");
    return shell::parse_shell_options(static_cast<int>(args.size()), args.data(), o);
}

TEST(ShellOptions, HeadlessRunOfTheIssueExample)
{
    shell::shell_options o;
    ASSERT_EQ(parse({"--headless", "--game", "ads", "--seed", "18446744073709551615", "--ticks=600", "--input", "in.txt",
                     "--size", "320x240", "--dump", "out", "--trace=t.jsonl", "--set", "ads.accel=4", "--set=view.auto_angle=false"},
                    o),
              "");
    EXPECT_TRUE(o.headless);
    EXPECT_EQ(o.game, "ads");
    EXPECT_EQ(o.seed, 18446744073709551615u);
    EXPECT_EQ(o.ticks, 600);
    EXPECT_EQ(o.input_file, "in.txt");
    EXPECT_EQ(o.trace_file, "t.jsonl");
    EXPECT_EQ(o.sets, (std::vector<std::string>{"ads.accel=4", "view.auto_angle=false"}));
    EXPECT_EQ(o.rest, (std::vector<std::string>{"--size", "320x240", "--dump", "out"}));
}

TEST(ShellOptions, ReplayKioskAndDirectories)
{
    shell::shell_options o;
    ASSERT_EQ(parse({"--replay", "demo.rhr", "--data-dir", "/srv/scores", "--config=/etc/cab.conf"}, o), "");
    EXPECT_EQ(o.replay_file, "demo.rhr");
    EXPECT_EQ(o.data_dir, "/srv/scores");
    EXPECT_EQ(o.config_file, "/etc/cab.conf");
    ASSERT_EQ(parse({"--kiosk"}, o), "");
    EXPECT_TRUE(o.kiosk);
    ASSERT_EQ(parse({"--headless", "--replay", "demo.rhr"}, o), "");  // the replay names its game
}

TEST(ShellOptions, ErrorsNameTheOption)
{
    shell::shell_options o;
    EXPECT_EQ(parse({"--seed", "-1"}, o), "--seed: '-1' is not a number 0..2^64-1");
    EXPECT_EQ(parse({"--seed", "18446744073709551616"}, o), "--seed: '18446744073709551616' is not a number 0..2^64-1");
    EXPECT_EQ(parse({"--ticks", "ten"}, o), "--ticks: 'ten' is not a tick count");
    EXPECT_EQ(parse({"--game", "hyperbolic"}, o), "--game: 'hyperbolic' is not ads or ds");
    EXPECT_EQ(parse({"--input"}, o), "--input needs a value");
    EXPECT_EQ(parse({"--trace="}, o), "--trace needs a value");
    EXPECT_EQ(parse({"--headless", "--ticks", "5"}, o), "--headless needs --game ads|ds (or --replay FILE)");
    EXPECT_EQ(parse({"--headless", "--game", "ds"}, o), "--headless needs --ticks N");
    EXPECT_EQ(parse({"--headless=1"}, o), "--headless takes no value");
    EXPECT_EQ(parse({"--headless", "--kiosk", "--game", "ds", "--ticks", "1"}, o), "--headless and --kiosk exclude each other");
}

}  // namespace
