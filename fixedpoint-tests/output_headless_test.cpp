// Dump sinks (PNG read back, raw bytes), the banner stored beside them,
// option parsing, and the reproducible demonstration scene.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../platform/headless.h"
#include "../platform/options.h"
#include "../platform/png.h"
#include "demo/scene.h"

namespace {

struct temp_dir {
    std::string path;
    temp_dir()
    {
        char name[] = "/tmp/relhell-dump-XXXXXX";
        path = mkdtemp(name) != nullptr ? name : "";
    }
    ~temp_dir() { std::system(("rm -rf '" + path + "'").c_str()); }
};

bool exists(const std::string& p)
{
    struct stat st {};
    return stat(p.c_str(), &st) == 0;
}

std::string slurp(const std::string& p)
{
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

render::canvas scene_frame(int w, int h, std::uint32_t seed, int ticks)
{
    demo::state s = demo::start(seed);
    for (int i = 0; i < ticks; ++i)
        demo::step(s, {});
    render::canvas c(w, h);
    demo::draw(s, c.view());
    return c;
}

TEST(OutputHeadless, PngEveryNthFrameReadsBackRotated)
{
    temp_dir dir;
    platform::dump_options o;
    o.dir = dir.path + "/a/b";
    o.every = 2;
    o.width = 40;
    o.height = 30;
    o.rotate = render::rotation::r90;
    std::string error;
    auto sink = platform::open_dump(o, error);
    ASSERT_NE(sink, nullptr) << error;
    EXPECT_EQ(slurp(o.dir + "/banner.txt"), sink->banner() + "\n");
    render::canvas frames[3] = {scene_frame(40, 30, 5, 0), scene_frame(40, 30, 5, 1), scene_frame(40, 30, 5, 2)};
    for (auto& f : frames)
        sink->present(f.view());
    EXPECT_TRUE(exists(o.dir + "/frame-000000.png"));
    EXPECT_FALSE(exists(o.dir + "/frame-000001.png"));
    render::canvas back;
    ASSERT_TRUE(platform::read_png(o.dir + "/frame-000002.png", back, error)) << error;
    ASSERT_EQ(back.width(), 30);
    ASSERT_EQ(back.height(), 40);
    int wrong = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 30; ++x)  // clockwise: screen (x, y) shows picture (y, h-1-x)
            wrong += (back.row(y)[x] & 0xffffff) != (frames[2].row(29 - x)[y] & 0xffffff);
    EXPECT_EQ(wrong, 0);
}

TEST(OutputHeadless, RawFrameIsTheScreenBytes)
{
    temp_dir dir;
    platform::dump_options o;
    o.dir = dir.path;
    o.png = false;
    o.raw_format = render::pixel_format::bgr565;
    o.dither = false;
    o.width = 3;
    o.height = 2;
    std::string error;
    auto sink = platform::open_dump(o, error);
    ASSERT_NE(sink, nullptr) << error;
    render::canvas f(3, 2);
    const std::uint32_t colours[6] = {0xff0000, 0x00ff00, 0x0000ff, 0xffffff, 0x000000, 0xff00ff};
    for (int i = 0; i < 6; ++i)
        f.row(i / 3)[i % 3] = colours[i];
    sink->present(f.view());
    std::string raw = slurp(dir.path + "/frame-000000.raw");
    // bgr565: blue in bits 11..15, red in bits 0..4; little-endian words.
    const std::uint16_t want[6] = {0x001f, 0x07e0, 0xf800, 0xffff, 0x0000, 0xf81f};
    ASSERT_EQ(raw.size(), 12u);
    for (int i = 0; i < 6; ++i) {
        auto lo = static_cast<unsigned char>(raw[2 * i]), hi = static_cast<unsigned char>(raw[2 * i + 1]);
        EXPECT_EQ(lo | hi << 8, want[i]) << "pixel " << i;
    }
    EXPECT_NE(sink->banner().find("raw bgr565"), std::string::npos);
}

TEST(OutputHeadless, UnusableFolderIsAOneLineError)
{
    temp_dir dir;
    std::string file = dir.path + "/plain";
    std::fclose(std::fopen(file.c_str(), "w"));
    platform::dump_options o;
    o.dir = file;
    std::string error;
    EXPECT_EQ(platform::open_dump(o, error), nullptr);
    EXPECT_NE(error.find(file), std::string::npos);
    EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(OutputOptions, ParsesValuesInBothSpellings)
{
    const char* argv[] = {"relhell", "--output", "fb", "--fb=/dev/fb1", "--rotate", "270", "--frames=12",
                          "--seed", "99", "--size", "320x240", "--no-vsync", "--colors", "256"};
    platform::options o;
    std::string error;
    ASSERT_TRUE(platform::parse_options(14, argv, o, error)) << error;
    EXPECT_EQ(o.output, platform::output_kind::fb);
    EXPECT_EQ(o.fb_device, "/dev/fb1");
    EXPECT_EQ(o.rotate, render::rotation::r270);
    EXPECT_EQ(o.frames, 12);
    EXPECT_EQ(o.seed, 99u);
    EXPECT_EQ(o.width, 320);
    EXPECT_EQ(o.height, 240);
    EXPECT_FALSE(o.vsync);
    EXPECT_EQ(o.colors, term::color_mode::palette256);
}

TEST(OutputOptions, BadOptionsNameWhatIsWrong)
{
    auto fails = [](std::vector<const char*> args, const char* words) {
        args.insert(args.begin(), "relhell");
        platform::options o;
        std::string error;
        EXPECT_FALSE(platform::parse_options(static_cast<int>(args.size()), args.data(), o, error));
        EXPECT_NE(error.find(words), std::string::npos) << error;
    };
    fails({"--output", "vga"}, "--output: bad value 'vga'");
    fails({"--rotate", "45"}, "--rotate: bad value '45'");
    fails({"--size", "10y10"}, "--size");
    fails({"--frames", "-3"}, "--frames");
    fails({"--frames"}, "--frames needs a value");
    fails({"--hash=1"}, "takes no value");
    fails({"--warp"}, "unknown option '--warp'");
}

TEST(OutputScene, SameSeedSameFramesOtherSeedOtherFrames)
{
    render::canvas a = scene_frame(64, 48, 3, 10), b = scene_frame(64, 48, 3, 10);
    render::canvas c = scene_frame(64, 48, 4, 10), d = scene_frame(64, 48, 3, 11);
    EXPECT_EQ(demo::frame_hash(a.view()), demo::frame_hash(b.view()));
    EXPECT_NE(demo::frame_hash(a.view()), demo::frame_hash(c.view()));
    EXPECT_NE(demo::frame_hash(a.view()), demo::frame_hash(d.view()));  // it moves
}

TEST(OutputScene, ThrustMovesTheShip)
{
    demo::state s = demo::start(1);
    input::tick_command right;
    right.buttons = input::bit(input::action::thrust_right);
    for (int i = 0; i < 30; ++i)
        demo::step(s, right);
    EXPECT_GT(s.ship_x, 0);
    EXPECT_EQ(s.ship_y, 0);
}

}  // namespace
