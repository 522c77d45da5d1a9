// Hostile input never crashes or reads out of bounds (run under make asan):
// mutated font files, NaN and infinite coordinates, degenerate shapes, tiny canvases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "render/font.h"
#include "render/painter.h"

namespace {

using render::fixed;
using render::pt;

TEST(RenderRobust, MutatedFontsAreRejectedOrUsable)
{
    const auto original = render::builtin_font_bytes();
    std::mt19937 rng(4242);
    int accepted = 0, rejected = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        std::vector<unsigned char> b(original.begin(), original.end());
        if (trial % 3 == 0) {
            b.resize(rng() % b.size());  // truncated anywhere
        } else {
            const int flips = 1 + static_cast<int>(rng() % 8);
            for (int k = 0; k < flips; ++k) {
                // Mostly the header and the Unicode table, where lengths live.
                const std::size_t at = k % 2 ? rng() % 32 : b.size() - 1 - rng() % std::min<std::size_t>(b.size(), 2000);
                b[at] = static_cast<unsigned char>(rng());
            }
        }
        render::font f;
        std::string error;
        if (render::font::parse_psf(b, f, error)) {
            ++accepted;
            for (char32_t c : {U'A', U'\u00e9', U'\u2192', U'\U0010ffff'}) {
                const int g = f.glyph_index(c);
                ASSERT_TRUE(g >= 0 && g < f.glyph_count());
                volatile std::uint8_t last = f.glyph(g)[f.height() * f.row_bytes() - 1];
                (void)last;
            }
        } else {
            ++rejected;
            EXPECT_FALSE(error.empty());
            EXPECT_EQ(error.find('\n'), std::string::npos);
        }
    }
    EXPECT_GT(rejected, 100);
    EXPECT_GT(accepted, 10);  // harmless changes (bitmap bytes) still load
}

TEST(RenderRobust, NonFiniteAndDegenerateGeometryIsHarmless)
{
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (int size : {1, 2, 7}) {
        render::canvas c(size, size + 1);
        render::painter p(c.view());
        p.clear(0x000000);
        const render::point wild[] = {pt(nan, 3), pt(inf, -inf), pt(-inf, nan), pt(1e300, 1e-300), pt(0.5, 0.5)};
        p.fill_polygon(wild, {0xffffff, 255});
        p.fill_polygon(std::span<const render::point>(wild, 1), {0xffffff, 255});
        p.fill_polygon({}, {0xffffff, 255});
        p.polyline(wild, fixed::from_double(2), {0xff0000, 255}, true);
        p.line(pt(1, 1), pt(1, 1), fixed::from_double(3), {0x00ff00, 255});  // a dot
        p.line(pt(0, 0), pt(5, 5), fixed::from_double(0), {0x00ff00, 255});
        p.line(pt(0, 0), pt(5, 5), fixed::from_double(-2), {0x00ff00, 255});
        p.fill_circle(pt(nan, nan), fixed::from_double(5), {0x0000ff, 255});
        p.fill_circle(pt(0, 0), fixed::from_double(inf), {0x0000ff, 128});
        p.fill_circle(pt(1e7, -1e7), fixed::from_double(1.4e7), {0x0000ff, 128});
        p.fill_circle(pt(0, 0), fixed::from_double(0), {0x0000ff, 255});
        p.stroke_circle(pt(-3e6, 2), fixed::from_double(3e6 + 0.5), fixed::from_double(1), {0xffff00, 255});
        p.arc(pt(0, 0), fixed::from_double(3), 0, nan, fixed::from_double(1), {0xffff00, 255});
        p.arc(pt(0, 0), fixed::from_double(3), 2, 1, fixed::from_double(1), {0xffff00, 255});
        p.arc(pt(0, 0), fixed::from_double(3), -1e9, 1e9, fixed::from_double(1), {0xffff00, 255});
        p.fill_rect(-5, -5, 1 << 30, 1 << 30, {0x123456, 100});
        p.fill_rect(2, 2, -3, 4, {0x123456, 255});
        render::draw_text(p, render::builtin_font(), -3, -10, "\xff\xfe\xc3", {0xffffff, 255}, 0);
        render::draw_text(p, render::builtin_font(), 0, 0, "big", {0xffffff, 255}, 1000);
        for (int y = 0; y < c.height(); ++y)
            for (int x = 0; x < c.width(); ++x)
                EXPECT_EQ(c.row(y)[x] >> 24, 0u);  // the pad byte stays clear
    }
}

// A whole circle with a huge radius seen through a small canvas flattens
// only the visible part: the stroke is still smooth and its pixels lie on
// the true circle.
TEST(RenderRobust, HugeRingIsDrawnWhereItCrossesTheCanvas)
{
    render::canvas c(64, 48);
    render::painter p(c.view());
    p.clear(0);
    const double r = 5e6;
    p.stroke_circle(pt(32, 24 + r), fixed::from_double(r), fixed::from_double(2), {0xffffff, 255});
    // The top of the circle is the row y = 24 (the stroke covers 23..25).
    for (int x = 0; x < 64; ++x) {
        EXPECT_EQ(c.row(24)[x], 0xffffffu) << x;
        EXPECT_EQ(c.row(20)[x], 0u) << x;
        EXPECT_EQ(c.row(28)[x], 0u) << x;
    }
}

}  // namespace
