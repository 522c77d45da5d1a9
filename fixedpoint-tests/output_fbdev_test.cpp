// The framebuffer sink against a plain file standing in for /dev/fb0's
// memory: the bytes of every visible pixel are exactly the packed colour,
// and not one byte outside the visible area (padding, other lines, the
// second page) is touched. Also geometry checks and the bounded vsync wait.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "../platform/fbdev.h"
#include "../platform/headless.h"
#include "../platform/rawdump.h"
#include "../platform/vsync.h"
#include "demo/scene.h"
#include "host/clock.h"

namespace {

constexpr unsigned char untouched = 0xaa;

// A temporary file of `size` bytes of `untouched`.
struct fb_file {
    std::string path;
    int fd = -1;
    explicit fb_file(std::size_t size)
    {
        char name[] = "/tmp/relhell-fb-XXXXXX";
        fd = mkstemp(name);
        path = name;
        std::vector<unsigned char> fill(size, untouched);
        if (fd >= 0 && write(fd, fill.data(), size) != static_cast<ssize_t>(size))
            fd = -1;
    }
    ~fb_file() { unlink(path.c_str()); }
    std::vector<unsigned char> bytes() const
    {
        std::vector<unsigned char> out;
        FILE* f = std::fopen(path.c_str(), "rb");
        if (f == nullptr)
            return out;
        int c;
        while ((c = std::fgetc(f)) != EOF)
            out.push_back(static_cast<unsigned char>(c));
        std::fclose(f);
        return out;
    }
};

// Channels only 0x00, 0x80, 0xff: 5 bits 0/16/31, 6 bits 0/32/63 without
// any rounding question.
std::uint32_t test_colour(int x, int y)
{
    static constexpr std::uint32_t level[3] = {0x00, 0x80, 0xff};
    int k = x * 7 + y * 5;
    return level[k % 3] << 16 | level[k / 3 % 3] << 8 | level[k / 9 % 3];
}

render::canvas test_frame(int w, int h)
{
    render::canvas c(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            c.row(y)[x] = test_colour(x, y);
    return c;
}

unsigned to5(std::uint32_t v) { return v == 0 ? 0 : v == 0x80 ? 16 : 31; }
unsigned to6(std::uint32_t v) { return v == 0 ? 0 : v == 0x80 ? 32 : 63; }

// The little-endian bytes the screen must hold for colour c.
std::vector<unsigned char> packed(std::uint32_t c, render::pixel_format f)
{
    std::uint32_t r = c >> 16 & 0xff, g = c >> 8 & 0xff, b = c & 0xff, word = 0;
    int n = 4;
    switch (f) {
    case render::pixel_format::xrgb8888: word = r << 16 | g << 8 | b; break;
    case render::pixel_format::xbgr8888: word = b << 16 | g << 8 | r; break;
    case render::pixel_format::rgb565: word = to5(r) << 11 | to6(g) << 5 | to5(b), n = 2; break;
    case render::pixel_format::bgr565: word = to5(b) << 11 | to6(g) << 5 | to5(r), n = 2; break;
    }
    std::vector<unsigned char> out;
    for (int i = 0; i < n; ++i)
        out.push_back(static_cast<unsigned char>(word >> (8 * i)));
    return out;
}

platform::fb_geometry geometry(int bpp, platform::fb_geometry::field r, platform::fb_geometry::field g,
                               platform::fb_geometry::field b)
{
    platform::fb_geometry geo;
    geo.id = "test";
    geo.xres = 7;
    geo.yres = 5;
    geo.xres_virtual = 9;
    geo.yres_virtual = 6;
    geo.xoffset = 2;
    geo.yoffset = 1;
    geo.bits_per_pixel = bpp;
    geo.red = r;
    geo.green = g;
    geo.blue = b;
    geo.line_length = geo.xres_virtual * bpp / 8 + 6;  // padded lines
    geo.smem_len = static_cast<std::size_t>(geo.line_length) * geo.yres_virtual + 10;
    return geo;
}

platform::fb_options quiet_options()
{
    platform::fb_options o;
    o.device = "test-file";
    o.dither = false;
    o.vsync = false;
    o.console = false;
    return o;
}

std::unique_ptr<host::frame_sink> open_on(const fb_file& file, const platform::fb_geometry& g,
                                          const platform::fb_options& o)
{
    std::string error;
    auto sink = platform::open_fb_memory(dup(file.fd), g, o, error);
    EXPECT_NE(sink, nullptr) << error;
    return sink;
}

// Screen pixel (sx, sy) of the visible area must show colour `want(sx, sy)`;
// every other byte of the file must be untouched.
template <typename Want>
void expect_screen(const std::vector<unsigned char>& mem, const platform::fb_geometry& g, render::pixel_format f,
                   int shown_y, Want want)
{
    std::vector<bool> visible(mem.size(), false);
    int bpp = g.bits_per_pixel / 8, wrong = 0;
    for (int sy = 0; sy < g.yres; ++sy)
        for (int sx = 0; sx < g.xres; ++sx) {
            std::size_t at = static_cast<std::size_t>(shown_y + sy) * g.line_length +
                             static_cast<std::size_t>(g.xoffset + sx) * bpp;
            std::vector<unsigned char> expect = packed(want(sx, sy), f);
            for (int i = 0; i < bpp; ++i) {
                visible[at + i] = true;
                wrong += mem[at + i] != expect[static_cast<std::size_t>(i)];
            }
        }
    int touched = 0;
    for (std::size_t i = 0; i < mem.size(); ++i)
        touched += !visible[i] && mem[i] != untouched;
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(touched, 0);
}

struct layout_case {
    const char* name;
    int bpp;
    platform::fb_geometry::field r, g, b;
    render::pixel_format format;
};

class OutputFbdevLayout : public ::testing::TestWithParam<layout_case> {};

TEST_P(OutputFbdevLayout, BytesExactlyRightAndNothingElseTouched)
{
    const layout_case& c = GetParam();
    platform::fb_geometry g = geometry(c.bpp, c.r, c.g, c.b);
    fb_file file(g.smem_len);
    ASSERT_GE(file.fd, 0);
    auto sink = open_on(file, g, quiet_options());
    ASSERT_NE(sink, nullptr);
    EXPECT_EQ(sink->mode().width, 7);
    EXPECT_EQ(sink->mode().height, 5);
    render::canvas frame = test_frame(7, 5);
    sink->present(frame.view());
    expect_screen(file.bytes(), g, c.format, g.yoffset, test_colour);
}

// present_and_clear: the same bytes on the screen as present(), and the
// frame left holding the clear colour for the next one.
TEST_P(OutputFbdevLayout, PresentAndClearShowsTheSameBytesAndClearsTheFrame)
{
    const layout_case& c = GetParam();
    platform::fb_geometry g = geometry(c.bpp, c.r, c.g, c.b);
    for (int turn = 0; turn < 4; ++turn) {
        fb_file file(g.smem_len);
        platform::fb_options o = quiet_options();
        o.rotate = static_cast<render::rotation>(turn);
        auto plain = open_on(file, g, o);
        ASSERT_NE(plain, nullptr);
        host::video_mode m = plain->mode();
        render::canvas frame = test_frame(m.width, m.height);
        plain->present(frame.view());
        std::vector<unsigned char> expected = file.bytes();
        plain.reset();
        fb_file fused_file(g.smem_len);
        auto fused = open_on(fused_file, g, o);
        ASSERT_NE(fused, nullptr);
        fused->present_and_clear(frame.view(), 0x123456);
        EXPECT_EQ(fused_file.bytes(), expected) << c.name << " rotation " << turn;
        int left = 0;
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x) left += frame.row(y)[x] != 0x123456;
        EXPECT_EQ(left, 0) << c.name << " rotation " << turn;
    }
}

INSTANTIATE_TEST_SUITE_P(OutputFbdev, OutputFbdevLayout,
                         ::testing::Values(layout_case{"rgb565", 16, {11, 5}, {5, 6}, {0, 5}, render::pixel_format::rgb565},
                                           layout_case{"bgr565", 16, {0, 5}, {5, 6}, {11, 5}, render::pixel_format::bgr565},
                                           layout_case{"xrgb8888", 32, {16, 8}, {8, 8}, {0, 8}, render::pixel_format::xrgb8888},
                                           layout_case{"xbgr8888", 32, {0, 8}, {8, 8}, {16, 8}, render::pixel_format::xbgr8888}),
                         [](const ::testing::TestParamInfo<layout_case>& i) { return std::string(i.param.name); });

TEST(OutputFbdev, RotationsTurnThePictureClockwise)
{
    platform::fb_geometry g = geometry(16, {11, 5}, {5, 6}, {0, 5});
    for (int turn = 0; turn < 4; ++turn) {
        fb_file file(g.smem_len);
        platform::fb_options o = quiet_options();
        o.rotate = static_cast<render::rotation>(turn);
        auto sink = open_on(file, g, o);
        ASSERT_NE(sink, nullptr);
        host::video_mode m = sink->mode();
        ASSERT_EQ(m.width, turn % 2 == 0 ? 7 : 5);
        ASSERT_EQ(m.height, turn % 2 == 0 ? 5 : 7);
        render::canvas frame = test_frame(m.width, m.height);
        sink->present(frame.view());
        // Screen pixel (sx, sy) shows the picture pixel that a clockwise turn
        // by 90*turn degrees brings there.
        int w = m.width, h = m.height;
        expect_screen(file.bytes(), g, render::pixel_format::rgb565, g.yoffset, [&](int sx, int sy) {
            switch (turn) {
            case 1: return test_colour(sy, h - 1 - sx);
            case 2: return test_colour(w - 1 - sx, h - 1 - sy);
            case 3: return test_colour(w - 1 - sy, sx);
            default: return test_colour(sx, sy);
            }
        });
    }
}

TEST(OutputFbdev, PanThatFailsFallsBackToCopyingIntoTheShownPage)
{
    // Room for two pages and a pan step: the sink tries to flip; a plain file
    // answers no ioctl, so it must copy into the page that is shown.
    platform::fb_geometry g = geometry(32, {16, 8}, {8, 8}, {0, 8});
    g.yoffset = 0;
    g.yres_virtual = 2 * g.yres;
    g.ypanstep = 1;
    g.smem_len = static_cast<std::size_t>(g.line_length) * g.yres_virtual;
    fb_file file(g.smem_len);
    auto sink = open_on(file, g, quiet_options());
    ASSERT_NE(sink, nullptr);
    render::canvas frame = test_frame(7, 5);
    sink->present(frame.view());
    std::vector<unsigned char> mem = file.bytes();
    // The hidden page got the first conversion; blank it out before comparing.
    std::fill(mem.begin() + g.yres * g.line_length, mem.end(), untouched);
    expect_screen(mem, g, render::pixel_format::xrgb8888, 0, test_colour);
    sink->present(frame.view());  // later frames copy directly
    mem = file.bytes();
    std::fill(mem.begin() + g.yres * g.line_length, mem.end(), untouched);
    expect_screen(mem, g, render::pixel_format::xrgb8888, 0, test_colour);
    // A fused present when the pan fails shows the frame too (it is cleared
    // by the conversion into the hidden page, which is then copied).
    fb_file fused_file(g.smem_len);
    auto fused = open_on(fused_file, g, quiet_options());
    ASSERT_NE(fused, nullptr);
    fused->present_and_clear(frame.view(), 0);
    mem = fused_file.bytes();
    std::fill(mem.begin() + g.yres * g.line_length, mem.end(), untouched);
    expect_screen(mem, g, render::pixel_format::xrgb8888, 0, test_colour);
}

TEST(OutputFbdev, BadGeometriesAreRefusedWithAReason)
{
    fb_file file(4096);
    auto refused = [&](platform::fb_geometry g, const char* words) {
        std::string error;
        auto sink = platform::open_fb_memory(dup(file.fd), g, quiet_options(), error);
        EXPECT_EQ(sink, nullptr);
        EXPECT_NE(error.find(words), std::string::npos) << error;
    };
    platform::fb_geometry g = geometry(16, {11, 5}, {5, 6}, {0, 5});
    platform::fb_geometry bad = g;
    bad.bits_per_pixel = 24;
    refused(bad, "unsupported pixel layout 24 bpp");
    bad = g;
    bad.line_length = 10;
    refused(bad, "line_length");
    bad = g;
    bad.xoffset = 5;
    refused(bad, "outside the virtual");
    bad = g;
    bad.smem_len = 20;
    refused(bad, "larger than the framebuffer memory");
}

TEST(OutputFbdev, RefreshPeriodFromTimings)
{
    platform::fb_geometry g;
    g.xres = 640;
    g.yres = 480;
    EXPECT_EQ(platform::fb_refresh_period_ns(g), 1'000'000'000 / 60);  // no pixclock
    // VESA 640x480@60: 25.175 MHz (39722 ps), htotal 800, vtotal 525.
    g.pixclock = 39722;
    g.left_margin = 48;
    g.right_margin = 16;
    g.hsync_len = 96;
    g.upper_margin = 33;
    g.lower_margin = 10;
    g.vsync_len = 2;
    EXPECT_EQ(platform::fb_refresh_period_ns(g), 39722LL * 800 * 525 / 1000);
}

TEST(OutputVsync, WorkingWaitStaysEnabledAndMeasuresThePeriod)
{
    platform::vsync_waiter w([] { std::this_thread::sleep_for(std::chrono::milliseconds(4)); return 0; },
                             1'000'000'000);
    for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(w.wait());
    EXPECT_TRUE(w.enabled());
    EXPECT_GE(w.measured_period_ns(), 4'000'000);
    EXPECT_LT(w.measured_period_ns(), 500'000'000);
}

TEST(OutputVsync, ErrorDisablesIt)
{
    int calls = 0;
    platform::vsync_waiter w([&calls] { ++calls; return EBUSY; }, 1'000'000'000);
    EXPECT_FALSE(w.wait());
    EXPECT_FALSE(w.enabled());
    EXPECT_EQ(w.reason(), std::strerror(EBUSY));
    EXPECT_FALSE(w.wait());
    EXPECT_EQ(calls, 1);  // never asked again
}

TEST(OutputVsync, HangIsCutShortAndDisablesIt)
{
    platform::vsync_waiter w([] { std::this_thread::sleep_for(std::chrono::seconds(3)); return 0; }, 30'000'000);
    std::int64_t start = host::now_ns();
    EXPECT_FALSE(w.wait());
    EXPECT_LT(host::now_ns() - start, 1'000'000'000);  // bounded: not the 3 s of the hang
    EXPECT_FALSE(w.enabled());
    EXPECT_EQ(w.reason(), "no return within 30 ms");
}

}  // namespace

namespace {

std::string read_all(const std::string& path)
{
    std::string out;
    FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr)
        return out;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
        out.append(buf, n);
    std::fclose(f);
    return out;
}

TEST(OutputFbdev, ReadbackEqualsTheHeadlessRawDumpOfTheSameScene)
{
    // What a guest test does on a real /dev/fb0: the screen's bytes after a
    // frame must equal a headless raw dump of the same scene and format
    // (dithering included: its pattern is fixed to screen coordinates).
    char dir_template[] = "/tmp/relhell-readback-XXXXXX";
    ASSERT_NE(mkdtemp(dir_template), nullptr);
    std::string dir = dir_template;
    platform::fb_geometry g = geometry(16, {11, 5}, {5, 6}, {0, 5});
    fb_file file(g.smem_len);
    platform::fb_options o = quiet_options();
    o.dither = true;
    o.rotate = render::rotation::r180;
    o.readback_dir = dir + "/fb";
    auto sink = open_on(file, g, o);
    ASSERT_NE(sink, nullptr);
    demo::state scene = demo::start(9);
    render::canvas frame(7, 5);
    demo::draw(scene, frame.view());
    sink->present(frame.view());

    platform::dump_options d;
    d.dir = dir + "/raw";
    d.png = false;
    d.raw_format = render::pixel_format::rgb565;
    d.width = 7;
    d.height = 5;
    d.rotate = render::rotation::r180;
    std::string error;
    auto dump = platform::open_dump(d, error);
    ASSERT_NE(dump, nullptr) << error;
    dump->present(frame.view());

    std::string from_screen = read_all(dir + "/fb/frame-000000.raw");
    EXPECT_EQ(from_screen.size(), 7u * 5u * 2u);
    EXPECT_EQ(from_screen, read_all(dir + "/raw/frame-000000.raw"));
    EXPECT_EQ(read_all(dir + "/fb/banner.txt"), sink->banner() + "\n");
    platform::dump_geometry geometry;  // the sidecar fbdump2png reads
    ASSERT_TRUE(platform::read_geometry(dir + "/fb/frame-000000.raw.geometry", geometry, error)) << error;
    EXPECT_EQ(geometry.width, 7);
    EXPECT_EQ(geometry.height, 5);
    EXPECT_EQ(geometry.stride, 14u);
    EXPECT_EQ(geometry.format, render::pixel_format::rgb565);
    EXPECT_NE(sink->banner().find("-> rgb565"), std::string::npos);
    EXPECT_NE(sink->banner().find("line_length 24"), std::string::npos);
    std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace

namespace {

TEST(OutputFbdev, MissingVsyncIoctlMeansTimerAndTheBannerSaysWhy)
{
    // A plain file answers FBIO_WAITFORVSYNC with ENOTTY, as drivers
    // without vsync do: the sink paces by timer and says so from the start.
    platform::fb_geometry g = geometry(32, {16, 8}, {8, 8}, {0, 8});
    fb_file file(g.smem_len);
    platform::fb_options o = quiet_options();
    o.vsync = true;
    auto sink = open_on(file, g, o);
    ASSERT_NE(sink, nullptr);
    EXPECT_TRUE(sink->paced());
    std::string want = std::string("vsync timer (FBIO_WAITFORVSYNC: ") + std::strerror(ENOTTY) + ") 60.00 Hz";
    EXPECT_NE(sink->banner().find(want), std::string::npos) << sink->banner();
}

}  // namespace
