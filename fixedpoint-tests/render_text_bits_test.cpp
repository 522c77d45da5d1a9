// Rows of bits to pixels (detail::fill_bit_row, each of its loops that this
// processor runs) against the per-pixel definition, and text on fonts of
// many widths (random bitmaps with ink in their padding bits) against the
// bits of the font file, clipped on every side and longer than a run.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "psf2_support.h"
#include "render/fill_bits.h"
#include "render/font.h"
#include "render/painter.h"

namespace {

using render::detail::bit_loop;

const char* name(bit_loop loop) { return loop == bit_loop::avx512 ? "avx512" : loop == bit_loop::avx2 ? "avx2" : "portable"; }

// Random bits of the given density, the bits past `length` in the last
// byte set (they must be ignored); exactly (length + 7) / 8 bytes, so that
// a read past them is caught under make asan.
std::vector<std::uint8_t> random_bits(std::mt19937& rng, int length, double density)
{
    std::vector<std::uint8_t> bits(static_cast<std::size_t>((length + 7) / 8), 0);
    std::bernoulli_distribution on(density);
    for (int k = 0; k < length; ++k)
        if (on(rng))
            bits[static_cast<std::size_t>(k / 8)] |= static_cast<std::uint8_t>(1u << (k % 8));
    if (length % 8)
        bits.back() |= static_cast<std::uint8_t>(0xff << (length % 8));
    return bits;
}

// Each loop sets exactly the pixels whose bit is one, at every length up to
// 300 and every start within a 64-byte line, and leaves the pixels around
// the row alone.
TEST(RenderTextBits, EveryLoopSetsThePixelsOfItsBits)
{
    std::mt19937 rng(20261224);
    constexpr int guard = 80;
    int rows = 0;
    for (bit_loop loop : {bit_loop::portable, bit_loop::avx2, bit_loop::avx512}) {
        if (!render::detail::has_bit_loop(loop))
            continue;
        for (int length = 0; length <= 300; ++length) {
            for (double density : {0.0, 0.05, 0.5, 0.95, 1.0}) {
                const std::vector<std::uint8_t> bits = random_bits(rng, length, density);
                const int start = static_cast<int>(rng() % 16);
                std::vector<std::uint32_t> pixels(static_cast<std::size_t>(length + 2 * guard));
                for (auto& v : pixels)
                    v = rng() & 0xffffffu;
                std::vector<std::uint32_t> expected = pixels;
                const std::uint32_t rgb = rng() & 0xffffffu;
                for (int k = 0; k < length; ++k)
                    if (bits[static_cast<std::size_t>(k / 8)] >> (k % 8) & 1)
                        expected[static_cast<std::size_t>(guard + start + k)] = rgb;
                render::detail::fill_bit_row(loop, pixels.data() + guard + start, bits.data(), length, rgb);
                ASSERT_EQ(pixels, expected) << name(loop) << " loop, length " << length << ", density " << density;
                ++rows;
            }
        }
    }
    // The chosen loop is one of those, and draws the same.
    const std::vector<std::uint8_t> bits = random_bits(rng, 203, 0.5);
    std::vector<std::uint32_t> chosen(203, 7), portable(203, 7);
    render::detail::fill_bit_row(chosen.data(), bits.data(), 203, 0x123456);
    render::detail::fill_bit_row(bit_loop::portable, portable.data(), bits.data(), 203, 0x123456);
    EXPECT_EQ(chosen, portable);
    EXPECT_GE(rows, 301 * 5);
    std::printf("bit loops run here: portable%s%s\n", render::detail::has_bit_loop(bit_loop::avx2) ? ", avx2" : "",
                render::detail::has_bit_loop(bit_loop::avx512) ? ", avx512" : "");
}

// Translucent, each set bit is blended as a one-pixel rectangle of the
// same colour is, and no other pixel changes.
TEST(RenderTextBits, TranslucentBitsBlendAsPixels)
{
    std::mt19937 rng(77);
    render::canvas a(200, 1), b(200, 1);
    for (int x = 0; x < 200; ++x)
        a.row(0)[x] = b.row(0)[x] = rng() & 0xffffffu;
    const std::vector<std::uint8_t> bits = random_bits(rng, 150, 0.4);
    const render::colour c{0x4080ff, 97};
    render::painter(a.view()).fill_bits(30, 0, bits.data(), 150, c);
    render::painter q(b.view());
    for (int k = 0; k < 150; ++k)
        if (bits[static_cast<std::size_t>(k / 8)] >> (k % 8) & 1)
            q.fill_rect(30 + k, 0, 1, 1, c);
    for (int x = 0; x < 200; ++x)
        ASSERT_EQ(a.row(0)[x], b.row(0)[x]) << "at " << x;
}

// A PSF2 font of 128 random glyphs (glyph c shows code point c: no Unicode
// table), padding bits past the width random too.
std::vector<unsigned char> random_psf2(std::mt19937& rng, int width, int height)
{
    std::vector<unsigned char> b = psf2_support::blank_font(128, width, height, false);
    for (std::size_t i = 32; i < b.size(); ++i)
        b[i] = static_cast<unsigned char>(rng() & rng());  // a quarter of the bits: some rows and glyphs empty
    return b;
}

// The pixel (x, y) of text drawn at (ox, oy): on when the font file's bit
// (the top bit of a byte leftmost) under it is set.
bool ink_at(const render::font& f, const std::vector<std::string>& lines, int ox, int oy, int scale, int x, int y)
{
    const int gx = x - ox, gy = y - oy, w = f.width() * scale, h = f.height() * scale;
    if (gx < 0 || gy < 0 || gy / h >= static_cast<int>(lines.size()))
        return false;
    const std::string& line = lines[static_cast<std::size_t>(gy / h)];
    if (gx / w >= static_cast<int>(line.size()))
        return false;
    const std::uint8_t* g = f.glyph(f.glyph_index(static_cast<unsigned char>(line[static_cast<std::size_t>(gx / w)])));
    const int bx = gx % w / scale, by = gy % h / scale;
    return g[by * f.row_bytes() + bx / 8] & (0x80 >> (bx % 8));
}

// Random text on random fonts 1 to 64 pixels wide at scales 1 to 3, drawn at
// random places (cut by any side, or lines longer than one run of glyphs),
// in runs or glyph by glyph as the scaled width allows: every pixel
// is the colour exactly where the font has ink, the background elsewhere.
TEST(RenderTextBits, TextOfEveryFontWidthIsItsFontsBits)
{
    std::mt19937 rng(5);
    for (int width : {1, 3, 7, 8, 9, 10, 12, 16, 17, 31, 33, 50, 57, 58, 59, 63, 64}) {
        const int height = 1 + static_cast<int>(rng() % 24);
        render::font f;
        std::string error;
        ASSERT_TRUE(render::font::parse_psf(random_psf2(rng, width, height), f, error)) << error;
        for (int trial = 0; trial < 8; ++trial) {
            const int scale = trial < 4 ? 1 : 2 + trial % 2;
            const bool long_line = trial == 0 || trial == 6;  // longer than a run
            std::vector<std::string> lines(1 + rng() % 3);
            std::string text;
            for (std::size_t l = 0; l < lines.size(); ++l) {
                std::string& line = lines[l];
                const std::size_t n = long_line ? 2100 / static_cast<std::size_t>(width * scale) + 3 : rng() % 40;
                for (std::size_t k = 0; k < n; ++k)
                    line += static_cast<char>(32 + rng() % 95);
                text += (l ? "\n" : "") + line;
            }
            const int cw = long_line ? 2200 : 300, ch = 3 * height * scale + 10;
            const int ox = long_line ? 5 : static_cast<int>(rng() % 200) - 100, oy = static_cast<int>(rng() % ch) - ch / 2;
            render::canvas c(cw, ch, cw + 3);
            render::painter p(c.view());
            p.clear(0x102030);
            render::draw_text(p, f, ox, oy, text, {0xfedcba, 255}, scale);
            for (int y = 0; y < ch; ++y)
                for (int x = 0; x < cw; ++x)
                    ASSERT_EQ(c.row(y)[x], ink_at(f, lines, ox, oy, scale, x, y) ? 0xfedcbau : 0x102030u)
                        << "width " << width << " height " << height << " scale " << scale << " trial " << trial << " at " << x
                        << "," << y;
        }
    }
}

}  // namespace
