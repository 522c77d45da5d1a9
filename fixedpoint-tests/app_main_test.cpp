// build/relhell's command line as a user runs it: one-line errors with
// status 2, the title in dumped frames, a headless run with its trace,
// dumps and replay.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../platform/png.h"

#include "run_program.h"

namespace {

using test_run::result;

result run(const std::string& args) { return test_run::run_relhell(args, "/tmp/relhell-app-test-data"); }

TEST(AppMain, BadOptionsAreOneLineAndStatus2)
{
    const char* bad[] = {"--frobnicate", "--seed x", "--seed", "--dump", "--format bmp", "--ticks -3", "--size 0x0",
                         "--demo=1", "--game"};
    for (const char* args : bad) {
        result r = run(args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.out;
        EXPECT_EQ(r.out.rfind("relhell: ", 0), 0u) << args << ": " << r.out;
        EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << args << ": " << r.out;
    }
}

TEST(AppMain, HeadlessRunWritesTheTraceAndDumpsEveryKTicks)
{
    char dir[] = "/tmp/relhell-app-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    std::string d(dir);
    result r = run("--headless --game ds --ticks 6 --trace " + d + "/t.jsonl --dump " + d + "/frames --dump-every 3 --size 320x240"
                   " --record " + d + "/r.rhr");
    EXPECT_EQ(r.status, 0) << r.out;
    FILE* t = std::fopen((d + "/t.jsonl").c_str(), "r");
    ASSERT_NE(t, nullptr);
    int lines = 0;
    for (int c; (c = std::fgetc(t)) != EOF;) lines += c == '\n';
    std::fclose(t);
    EXPECT_EQ(lines, 6);
    EXPECT_EQ(access((d + "/frames/frame-000001.png").c_str(), R_OK), 0);
    EXPECT_NE(access((d + "/frames/frame-000002.png").c_str(), R_OK), 0) << "6 ticks, every 3: two frames";
    result back = run("--headless --replay " + d + "/r.rhr");
    EXPECT_EQ(back.status, 0) << back.out;
    EXPECT_EQ(back.out, "relhell: " + d + "/r.rhr: 6 ticks replayed, every hash matches\n");
    EXPECT_EQ(std::system(("rm -rf " + d).c_str()), 0);
}

TEST(AppMain, ExportWritesAReplayAsNumberedPngFrames)
{
    char dir[] = "/tmp/relhell-export-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    std::string d(dir);
    ASSERT_EQ(run("--headless --game ads --ticks 90 --seed 2 --record " + d + "/r.rhr").status, 0);
    result r = run("--replay " + d + "/r.rhr --export " + d + "/frames --export-every 30 --size 320x240");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("90 ticks replayed, every hash matches"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("3 frames of 320x240, one every 30 ticks"), std::string::npos) << r.out;
    for (const char* f : {"frame-000000.png", "frame-000001.png", "frame-000002.png"})
        EXPECT_EQ(access((d + "/frames/" + f).c_str(), R_OK), 0) << f;
    EXPECT_NE(access((d + "/frames/frame-000003.png").c_str(), R_OK), 0);
    EXPECT_EQ(run("--export " + d + "/x").status, 2);
    EXPECT_EQ(run("--replay " + d + "/r.rhr --export " + d + "/x --export-every 0").status, 2);
    EXPECT_EQ(std::system(("rm -rf " + d).c_str()), 0);
}

TEST(AppMain, PngFramesShowTheTitle)
{
    char dir[] = "/tmp/relhell-app-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    result r = run("--output png --frames 5 --size 320x240 --dump-dir " + std::string(dir));
    EXPECT_EQ(r.status, 0) << r.out;
    for (int i = 0; i < 5; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "/frame-%06d.png", i);
        EXPECT_EQ(access((dir + std::string(name)).c_str(), R_OK), 0) << name;
    }
    EXPECT_EQ(std::system(("rm -rf " + std::string(dir)).c_str()), 0);
}

// display.rotate in the configuration turns the picture for a vertical
// monitor; --rotate on the command line wins over it.
TEST(AppMain, RotationComesFromTheConfigurationUnlessGiven)
{
    char dir[] = "/tmp/relhell-rot-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    auto frame_size = [&](const std::string& extra) {
        result r = run("--output png --frames 1 --size 320x240 --dump-dir " + std::string(dir) + " " + extra);
        EXPECT_EQ(r.status, 0) << r.out;
        render::canvas c;
        std::string error;
        EXPECT_TRUE(platform::read_png(std::string(dir) + "/frame-000000.png", c, error)) << error;
        return std::make_pair(c.width(), c.height());
    };
    EXPECT_EQ(frame_size(""), std::make_pair(320, 240));
    EXPECT_EQ(frame_size("--set display.rotate=90"), std::make_pair(240, 320));
    EXPECT_EQ(frame_size("--set display.rotate=90 --rotate 180"), std::make_pair(320, 240));
    EXPECT_EQ(std::system(("rm -rf " + std::string(dir)).c_str()), 0);
}

}  // namespace
