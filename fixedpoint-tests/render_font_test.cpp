// PSF fonts: the built-in font, malformed files rejected with clear errors,
// PSF1, and text drawn bit for bit at integer scales.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "../platform/font_file.h"
#include "psf2_support.h"
#include "render/font.h"
#include "render/painter.h"

namespace {

using bytes = std::vector<unsigned char>;
using psf2_support::put32;

// A PSF2 font of `count` glyphs, 12x3, glyph g filled with byte g; with a
// Unicode table mapping glyph g to U+0041+g and glyph 1 also to U+263A.
bytes make_psf2(std::uint32_t count)
{
    const std::uint32_t size = 3 * 2;
    bytes b = psf2_support::blank_font(count, 12, 3, true);
    for (std::uint32_t g = 0; g < count; ++g)
        std::fill_n(b.begin() + 32 + g * size, size, static_cast<unsigned char>(g));
    for (std::uint32_t g = 0; g < count; ++g) {
        b.push_back(static_cast<unsigned char>(0x41 + g));
        if (g == 1) {
            for (unsigned char c : {0xe2, 0x98, 0xba})
                b.push_back(c);
            for (unsigned char c : {0xfe, 0x43, 0x44})  // a sequence: not a single code point
                b.push_back(c);
        }
        b.push_back(0xff);
    }
    return b;
}

std::string parse_error(const bytes& b)
{
    render::font f;
    std::string error;
    EXPECT_FALSE(render::font::parse_psf(b, f, error));
    return error;
}

TEST(RenderFont, BuiltInFontIsTerminus10x20)
{
    const render::font& f = render::builtin_font();
    EXPECT_EQ(f.width(), 10);
    EXPECT_EQ(f.height(), 20);
    EXPECT_EQ(f.glyph_count(), 256);
    EXPECT_NE(f.glyph_index('A'), f.glyph_index('B'));
    // A space is blank and an 'H' is not.
    const auto ink = [&](char32_t c) {
        int n = 0;
        const std::uint8_t* g = f.glyph(f.glyph_index(c));
        for (int i = 0; i < f.height() * f.row_bytes(); ++i)
            n += __builtin_popcount(g[i]);
        return n;
    };
    EXPECT_EQ(ink(' '), 0);
    EXPECT_GT(ink('H'), 20);
    // Unmapped code points fall back to '?'.
    EXPECT_EQ(f.glyph_index(0x10ffff), f.glyph_index('?'));
}

TEST(RenderFont, Psf2UnicodeTableMapsCodePoints)
{
    render::font f;
    std::string error;
    ASSERT_TRUE(render::font::parse_psf(make_psf2(4), f, error)) << error;
    EXPECT_EQ(f.width(), 12);
    EXPECT_EQ(f.row_bytes(), 2);
    EXPECT_EQ(f.glyph_index('A'), 0);
    EXPECT_EQ(f.glyph_index('D'), 3);
    EXPECT_EQ(f.glyph_index(0x263a), 1);
    EXPECT_EQ(f.glyph(2)[5], 2);
}

TEST(RenderFont, MalformedPsf2IsRejectedWithTheReason)
{
    EXPECT_NE(parse_error(bytes{1, 2, 3, 4, 5}).find("bad magic"), std::string::npos);
    bytes b = make_psf2(4);
    EXPECT_NE(parse_error(bytes(b.begin(), b.begin() + 20)).find("truncated"), std::string::npos);
    bytes count = b;
    put32(count, 16, 1000000);
    EXPECT_NE(parse_error(count).find("runs past the end"), std::string::npos);
    bytes charsize = b;
    put32(charsize, 20, 5);
    EXPECT_NE(parse_error(charsize).find("does not match"), std::string::npos);
    bytes header = b;
    put32(header, 8, 0xfffffff0u);
    EXPECT_NE(parse_error(header).find("header size"), std::string::npos);
    bytes wide = b;
    put32(wide, 28, 4000);
    EXPECT_NE(parse_error(wide).find("out of range"), std::string::npos);
    bytes table = b;
    table.resize(table.size() - 3);
    EXPECT_NE(parse_error(table).find("Unicode table truncated"), std::string::npos);
    bytes utf8 = b;
    utf8[32 + 4 * 6] = 0xc3;  // a lead byte followed by a non-continuation byte
    EXPECT_NE(parse_error(utf8).find("malformed UTF-8"), std::string::npos);
}

TEST(RenderFont, Psf1IsReadToo)
{
    bytes b = {0x36, 0x04, 0x00, 8};
    for (int g = 0; g < 256; ++g)
        for (int r = 0; r < 8; ++r)
            b.push_back(static_cast<unsigned char>(g));
    render::font f;
    std::string error;
    ASSERT_TRUE(render::font::parse_psf(b, f, error)) << error;
    EXPECT_EQ(f.width(), 8);
    EXPECT_EQ(f.height(), 8);
    EXPECT_EQ(f.glyph_index('Z'), 'Z');
    EXPECT_EQ(f.glyph('Z')[7], 'Z');
    b.resize(1000);
    EXPECT_NE(parse_error(b).find("PSF1"), std::string::npos);
}

TEST(RenderFont, FontFilesLoadGzippedAndFallBackWhenMalformed)
{
    // A directory of this run only, so parallel runs never share files.
    const auto dir = std::filesystem::temp_directory_path() / ("rh-fonts-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir);
    const std::string good = (dir / "render_font_good.psf.gz").string();
    const bytes psf = make_psf2(4);
    gzFile gz = gzopen(good.c_str(), "wb");
    ASSERT_TRUE(gz);
    gzwrite(gz, psf.data(), static_cast<unsigned>(psf.size()));
    gzclose(gz);
    std::string error;
    render::font f = platform::load_font(good, error);
    EXPECT_EQ(error, "");
    EXPECT_EQ(f.width(), 12);

    const std::string bad = (dir / "render_font_bad.psf").string();
    std::FILE* out = std::fopen(bad.c_str(), "wb");
    ASSERT_TRUE(out);
    std::fwrite(psf.data(), 1, 40, out);
    std::fclose(out);
    f = platform::load_font(bad, error);
    EXPECT_NE(error.find(bad), std::string::npos);
    EXPECT_NE(error.find("built-in"), std::string::npos);
    EXPECT_EQ(f.width(), render::builtin_font().width());

    f = platform::load_font((dir / "render_font_missing.psf").string(), error);
    EXPECT_NE(error.find("cannot open"), std::string::npos);
    std::filesystem::remove_all(dir);
}

// Each set bit of the glyph becomes a scale x scale block of the colour and
// nothing else is touched, also when the text is clipped by the canvas.
TEST(RenderFont, TextIsDrawnBitForBitAtIntegerScales)
{
    const render::font& f = render::builtin_font();
    for (int scale : {1, 2, 3}) {
        for (int ox : {2, -7}) {
            render::canvas c(40, 70);
            render::painter p(c.view());
            p.clear(0x000000);
            const int width = render::draw_text(p, f, ox, 1, "R", {0xffcc00, 255}, scale);
            EXPECT_EQ(width, f.width() * scale);
            const std::uint8_t* g = f.glyph(f.glyph_index('R'));
            for (int y = 0; y < c.height(); ++y) {
                for (int x = 0; x < c.width(); ++x) {
                    const int gx = x - ox, gy = y - 1;
                    bool on = false;
                    if (gx >= 0 && gy >= 0 && gx < f.width() * scale && gy < f.height() * scale) {
                        const int bx = gx / scale, by = gy / scale;
                        on = g[by * f.row_bytes() + bx / 8] & (0x80 >> (bx % 8));
                    }
                    ASSERT_EQ(c.row(y)[x], on ? 0xffcc00u : 0u) << "scale " << scale << " at " << x << "," << y;
                }
            }
        }
    }
}

// A line of glyphs is drawn as joined rows of bits (up to six glyphs per
// 64-bit row): every set bit of every glyph, clipped on all four sides, is
// the colour and nothing else is touched; translucent, it is the same as
// drawing the glyphs one call each.
TEST(RenderFont, LinesOfGlyphsMatchTheirGlyphsBitForBit)
{
    const render::font& f = render::builtin_font();
    const std::string text = "Relative Hell, proper time 12:34 ok";
    const int ox = -7, oy = -5, w = 250, h = 12;  // cut left, top, bottom and right
    render::canvas c(w, h);
    render::painter p(c.view());
    p.clear(0x000000);
    render::draw_text(p, f, ox, oy, text, {0x40e0ff, 255}, 1);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const int gx = x - ox, gy = y - oy, k = gx / f.width(), bx = gx % f.width();
            bool on = false;
            if (k < static_cast<int>(text.size())) {
                const std::uint8_t* g = f.glyph(f.glyph_index(static_cast<unsigned char>(text[static_cast<std::size_t>(k)])));
                on = g[gy * f.row_bytes() + bx / 8] & (0x80 >> (bx % 8));
            }
            ASSERT_EQ(c.row(y)[x], on ? 0x40e0ffu : 0u) << "at " << x << "," << y;
        }
    }
    render::canvas one_by_one(w, h);
    render::painter q(one_by_one.view());
    p.clear(0x203040);
    q.clear(0x203040);
    render::draw_text(p, f, ox, oy, text, {0xffcc00, 150}, 1);
    for (std::size_t k = 0; k < text.size(); ++k)
        render::draw_text(q, f, ox + static_cast<int>(k) * f.width(), oy, text.substr(k, 1), {0xffcc00, 150}, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            ASSERT_EQ(c.row(y)[x], one_by_one.row(y)[x]) << "at " << x << "," << y;
}

TEST(RenderFont, TextExtentCountsCodePointsAndLines)
{
    const render::font& f = render::builtin_font();
    EXPECT_EQ(render::text_extent(f, "abc\nde\xc3\xa9z", 2), std::make_pair(4 * 20, 2 * 40));
    // Malformed UTF-8 advances one glyph per bad byte and never reads past the end.
    EXPECT_EQ(render::text_extent(f, "\xe2\x98", 1).first, 2 * 10);
}

}  // namespace
