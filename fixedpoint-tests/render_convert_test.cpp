// Output conversion against per-pixel reference formulas: every format,
// strides wider than a row, odd sizes, dithering, the four rotations.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "render/convert.h"

namespace {

using render::pixel_format;
using render::rotation;

std::uint32_t test_colour(int x, int y) { return static_cast<std::uint32_t>((x * 37 + y * 91) & 0xff) << 16 | static_cast<std::uint32_t>((x * 11 + 200 * y) & 0xff) << 8 | static_cast<std::uint32_t>((x * y * 7 + 13) & 0xff); }

render::canvas pattern(int w, int h, int stride)
{
    render::canvas c(w, h, stride);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            c.row(y)[x] = test_colour(x, y);
    return c;
}

std::uint32_t read_pixel(const std::vector<std::uint8_t>& buf, std::size_t stride, int bpp, int x, int y)
{
    std::uint32_t v = 0;
    std::memcpy(&v, buf.data() + y * stride + x * bpp, static_cast<std::size_t>(bpp));
    return v;
}

int round5(int v) { return (v * 31 + 127) / 255; }
int round6(int v) { return (v * 63 + 127) / 255; }

TEST(RenderConvert, AllFormatsHonourStrideAndOddSizes)
{
    const int w = 7, h = 5;
    render::canvas c = pattern(w, h, 9);
    for (pixel_format f : {pixel_format::xrgb8888, pixel_format::xbgr8888, pixel_format::rgb565, pixel_format::bgr565}) {
        const int bpp = render::bytes_per_pixel(f);
        const std::size_t stride = static_cast<std::size_t>(w * bpp + 6);
        std::vector<std::uint8_t> out(stride * h, 0xAB);
        render::convert(c.view(), f, out.data(), stride, false);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const std::uint32_t src = test_colour(x, y);
                const int r = (src >> 16) & 0xff, g = (src >> 8) & 0xff, b = src & 0xff;
                std::uint32_t want = 0;
                switch (f) {
                case pixel_format::xrgb8888: want = src; break;
                case pixel_format::xbgr8888: want = static_cast<std::uint32_t>(b << 16 | g << 8 | r); break;
                case pixel_format::rgb565: want = static_cast<std::uint32_t>(round5(r) << 11 | round6(g) << 5 | round5(b)); break;
                case pixel_format::bgr565: want = static_cast<std::uint32_t>(round5(b) << 11 | round6(g) << 5 | round5(r)); break;
                }
                ASSERT_EQ(read_pixel(out, stride, bpp, x, y), want) << "format " << static_cast<int>(f) << " at " << x << "," << y;
            }
            // The padding past the row is never written.
            for (std::size_t i = static_cast<std::size_t>(w * bpp); i < stride; ++i)
                ASSERT_EQ(out[y * stride + i], 0xAB);
        }
    }
}

TEST(RenderConvert, PrimariesLandInTheNamedBits)
{
    render::canvas c(3, 1);
    c.row(0)[0] = 0xff0000;
    c.row(0)[1] = 0x00ff00;
    c.row(0)[2] = 0x0000ff;
    std::vector<std::uint8_t> out(12);
    render::convert(c.view(), pixel_format::rgb565, out.data(), 12, true);
    EXPECT_EQ(read_pixel(out, 12, 2, 0, 0), 0xf800u);
    EXPECT_EQ(read_pixel(out, 12, 2, 1, 0), 0x07e0u);
    EXPECT_EQ(read_pixel(out, 12, 2, 2, 0), 0x001fu);
    render::convert(c.view(), pixel_format::bgr565, out.data(), 12, true);
    EXPECT_EQ(read_pixel(out, 12, 2, 0, 0), 0x001fu);
    EXPECT_EQ(read_pixel(out, 12, 2, 2, 0), 0xf800u);
    render::convert(c.view(), pixel_format::xbgr8888, out.data(), 12, false);
    EXPECT_EQ(read_pixel(out, 12, 4, 0, 0), 0x0000ffu);
    EXPECT_EQ(read_pixel(out, 12, 4, 2, 0), 0xff0000u);
}

// Ordered dithering keeps the mean of every 4x4 cell: for each grey level
// the 16 quantised values sum to 16 * v * (levels-1) / 255 within one step.
TEST(RenderConvert, DitherPreservesTheMeanOfEachCell)
{
    render::canvas c(4, 4);
    std::vector<std::uint8_t> out(4 * 2 * 4);
    for (int v = 0; v < 256; ++v) {
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                c.row(y)[x] = static_cast<std::uint32_t>(v * 0x010101);
        render::convert(c.view(), pixel_format::rgb565, out.data(), 8, true);
        int red = 0, green = 0;
        for (int y = 0; y < 4; ++y) {
            for (int x = 0; x < 4; ++x) {
                const std::uint32_t p = read_pixel(out, 8, 2, x, y);
                red += static_cast<int>(p >> 11);
                green += static_cast<int>((p >> 5) & 63);
            }
        }
        EXPECT_NEAR(red, 16.0 * v * 31 / 255, 1.0) << "grey " << v;
        EXPECT_NEAR(green, 16.0 * v * 63 / 255, 1.0) << "grey " << v;
    }
    // Black and white stay exact under dithering.
    for (std::uint32_t v : {0x000000u, 0xffffffu}) {
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                c.row(y)[x] = v;
        render::convert(c.view(), pixel_format::rgb565, out.data(), 8, true);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                EXPECT_EQ(read_pixel(out, 8, 2, x, y), v ? 0xffffu : 0u);
    }
}

TEST(RenderConvert, DitherIsIgnoredFor32Bit)
{
    render::canvas c = pattern(5, 3, 5);
    std::vector<std::uint8_t> a(5 * 4 * 3), b(5 * 4 * 3);
    render::convert(c.view(), pixel_format::xrgb8888, a.data(), 20, true);
    render::convert(c.view(), pixel_format::xrgb8888, b.data(), 20, false);
    EXPECT_EQ(a, b);
}

// Source (x, y) of a w x h picture lands, after a clockwise rotation, at:
//   r90: (h-1-y, x)   r180: (w-1-x, h-1-y)   r270: (y, w-1-x)
TEST(RenderConvert, RotationsPlaceEveryPixel)
{
    const int w = 5, h = 3;
    render::canvas c = pattern(w, h, 6);
    for (rotation rot : {rotation::r0, rotation::r90, rotation::r180, rotation::r270}) {
        const bool quarter = rot == rotation::r90 || rot == rotation::r270;
        const int dw = quarter ? h : w, dh = quarter ? w : h;
        const std::size_t stride = static_cast<std::size_t>(dw * 4 + 4);
        std::vector<std::uint8_t> out(stride * dh);
        render::convert(c.view(), pixel_format::xrgb8888, out.data(), stride, false, rot);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                int dx = x, dy = y;
                if (rot == rotation::r90) { dx = h - 1 - y; dy = x; }
                if (rot == rotation::r180) { dx = w - 1 - x; dy = h - 1 - y; }
                if (rot == rotation::r270) { dx = y; dy = w - 1 - x; }
                ASSERT_EQ(read_pixel(out, stride, 4, dx, dy), test_colour(x, y)) << "rotation " << static_cast<int>(rot);
            }
        }
    }
}

TEST(RenderConvert, RotatedSixteenBitDithersInScreenCoordinates)
{
    // A flat colour: the rotated and unrotated dithered screens are the same
    // pattern (the Bayer cell is anchored to the destination).
    render::canvas c(4, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 4; ++x)
            c.row(y)[x] = 0x808080;
    render::canvas t(8, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x)
            t.row(y)[x] = 0x808080;
    std::vector<std::uint8_t> a(8 * 2 * 4), b(8 * 2 * 4);
    render::convert(c.view(), pixel_format::rgb565, a.data(), 16, true, rotation::r90);
    render::convert(t.view(), pixel_format::rgb565, b.data(), 16, true);
    EXPECT_EQ(a, b);
}

}  // namespace

// The fused pass writes the bytes convert() writes and leaves every pixel of
// the canvas (padding columns untouched) at the clear colour: every format,
// dithered or not, every rotation, widths that are not a multiple of the
// vector and chunk sizes.
TEST(RenderConvert, ConvertAndClearMatchesConvertThenClear)
{
    for (const int w : {1, 7, 523, 1029}) {
        const int h = 6, stride = w + 3;
        for (pixel_format f : {pixel_format::xrgb8888, pixel_format::xbgr8888, pixel_format::rgb565, pixel_format::bgr565}) {
            for (rotation rot : {rotation::r0, rotation::r90, rotation::r180, rotation::r270}) {
                for (const bool dither : {false, true}) {
                    const bool quarter = rot == rotation::r90 || rot == rotation::r270;
                    const int bpp = render::bytes_per_pixel(f);
                    const std::size_t dst_stride = static_cast<std::size_t>((quarter ? h : w) * bpp + 5);
                    const std::size_t size = dst_stride * static_cast<std::size_t>(quarter ? w : h);
                    std::vector<std::uint8_t> want(size, 0xab), got(size, 0xab);
                    render::canvas a = pattern(w, h, stride), b = pattern(w, h, stride);
                    for (int y = 0; y < h; ++y)
                        b.row(y)[w] = a.row(y)[w] = 0x123456;  // a padding pixel
                    render::convert(a.view(), f, want.data(), dst_stride, dither, rot);
                    render::convert_and_clear(b.view(), f, got.data(), dst_stride, dither, 0xff102030, rot);
                    ASSERT_EQ(got, want) << render::format_name(f) << " width " << w << " rotation " << static_cast<int>(rot);
                    for (int y = 0; y < h; ++y) {
                        for (int x = 0; x < w; ++x)
                            ASSERT_EQ(b.row(y)[x], 0x102030u) << x << "," << y;
                        ASSERT_EQ(b.row(y)[w], 0x123456u);
                    }
                }
            }
        }
    }
}

// Every 8-bit value of every channel under each of the 16 thresholds of the
// Bayer cell (and undithered), through the vectorised unrotated path and
// the table-driven rotated one, against the defining formula
// q = (v * max + t) / 255 with t = 16 * bayer + 8 (or 127 to round).
TEST(RenderConvert, SixteenBitLevelsMatchTheFormulaForEveryValue)
{
    constexpr int bayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    const int w = 256 * 4 + 3, h = 4;  // each value at the four x phases; an odd width
    render::canvas c(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const auto v = static_cast<std::uint32_t>((x / 4) & 255);
            c.row(y)[x] = 0xff000000u | v << 16 | (255 - v) << 8 | (v * 7 & 255);  // a set X byte is ignored
        }
    for (const bool dither : {false, true}) {
        for (pixel_format f : {pixel_format::rgb565, pixel_format::bgr565}) {
            std::vector<std::uint8_t> out(static_cast<std::size_t>(w * 2 * h));
            render::convert(c.view(), f, out.data(), static_cast<std::size_t>(w * 2), dither);
            // Rotated twice by 180 degrees through the other path must agree too.
            std::vector<std::uint8_t> turned(out.size());
            render::convert(c.view(), f, turned.data(), static_cast<std::size_t>(w * 2), dither, rotation::r180);
            // Windows 8 pixels wide (on x % 4 == 0, keeping the Bayer phase) take the narrowest
            // vector loop, which wide rows leave to their last few pixels: the same bytes.
            for (int x0 = 0; x0 + 8 <= w; x0 += 8) {
                const render::image_view window{c.row(0) + x0, 8, h, c.view().stride};
                std::vector<std::uint8_t> narrow(16 * h);
                render::convert(window, f, narrow.data(), 16, dither);
                for (int y = 0; y < h; ++y)
                    ASSERT_EQ(std::memcmp(narrow.data() + 16 * y, out.data() + static_cast<std::size_t>(w * 2 * y + 2 * x0), 16), 0)
                        << render::format_name(f) << " dither " << dither << " window at " << x0 << "," << y;
            }
            for (int y = 0; y < h; ++y) {
                for (int x = 0; x < w; ++x) {
                    const std::uint32_t px = c.row(y)[x];
                    const int r8 = px >> 16 & 255, g8 = px >> 8 & 255, b8 = px & 255;
                    const int t = dither ? 16 * bayer[y & 3][x & 3] + 8 : 127;
                    const int r = (r8 * 31 + t) / 255, g = (g8 * 63 + t) / 255, b = (b8 * 31 + t) / 255;
                    const std::uint32_t want = static_cast<std::uint32_t>(f == pixel_format::rgb565 ? r << 11 | g << 5 | b : b << 11 | g << 5 | r);
                    ASSERT_EQ(read_pixel(out, static_cast<std::size_t>(w * 2), 2, x, y), want)
                        << render::format_name(f) << " dither " << dither << " at " << x << "," << y;
                    // The rotated picture's pixel (w-1-x, h-1-y) shows this one,
                    // dithered by its own screen position.
                    const int tx = w - 1 - x, ty = h - 1 - y;
                    const int tt = dither ? 16 * bayer[ty & 3][tx & 3] + 8 : 127;
                    const int rr = (r8 * 31 + tt) / 255, gg = (g8 * 63 + tt) / 255, bb = (b8 * 31 + tt) / 255;
                    const std::uint32_t want_turned =
                        static_cast<std::uint32_t>(f == pixel_format::rgb565 ? rr << 11 | gg << 5 | bb : bb << 11 | gg << 5 | rr);
                    ASSERT_EQ(read_pixel(turned, static_cast<std::size_t>(w * 2), 2, tx, ty), want_turned);
                }
            }
        }
    }
    // The division identity the vectorised path relies on, for every x it can meet and beyond.
    for (std::uint32_t x = 0; x < 65535; ++x)
        ASSERT_EQ(((x + 1) * 257) >> 16, x / 255) << x;
}
