// The tile fill (ads::fill_centres): a pixel is filled exactly when its centre lies inside the
// polygon (edges half-open), checked pixel by pixel against an exact rational point-in-polygon
// test; and two polygons that share an edge cover every pixel of their union once.
#include <gtest/gtest.h>

#include <cmath>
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
