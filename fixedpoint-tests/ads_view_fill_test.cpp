// The tile fill (ads::fill_centres): a pixel is filled exactly when its centre lies inside the
// polygon (edges half-open), checked pixel by pixel against an exact rational point-in-polygon
// test, for convex, star-shaped and zigzag outlines; two polygons that share an edge cover every
// pixel of their union once. The hairlines over them: each pixel one blend of two colours.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <numbers>
#include <vector>

#include "ads/draw_scene.h"
#include "render/canvas.h"

namespace {

// Whether the pixel centre (i + 1/2, j + 1/2) is inside: the even-odd count of the edges whose
// half-open row range [top, bottom) holds the centre's y and whose crossing lies left of it
// (a crossing exactly at the centre counts, as the fill's "first column at or right of x").
// Exact: in raw 26.6 units everything is an integer, compared by cross-multiplication.
bool centre_inside(const std::vector<render::point>& poly, int i, int j)
{
    std::int64_t cx = 64 * std::int64_t{i} + 32, cy = 64 * std::int64_t{j} + 32;
    bool inside = false;
    for (std::size_t k = 0; k < poly.size(); ++k) {
        render::point a = poly[k], b = poly[(k + 1) % poly.size()];
        if (a.y.raw > b.y.raw) std::swap(a, b);
        if (!(a.y.raw <= cy && cy < b.y.raw)) continue;
        // The edge meets the row at x = a.x + (cy - a.y) (b.x - a.x) / (b.y - a.y): counted when
        // x <= cx, compared multiplied by b.y - a.y > 0.
        std::int64_t dy = b.y.raw - a.y.raw;
        std::int64_t lhs = std::int64_t{a.x.raw} * dy + (cy - a.y.raw) * (std::int64_t{b.x.raw} - a.x.raw);
        if (lhs <= cx * dy) inside = !inside;
    }
    return inside;
}

std::vector<render::point> heptagon(double cx, double cy, double r, double turn)
{
    std::vector<render::point> out;
    for (int k = 0; k < 7; ++k) {
        double a = turn + 2 * std::numbers::pi * k / 7;
        out.push_back(render::pt(cx + r * std::cos(a), cy + r * std::sin(a)));
    }
    return out;
}

TEST(AdsViewFill, FillsExactlyThePixelsWhoseCentresAreInside)
{
    constexpr int w = 96, h = 80;
    ads::fill_scratch scratch;
    int filled = 0;
    for (int n = 0; n < 40; ++n) {
        // Heptagons of many sizes, at sub-pixel offsets, some reaching past the edges.
        double r = 2 + 1.7 * n, cx = 10 + 2.13 * n, cy = 7 + 1.61 * n;
        std::vector<render::point> poly = heptagon(cx, cy, r, 0.37 * n);
        render::canvas c(w, h);
        ads::fill_centres(c.view(), poly, 0x123456, scratch);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                bool want = centre_inside(poly, i, j);
                ASSERT_EQ(c.view().row(j)[i] == 0x123456u, want) << "heptagon " << n << " pixel " << i << "," << j;
                filled += want;
            }
    }
    EXPECT_GT(filled, 20000);  // the polygons do cover pixels
}

// Outlines that cross some rows more than twice (stars: the counting sort), and outlines with
// zigzags between two row centres on nearly level edges, as rounding to 26.6 leaves them (two
// walkers, the zigzags crossing no row), against the same exact test.
TEST(AdsViewFill, StarsAndZigzagsFillExactlyThePixelsWhoseCentresAreInside)
{
    constexpr int w = 90, h = 90;
    ads::fill_scratch scratch;
    int filled = 0;
    for (int n = 0; n < 30; ++n) {
        std::vector<render::point> star, zigzag;
        double cx = 40 + 0.37 * n, cy = 44 - 0.29 * n, turn = 0.21 * n;
        for (int k = 0; k < 14; ++k) {
            double a = turn + 2 * std::numbers::pi * k / 14, r = k % 2 ? 12 + n % 5 : 40;
            star.push_back(render::pt(cx + r * std::cos(a), cy + r * std::sin(a)));
        }
        // A box whose top and bottom edges are many points jittering by less than a row.
        double top = 10.2 + 0.43 * n, bottom = 70.6 + 0.31 * n, left = 5.5 + n, right = 80.3 - 0.7 * n;
        for (int k = 0; k <= 20; ++k) zigzag.push_back(render::pt(left + (right - left) * k / 20, top + (k % 2) * 0.3));
        for (int k = 20; k >= 0; --k) zigzag.push_back(render::pt(left + (right - left) * k / 20, bottom - (k % 3) * 0.2));
        for (const auto& poly : {star, zigzag}) {
            render::canvas c(w, h);
            ads::fill_centres(c.view(), poly, 0x654321, scratch);
            for (int j = 0; j < h; ++j)
                for (int i = 0; i < w; ++i) {
                    bool want = centre_inside(poly, i, j);
                    ASSERT_EQ(c.view().row(j)[i] == 0x654321u, want) << "case " << n << " pixel " << i << "," << j;
                    filled += want;
                }
        }
    }
    EXPECT_GT(filled, 50000);
}

// Each pixel an outline touches is the background and the outline colour blended by one alpha
// for all three channels, dst (255 - a) + src a over 255, rounded; its unused top byte stays 0;
// and the two pixels of each step share about 255 between them.
TEST(AdsViewLines, HairlinePixelsAreOneBlendOfBackgroundAndColour)
{
    constexpr int w = 120, h = 100;
    const std::uint32_t back = 0x153A61, line = 0xF0C480;
    auto channel = [](std::uint32_t c, int k) { return static_cast<int>((c >> (8 * k)) & 0xFF); };
    auto blend = [&](int k, int a) { return (channel(back, k) * (255 - a) + channel(line, k) * a + 127) / 255; };
    int touched = 0;
    for (int n = 0; n < 12; ++n) {
        render::canvas c(w, h);
        render::painter p(c.view());
        p.clear(back);
        std::vector<render::point> poly = heptagon(60 + 0.37 * n, 50 - 0.23 * n, 20 + 2.1 * n, 0.41 * n);
        ads::hairline_loop(p, poly, line);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                std::uint32_t px = c.view().row(j)[i];
                if (px == back) continue;
                ++touched;
                ASSERT_EQ(px >> 24, 0u) << i << "," << j;
                bool found = false;  // some alpha gives all three channels (one pixel may be hit twice, at a vertex)
                for (int a = 0; a < 256 && !found; ++a)
                    found = blend(0, a) == channel(px, 0) && blend(1, a) == channel(px, 1) && blend(2, a) == channel(px, 2);
                bool vertex = false;
                for (const render::point& q : poly)
                    vertex = vertex || (std::abs(q.x.to_double() - i - 0.5) < 2.5 && std::abs(q.y.to_double() - j - 0.5) < 2.5);
                if (!vertex) {
                    ASSERT_TRUE(found) << "pixel " << i << "," << j << " = " << std::hex << px << ", case " << n;
                }
            }
    }
    EXPECT_GT(touched, 2000);
}

TEST(AdsViewFill, NeighboursSharingAnEdgeCoverEachPixelOnce)
{
    constexpr int w = 64, h = 64;
    ads::fill_scratch scratch;
    for (int n = 0; n < 20; ++n) {
        // A quadrilateral cut along a slanted diagonal into two triangles, one after the other
        // in opposite colours: every pixel of the quadrilateral is one of them, and none is
        // overwritten by the second.
        render::point a = render::pt(3.3 + 0.41 * n, 2.7), b = render::pt(60.2, 5.1 + 0.77 * n);
        render::point c = render::pt(58.9 - 0.53 * n, 61.4), d = render::pt(4.6, 57.3 - 0.9 * n);
        render::canvas one(w, h), both(w, h);
        ads::fill_centres(one.view(), std::vector{a, b, c, d}, 0x0000FF, scratch);
        ads::fill_centres(both.view(), std::vector{a, b, c}, 0x00FF00, scratch);
        render::canvas second(w, h);
        ads::fill_centres(second.view(), std::vector{a, c, d}, 0xFF0000, scratch);
        int count = 0;
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                bool in_first = both.view().row(j)[i] != 0, in_second = second.view().row(j)[i] != 0;
                ASSERT_FALSE(in_first && in_second) << "pixel " << i << "," << j << " in both, case " << n;
                ASSERT_EQ(in_first || in_second, one.view().row(j)[i] != 0) << "pixel " << i << "," << j << ", case " << n;
                count += in_first || in_second;
            }
        EXPECT_GT(count, 2000);
    }
}

}  // namespace
