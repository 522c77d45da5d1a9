// Raw framebuffer dumps: written bytes and sidecar, read back in every format,
// and geometries that do not fit the file rejected.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <fstream>
#include <iterator>
#include <vector>

#include "../platform/rawdump.h"

namespace {

using render::pixel_format;

// Unique per run, so parallel runs (plain and sanitised) never share files.
std::string temp_path(const char* name)
{
    static const std::string tag = std::to_string(std::random_device{}());
    return (std::filesystem::temp_directory_path() / ("rh-" + tag + "-" + name)).string();
}

render::canvas gradient(int w, int h)
{
    render::canvas c(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            c.row(y)[x] = static_cast<std::uint32_t>((x * 23) % 256 << 16 | (y * 41) % 256 << 8 | (x * y) % 256);
    return c;
}

TEST(RenderDump, RoundTripsEveryFormat)
{
    const render::canvas c = gradient(11, 6);
    render::canvas copy = c;
    const std::string path = temp_path("render_dump.raw");
    for (pixel_format f : {pixel_format::xrgb8888, pixel_format::xbgr8888, pixel_format::rgb565, pixel_format::bgr565}) {
        std::string error;
        ASSERT_TRUE(platform::write_raw_dump(path, copy.view(), f, false, error)) << error;
        EXPECT_EQ(std::filesystem::file_size(path), 11u * 6u * static_cast<unsigned>(render::bytes_per_pixel(f)));
        platform::dump_geometry g;
        ASSERT_TRUE(platform::read_geometry(path + ".geometry", g, error)) << error;
        EXPECT_EQ(g.width, 11);
        EXPECT_EQ(g.height, 6);
        EXPECT_EQ(g.format, f);
        render::canvas back;
        ASSERT_TRUE(platform::read_raw_dump(path, g, 0, back, error)) << error;
        for (int y = 0; y < 6; ++y) {
            for (int x = 0; x < 11; ++x) {
                const std::uint32_t a = c.row(y)[x], b = back.row(y)[x];
                // 565 keeps 5/6/5 bits: each channel within half a step.
                const int tol = render::bytes_per_pixel(f) == 4 ? 0 : 4;
                for (int shift : {16, 8, 0})
                    ASSERT_NEAR(static_cast<int>(a >> shift & 255), static_cast<int>(b >> shift & 255), tol);
            }
        }
    }
    std::remove(path.c_str());
    std::remove((path + ".geometry").c_str());
}

// The dump is converted a band of rows at a time: its bytes must be those of
// one whole-frame conversion, dither phase included, for a height that is
// not a multiple of the band and a source with padded rows.
TEST(RenderDump, BandedWriteMatchesWholeFrameConversion)
{
    const int w = 9, h = 37;
    render::canvas c(w, h, 12);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            c.row(y)[x] = static_cast<std::uint32_t>((x * 29 + y * 7) % 256 << 16 | (y * 53) % 256 << 8 | (x * y * 3) % 256);
    const std::string path = temp_path("render_dump_banded.raw");
    for (pixel_format f : {pixel_format::xrgb8888, pixel_format::xbgr8888, pixel_format::rgb565, pixel_format::bgr565}) {
        for (bool dither : {false, true}) {
            const std::size_t stride = static_cast<std::size_t>(w * render::bytes_per_pixel(f));
            std::vector<std::uint8_t> want(stride * h);
            render::convert(render::image_view{c.row(0), w, h, c.stride()}, f,
                            want.data(), stride, dither);
            std::string error;
            ASSERT_TRUE(platform::write_raw_dump(path, render::image_view{c.row(0), w, h, c.stride()}, f, dither, error))
                << error;
            std::ifstream in(path, std::ios::binary);
            std::vector<std::uint8_t> got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            EXPECT_EQ(got, want) << render::format_name(f) << (dither ? " dithered" : "");
        }
    }
    std::remove(path.c_str());
    std::remove((path + ".geometry").c_str());
}

// A copy of /dev/fb0: rows padded to a longer line length, two pages.
TEST(RenderDump, ReadsPaddedRowsAndLaterPages)
{
    const int w = 5, h = 3;
    const std::size_t stride = 16;
    std::vector<std::uint8_t> fb(stride * h * 2, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint16_t v = static_cast<std::uint16_t>(0xf800 | (x + y));  // red + a little blue
            std::memcpy(&fb[stride * h + stride * y + 2 * x], &v, 2);                // page 2
        }
    const std::string path = temp_path("render_fb0_copy.raw");
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(fb.data()), static_cast<std::streamsize>(fb.size()));
    render::canvas back;
    std::string error;
    ASSERT_TRUE(platform::read_raw_dump(path, {w, h, stride, pixel_format::rgb565}, stride * h, back, error)) << error;
    EXPECT_EQ(back.row(2)[4], 0xff0000u | ((6u << 3) | (6u >> 2)));
    EXPECT_EQ(back.row(0)[0], 0xff0000u);
    // Too short, too narrow a stride, a bad sidecar: one-line errors naming the file.
    EXPECT_FALSE(platform::read_raw_dump(path, {w, h, stride, pixel_format::rgb565}, stride * h + 8, back, error));
    EXPECT_NE(error.find(path), std::string::npos);
    EXPECT_NE(error.find("too short"), std::string::npos);
    EXPECT_FALSE(platform::read_raw_dump(path, {w, h, 8, pixel_format::rgb565}, 0, back, error));
    EXPECT_NE(error.find("stride"), std::string::npos);
    std::ofstream(path + ".geometry") << "width=5\n";
    platform::dump_geometry g;
    EXPECT_FALSE(platform::read_geometry(path + ".geometry", g, error));
    EXPECT_NE(error.find(path + ".geometry"), std::string::npos);
    std::remove(path.c_str());
    std::remove((path + ".geometry").c_str());
}

TEST(RenderDump, FormatNamesRoundTrip)
{
    for (pixel_format f : {pixel_format::xrgb8888, pixel_format::xbgr8888, pixel_format::rgb565, pixel_format::bgr565}) {
        pixel_format back;
        ASSERT_TRUE(render::parse_format(render::format_name(f), back));
        EXPECT_EQ(back, f);
    }
    pixel_format back;
    EXPECT_FALSE(render::parse_format("rgb888", back));
}

}  // namespace
