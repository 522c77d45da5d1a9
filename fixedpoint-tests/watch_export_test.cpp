// Replays exported as animated GIFs: the file giflib's reader decodes, with the frame count,
// size and delays asked for; the palette and dithering keep flat colours' means; bad paths
// give one line naming the file.
#include <gtest/gtest.h>

#include <gif_lib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../platform/gif_export.h"

#include "run_program.h"

namespace {

using test_run::result;

result run(const std::string& args) { return test_run::run_relhell(args, "/tmp/relhell-gif-test-data"); }

struct decoded {
    int width = 0, height = 0, frames = 0;
    std::vector<int> delays;
    bool ok = false;
};

decoded decode(const std::string& path)
{
    decoded d;
    int code = 0;
    GifFileType* g = DGifOpenFileName(path.c_str(), &code);
    if (!g) return d;
    if (DGifSlurp(g) == GIF_OK) {
        d.ok = true;
        d.width = g->SWidth, d.height = g->SHeight, d.frames = g->ImageCount;
        for (int i = 0; i < g->ImageCount; ++i) {
            GraphicsControlBlock c{};
            d.delays.push_back(DGifSavedExtensionToGCB(g, i, &c) == GIF_OK ? c.DelayTime : -1);
        }
    }
    DGifCloseFile(g, &code);
    return d;
}

std::string temp_dir()
{
    char dir[] = "/tmp/relhell-gif-XXXXXX";
    return mkdtemp(dir) ? dir : "";
}

TEST(WatchExport, AReplayBecomesAGifOfItsFramesAtItsPace)
{
    std::string d = temp_dir();
    ASSERT_FALSE(d.empty());
    ASSERT_EQ(run("--headless --game ads --ticks 90 --seed 2 --record " + d + "/r.rhr").status, 0);
    result r = run("--replay " + d + "/r.rhr --export " + d + "/replay.gif --export-every 30 --size 320x240");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("90 ticks replayed, every hash matches"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("replay.gif: 3 frames of 320x240, one every 30 ticks"), std::string::npos) << r.out;
    decoded g = decode(d + "/replay.gif");
    ASSERT_TRUE(g.ok);
    EXPECT_EQ(g.width, 320);
    EXPECT_EQ(g.height, 240);
    EXPECT_EQ(g.frames, 3);
    EXPECT_EQ(g.delays, (std::vector<int>{25, 25, 25})) << "30 ticks at 120 per second";
    EXPECT_NE(access((d + "/replay.gif.part").c_str(), F_OK), 0);
    EXPECT_EQ(std::system(("rm -rf " + d).c_str()), 0);
}

TEST(WatchExport, ABadPathIsOneLineNamingIt)
{
    std::string d = temp_dir();
    ASSERT_FALSE(d.empty());
    ASSERT_EQ(run("--headless --game ds --ticks 10 --record " + d + "/r.rhr").status, 0);
    result r = run("--replay " + d + "/r.rhr --export " + d + "/no/such/dir/x.gif");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_EQ(r.out, "relhell: " + d + "/no/such/dir/x.gif: cannot create (No such file or directory)\n");
    EXPECT_EQ(run("--export x.gif").status, 2) << "needs --replay";
    EXPECT_EQ(std::system(("rm -rf " + d).c_str()), 0);
}

TEST(WatchExport, DelaysAddUpToTheExactTime)
{
    platform::gif_clock every_tick(1, 120);  // 0.8333 hundredths a frame
    int sum = 0;
    for (int i = 0; i < 120; ++i) {
        int d = every_tick.next_delay();
        EXPECT_TRUE(d == 0 || d == 1) << d;
        sum += d;
    }
    EXPECT_EQ(sum, 100);
    platform::gif_clock every_7(7, 60);  // 11.67 hundredths
    sum = 0;
    for (int i = 0; i < 60; ++i) sum += every_7.next_delay();
    EXPECT_EQ(sum, 700);
}

TEST(WatchExport, DitheringKeepsTheMeanOfAFlatColour)
{
    std::vector<std::uint32_t> palette = platform::gif_palette();
    ASSERT_EQ(palette.size(), 256u);
    for (std::uint32_t colour : {0x000010u, 0x40a0ffu, 0x808080u, 0xff3311u, 0x123456u}) {
        std::vector<std::uint32_t> pixels(64 * 64, colour);
        render::image_view v{pixels.data(), 64, 64, 64};
        std::vector<unsigned char> out;
        platform::dither_to_palette(v, out);
        ASSERT_EQ(out.size(), pixels.size());
        for (int shift : {16, 8, 0}) {
            double mean = 0;
            for (unsigned char i : out) mean += palette[i] >> shift & 0xff;
            mean /= static_cast<double>(out.size());
            EXPECT_NEAR(mean, colour >> shift & 0xff, 4.0) << std::hex << colour << " channel " << std::dec << shift;
        }
    }
}

TEST(WatchExport, AFrameOfAnotherSizeIsRefused)
{
    std::string d = temp_dir();
    ASSERT_FALSE(d.empty());
    platform::gif_writer w;
    std::string error;
    ASSERT_TRUE(w.open(d + "/a.gif", 8, 8, error)) << error;
    std::vector<std::uint32_t> pixels(16 * 8, 0xffffff);
    EXPECT_FALSE(w.add({pixels.data(), 16, 8, 16}, 5, error));
    EXPECT_EQ(error, d + "/a.gif: a frame of 16x8 in a GIF of 8x8");
    EXPECT_TRUE(w.add({pixels.data(), 8, 8, 16}, 5, error)) << error;
    EXPECT_TRUE(w.finish(error)) << error;
    decoded g = decode(d + "/a.gif");
    EXPECT_TRUE(g.ok);
    EXPECT_EQ(g.frames, 1);
    EXPECT_EQ(std::system(("rm -rf " + d).c_str()), 0);
}

}  // namespace
