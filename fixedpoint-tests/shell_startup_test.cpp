// Start-up: settings in their search order with --config and --set, and
// the whole headless command (script, trace, recording, replay check)
// against files in memory.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "host/files.h"
#include "shell/game_settings.h"
#include "shell/startup.h"
#include "shell_toy_game.h"

namespace {

shell::settings defaults()
{
    shell::settings s;
    shell::define_game_settings(s);
    return s;
}

std::unique_ptr<shell::game> make_toy(std::string_view id)
{
    return id == "ads" ? std::make_unique<toy_game>() : nullptr;
}

std::unique_ptr<shell::game> make_glitchy(std::string_view id)
{
    return id == "ads" ? std::make_unique<toy_game>(100) : nullptr;
}

struct captured {
    std::vector<std::string> trace, log;
    shell::headless_io io()
    {
        return {[this](std::string_view l) { trace.emplace_back(l); }, [this](std::string_view m) { log.emplace_back(m); },
                {}};
    }
};

shell::shell_options options(std::vector<const char*> args)
{
    args.insert(args.begin(), "relhell");
    shell::shell_options o;
    EXPECT_EQ(shell::parse_shell_options(static_cast<int>(args.size()), args.data(), o), "");
    return o;
}

TEST(ShellStartup, ConfigureReadsSystemThenChosenConfigThenSet)
{
    host::memory_files files;
    files.files["/etc/relhell.conf"] = "[ads]\naccel = 1\nsimspeed = 1\n";
    files.files["/home/p/.config/relhell/relhell.conf"] = "[ads]\naccel = 2\n";
    files.files["/cab.conf"] = "[ads]\naccel = 5\nwarp = 1\n";
    shell::settings s = defaults();
    auto d = shell::configure(files, {"/home/p", "", ""}, options({"--set", "ads.rock_density=2"}), s);
    EXPECT_TRUE(d.empty());
    EXPECT_EQ(s.real("ads.accel"), 2);
    EXPECT_EQ(s.real("ads.simspeed"), 1);
    EXPECT_EQ(s.real("ads.rock_density"), 2);

    shell::settings t = defaults();
    d = shell::configure(files, {"/home/p", "", ""}, options({"--config", "/cab.conf", "--set", "ads.accel=x"}), t);
    EXPECT_EQ(t.real("ads.accel"), 5);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0], "/cab.conf:3: unknown key 'ads.warp'");
    EXPECT_EQ(d[1].rfind("--set ads.accel=x: ", 0), 0u);
}

TEST(ShellStartup, HeadlessRunWritesTraceAndRecordingThatReplays)
{
    host::memory_files files;
    files.files["in.txt"] = "0 stick_x=1\n50 stick_x=0\n";
    shell::settings s = defaults();
    captured out;
    auto o = options({"--headless", "--game", "ads", "--seed", "5", "--ticks", "240", "--input", "in.txt", "--record",
                      "run.rhr", "--trace", "t.jsonl"});
    EXPECT_EQ(shell::run_headless_command(o, s, files, make_toy, out.io()), shell::exit_ok);
    ASSERT_EQ(out.trace.size(), 240u);
    EXPECT_EQ(out.trace[0].rfind("{\"tick\":1,\"game\":\"ads\",", 0), 0u);
    ASSERT_TRUE(files.exists("run.rhr"));

    captured check;
    EXPECT_EQ(shell::run_headless_command(options({"--headless", "--replay", "run.rhr"}), s, files, make_toy, check.io()),
              shell::exit_ok);
    EXPECT_EQ(check.log, std::vector<std::string>{"run.rhr: 240 ticks replayed, every hash matches"});

    captured bad;
    EXPECT_EQ(shell::run_headless_command(options({"--headless", "--replay", "run.rhr"}), s, files, make_glitchy, bad.io()),
              shell::exit_diverged);
    ASSERT_EQ(bad.log.size(), 1u);
    EXPECT_EQ(bad.log[0].rfind("run.rhr: replay diverges at tick 120: ", 0), 0u);
}

TEST(ShellStartup, BadInputsGiveOneLineErrors)
{
    host::memory_files files;
    files.files["bad.txt"] = "0 warp=1\n";
    files.files["cut.rhr"] = "RHREPLAY";
    shell::settings s = defaults();
    captured a, b, c, d;
    EXPECT_EQ(shell::run_headless_command(options({"--headless", "--game", "ads", "--ticks", "5", "--input", "bad.txt"}), s,
                                          files, make_toy, a.io()),
              shell::exit_bad_input);
    EXPECT_EQ(a.log, std::vector<std::string>{"bad.txt:1: unknown action 'warp'"});
    EXPECT_EQ(shell::run_headless_command(options({"--headless", "--game", "ads", "--ticks", "5", "--input", "no.txt"}), s,
                                          files, make_toy, b.io()),
              shell::exit_bad_input);
    EXPECT_EQ(b.log, std::vector<std::string>{"no.txt: no such file"});
    EXPECT_EQ(shell::run_headless_command(options({"--headless", "--replay", "cut.rhr"}), s, files, make_toy, c.io()),
              shell::exit_bad_input);
    EXPECT_EQ(c.log, std::vector<std::string>{"cut.rhr: byte 8: file ends inside the format version"});
    EXPECT_EQ(shell::run_headless_command(options({"--headless", "--game", "ds", "--ticks", "5"}), s, files, make_toy, d.io()),
              shell::exit_bad_input);
    EXPECT_EQ(d.log, std::vector<std::string>{"--game: unknown game 'ds'"});
}

}  // namespace
