// The rasterizer and the fixed-point type against a double-precision
// reference: exact pixel areas of random polygons, seamless tilings, fill
// rules, and coordinates of 10^7 px.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "area_reference.h"
#include "render/fixed.h"
#include "render/raster.h"

namespace {

using render::fill_rule;
using render::fixed;
using render::point;

using area_reference::dpoint;
using area_reference::pixel_area;

// Dense coverage (in units of 1/coverage_one) of the rasterizer's current path.
std::vector<std::int64_t> coverage_of(render::rasterizer& r, int w, int h, fill_rule rule)
{
    std::vector<std::int64_t> cov(static_cast<std::size_t>(w * h), 0);
    int last_y = -1, last_end = 0;
    r.sweep(rule, [&](int y, int x, int len, std::int32_t c) {
        EXPECT_GE(y, last_y);
        if (y == last_y) {
            EXPECT_GE(x, last_end);  // runs never overlap
        }
        last_y = y;
        last_end = x + len;
        ASSERT_TRUE(x >= 0 && len > 0 && x + len <= w && y >= 0 && y < h);
        ASSERT_TRUE(c > 0 && c <= render::coverage_one);
        for (int i = 0; i < len; ++i)
            cov[static_cast<std::size_t>(y * w + x + i)] += c;
    });
    return cov;
}

std::vector<point> to_fixed(const std::vector<dpoint>& poly)
{
    std::vector<point> out;
    for (dpoint p : poly)
        out.push_back(render::pt(p.x, p.y));
    return out;
}

// Snaps to the 1/64 grid so the reference sees the polygon the rasterizer sees.
std::vector<dpoint> snapped(const std::vector<dpoint>& poly)
{
    std::vector<dpoint> out;
    for (point p : to_fixed(poly))
        out.push_back({p.x.to_double(), p.y.to_double()});
    return out;
}

// A random star-shaped (so simple) polygon around (cx, cy).
std::vector<dpoint> random_star(std::mt19937& rng, double cx, double cy, double rmin, double rmax, int n)
{
    std::uniform_real_distribution<double> radius(rmin, rmax);
    std::vector<double> angles;
    std::uniform_real_distribution<double> angle(0, 2 * M_PI);
    for (int i = 0; i < n; ++i)
        angles.push_back(angle(rng));
    std::sort(angles.begin(), angles.end());
    std::vector<dpoint> poly;
    for (double a : angles) {
        const double r = radius(rng);
        poly.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return snapped(poly);
}

constexpr double tolerance = 1.0 / 255;

void expect_matches_reference(const std::vector<std::vector<dpoint>>& contours, int w, int h, fill_rule rule,
                              double (*combine)(const std::vector<double>&))
{
    render::rasterizer r;
    r.reset(w, h);
    for (const auto& c : contours) {
        const std::vector<point> f = to_fixed(c);
        r.add_contour(f);
    }
    const std::vector<std::int64_t> cov = coverage_of(r, w, h, rule);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::vector<double> areas;
            for (const auto& c : contours)
                areas.push_back(pixel_area(c, x, y));
            const double want = combine(areas);
            const double got = static_cast<double>(cov[static_cast<std::size_t>(y * w + x)]) / render::coverage_one;
            ASSERT_NEAR(got, want, tolerance) << "pixel " << x << "," << y;
        }
    }
}

double single(const std::vector<double>& a) { return std::abs(a[0]); }

TEST(RenderRaster, RandomPolygonsMatchExactArea)
{
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> u(0, 1);
    for (int trial = 0; trial < 60; ++trial) {
        const int w = 24 + trial % 7, h = 19 + trial % 5;
        // Some polygons poke outside the canvas on every side.
        const auto poly = random_star(rng, u(rng) * w, u(rng) * h, 1 + u(rng) * 4, 4 + u(rng) * 20, 3 + trial % 12);
        expect_matches_reference({poly}, w, h, fill_rule::nonzero, single);
    }
}

TEST(RenderRaster, TinyAndThinPolygonsMatchExactArea)
{
    std::mt19937 rng(777);
    for (int trial = 0; trial < 40; ++trial) {
        const auto poly = random_star(rng, 8.3, 7.7, 0.05, 0.9 + 0.1 * trial, 3 + trial % 4);
        expect_matches_reference({poly}, 16, 16, fill_rule::nonzero, single);
    }
    // A sliver 1/64 px thick.
    expect_matches_reference({snapped({{1, 1}, {14.5, 9}, {14.5, 9.015625}})}, 16, 16, fill_rule::nonzero, single);
}

TEST(RenderRaster, HolesFollowTheFillRule)
{
    const std::vector<dpoint> outer = {{2.3, 2.1}, {20.7, 2.6}, {19.4, 17.2}, {1.6, 15.9}};
    const std::vector<dpoint> inner = {{7.1, 6.2}, {14.4, 6.9}, {13.3, 11.8}, {6.6, 11.5}};
    const std::vector<dpoint> inner_reversed(inner.rbegin(), inner.rend());
    // Even-odd: a hole whatever the orientation.
    expect_matches_reference({snapped(outer), snapped(inner)}, 24, 20, fill_rule::even_odd,
                             [](const std::vector<double>& a) { return std::abs(a[0]) - std::abs(a[1]); });
    // Nonzero: same orientation fills the inner square, the opposite one cuts a hole.
    expect_matches_reference({snapped(outer), snapped(inner)}, 24, 20, fill_rule::nonzero,
                             [](const std::vector<double>& a) { return std::abs(a[0]); });
    expect_matches_reference({snapped(outer), snapped(inner_reversed)}, 24, 20, fill_rule::nonzero,
                             [](const std::vector<double>& a) { return std::abs(a[0]) - std::abs(a[1]); });
}

// A jittered grid of triangles covering more than the canvas: shared edges
// must neither leave a seam nor cover twice, so every pixel sums to one.
void expect_tiling_sums_to_full(int w, int h, double cell, double jitter, double scale_out, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> j(-jitter, jitter);
    const int nx = static_cast<int>(std::ceil(w / cell)) + 3, ny = static_cast<int>(std::ceil(h / cell)) + 3;
    std::vector<dpoint> grid(static_cast<std::size_t>(nx * ny));
    for (int gy = 0; gy < ny; ++gy) {
        for (int gx = 0; gx < nx; ++gx) {
            dpoint p{(gx - 1) * cell + j(rng), (gy - 1) * cell + j(rng)};
            // The outer ring of vertices is pushed far away (up to 10^7 px).
            if (gx == 0 || gy == 0 || gx == nx - 1 || gy == ny - 1)
                p = {w / 2.0 + (p.x - w / 2.0) * scale_out, h / 2.0 + (p.y - h / 2.0) * scale_out};
            grid[static_cast<std::size_t>(gy * nx + gx)] = p;
        }
    }
    std::vector<std::int64_t> sum(static_cast<std::size_t>(w * h), 0);
    render::rasterizer r;
    for (int gy = 0; gy + 1 < ny; ++gy) {
        for (int gx = 0; gx + 1 < nx; ++gx) {
            const dpoint a = grid[static_cast<std::size_t>(gy * nx + gx)], b = grid[static_cast<std::size_t>(gy * nx + gx + 1)];
            const dpoint c = grid[static_cast<std::size_t>((gy + 1) * nx + gx)], d = grid[static_cast<std::size_t>((gy + 1) * nx + gx + 1)];
            // Alternate the diagonal and the orientation of the triangles.
            const bool flip = (gx + gy) % 2;
            const std::vector<std::vector<dpoint>> tris = flip ? std::vector<std::vector<dpoint>>{{a, b, d}, {a, c, d}}
                                                               : std::vector<std::vector<dpoint>>{{a, b, c}, {b, c, d}};
            for (const auto& t : tris) {
                r.reset(w, h);
                r.add_contour(to_fixed(t));
                const auto cov = coverage_of(r, w, h, fill_rule::nonzero);
                for (std::size_t i = 0; i < sum.size(); ++i)
                    sum[i] += cov[i];
            }
        }
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            ASSERT_NEAR(static_cast<double>(sum[static_cast<std::size_t>(y * w + x)]) / render::coverage_one, 1.0, tolerance)
                << "pixel " << x << "," << y;
}

TEST(RenderRaster, TilingSumsToFullCoverage)
{
    // Jitter below a quarter cell keeps every quad convex, so the triangles
    // are a true tiling.
    expect_tiling_sums_to_full(61, 47, 7.3, 1.8, 1.0, 1);
    expect_tiling_sums_to_full(40, 33, 2.1, 0.5, 1.0, 2);
    expect_tiling_sums_to_full(37, 29, 9.0, 2.2, 1.0, 3);
    expect_tiling_sums_to_full(23, 17, 0.7, 0.17, 1.0, 5);
}

TEST(RenderRaster, TilingWithFarVerticesSumsToFullCoverage)
{
    expect_tiling_sums_to_full(50, 40, 8.0, 2.0, 4e5, 4);  // ring at ~10^7 px
}

// Coordinates near the Poincare rim: the reference clips in double.
TEST(RenderRaster, FarCoordinatesNeitherOverflowNorDistort)
{
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> far(-1e7, 1e7);
    std::uniform_real_distribution<double> near(0, 30);
    for (int trial = 0; trial < 30; ++trial) {
        // One vertex on the canvas, two far away: long slivers through it.
        const std::vector<dpoint> tri = snapped({{near(rng), near(rng)}, {far(rng), far(rng)}, {far(rng), far(rng)}});
        expect_matches_reference({tri}, 32, 32, fill_rule::nonzero, single);
    }
    // A screen-covering triangle with vertices at the saturation limit.
    expect_matches_reference({snapped({{-1.6e7, -1.6e7}, {1.6e7, -1.6e7}, {0, 1.6e7}})}, 20, 20, fill_rule::nonzero, single);
}

TEST(RenderRaster, EdgesOnPixelBordersAndCanvasBorders)
{
    expect_matches_reference({{{0, 0}, {8, 0}, {8, 8}, {0, 8}}}, 10, 10, fill_rule::nonzero, single);
    expect_matches_reference({{{3, -5}, {10, -5}, {10, 15}, {3, 15}}}, 10, 10, fill_rule::nonzero, single);
    expect_matches_reference({{{-5, 2.5}, {15, 2.5}, {15, 7.25}, {-5, 7.25}}}, 10, 10, fill_rule::nonzero, single);
}

TEST(RenderFixed, ConversionsRoundAndSaturate)
{
    EXPECT_EQ(fixed::from_double(1.0).raw, 64);
    EXPECT_EQ(fixed::from_double(-0.5).raw, -32);
    EXPECT_EQ(fixed::from_double(0.0078125).raw, 0);   // 1/128 rounds to even
    EXPECT_EQ(fixed::from_double(0.0234375).raw, 2);   // 1.5/64 rounds to even
    EXPECT_EQ(fixed::from_double(1e7).raw, 640000000);
    EXPECT_EQ(fixed::from_double(1e12).raw, fixed::limit);
    EXPECT_EQ(fixed::from_double(-1e12).raw, -fixed::limit);
    EXPECT_EQ(fixed::from_double(INFINITY).raw, fixed::limit);
    EXPECT_EQ(fixed::from_double(NAN).raw, 0);
    EXPECT_EQ(fixed::from_int(3).raw, 192);
    EXPECT_EQ(fixed::from_int(1LL << 40).raw, fixed::limit);
    EXPECT_DOUBLE_EQ(fixed::from_raw(-96).to_double(), -1.5);
    EXPECT_EQ(fixed::from_raw(-96).floor_int(), -2);
    EXPECT_EQ(fixed::from_raw(96).floor_int(), 1);
}

TEST(RenderFixed, ArithmeticUses64BitsAndSaturates)
{
    const fixed big = fixed::from_raw(fixed::limit);
    EXPECT_EQ((big + big).raw, fixed::limit);
    EXPECT_EQ((-big - big).raw, -fixed::limit);
    EXPECT_EQ((fixed::from_double(2.5) * fixed::from_double(-3.0)).raw, fixed::from_double(-7.5).raw);
    EXPECT_EQ((fixed::from_double(1e6) * fixed::from_double(1e6)).raw, fixed::limit);  // product in 64 bits, then saturated
    EXPECT_EQ((fixed::from_raw(3) * fixed::from_raw(32)).raw, 2);  // 96/64 = 1.5 rounds up
    // The overflow rule: differences of any two values fit in int32.
    EXPECT_EQ(static_cast<std::int64_t>((big - (-big)).raw), fixed::limit);
    EXPECT_LT(2LL * fixed::limit, 1LL << 31);
    EXPECT_TRUE(fixed::from_int(2) > fixed::from_int(1));
}

}  // namespace
