// The row walk of y-monotone paths (render/convex.h), which strokes and most
// polygons take: against a double-precision area reference on random
// strokes (widths 0.5..8, every direction, sub-pixel ends, cut by the canvas
// borders, ends 10^7 px away), and against the general (dense / sorted)
// accumulation on the same paths.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "area_reference.h"
#include "render/canvas.h"
#include "render/convex.h"
#include "render/painter.h"
#include "render/raster.h"

namespace {

using render::fill_rule;
using render::point;

constexpr int width = 97, height = 61;
constexpr double tolerance = 1.0 / 255;

using area_reference::dpoint;
using area_reference::pixel_area;

// Coverage of one contour per pixel (units of 1/coverage_one), by the row
// walk or by the general accumulation.
std::vector<std::int64_t> coverage(std::span<const point> contour, bool row_walk, std::size_t band_limit = std::size_t{1} << 15)
{
    render::rasterizer r;
    r.set_row_walk(row_walk);
    r.set_band_limit(band_limit);
    r.reset(width, height);
    r.add_contour(contour);
    std::vector<std::int64_t> cov(width * height, 0);
    r.sweep(fill_rule::nonzero, [&](int y, int x, int length, std::int32_t c) {
        ASSERT_TRUE(x >= 0 && length > 0 && x + length <= width && y >= 0 && y < height);
        ASSERT_TRUE(c > 0 && c <= render::coverage_one);
        for (int i = 0; i < length; ++i)
            cov[static_cast<std::size_t>(y * width + x + i)] += c;
    });
    return cov;
}

std::vector<dpoint> in_double(std::span<const point> contour)
{
    std::vector<dpoint> out;
    for (point p : contour)
        out.push_back({p.x.to_double(), p.y.to_double()});
    return out;
}

// Random segments: ends anywhere from 10 px outside the canvas to inside,
// every direction, lengths 0..60 px, widths 0.5..8 px; every fourth with
// its second end 10^7 px away.
struct segment {
    point a, b;
    render::fixed w;
};

std::vector<segment> random_segments(unsigned seed, int count)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<segment> out;
    for (int i = 0; i < count; ++i) {
        const double x = -10 + u(rng) * (width + 20), y = -10 + u(rng) * (height + 20);
        const double a = u(rng) * 2 * M_PI;
        const double len = i % 4 == 3 ? 1e7 : u(rng) * 60;
        out.push_back({render::pt(x, y), render::pt(x + len * std::cos(a), y + len * std::sin(a)),
                       render::fixed::from_double(0.5 + 7.5 * u(rng))});
    }
    return out;
}

void expect_near_reference(std::span<const point> outline, const std::vector<std::int64_t>& cov, int case_index)
{
    const std::vector<dpoint> poly = in_double(outline);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const double want = std::min(1.0, std::abs(pixel_area(poly, x, y)));
            const double got = static_cast<double>(cov[static_cast<std::size_t>(y * width + x)]) / render::coverage_one;
            ASSERT_NEAR(got, want, tolerance) << "segment " << case_index << ", pixel " << x << "," << y;
        }
    }
}

TEST(RenderRowWalk, StrokesMatchExactArea)
{
    render::canvas canvas(width, height);
    render::painter p(canvas.view());
    const std::vector<segment> segments = random_segments(7, 400);
    int far = 0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const segment& s = segments[i];
        const std::span<const point> outline = p.capsule_outline(s.a, s.b, s.w);
        ASSERT_TRUE(render::is_y_monotone(outline)) << "segment " << i;  // so the row walk takes it
        const std::vector<point> kept(outline.begin(), outline.end());
        far += std::abs(s.b.x.to_double()) > 1e6 || std::abs(s.b.y.to_double()) > 1e6;
        expect_near_reference(kept, coverage(kept, true), static_cast<int>(i));
    }
    EXPECT_EQ(far, 100);
}

// The row walk and the general accumulation: equal to far below 1/255 (the
// walk rounds the rise per column, 2^-16 px) on strokes and on random
// y-monotone polygons, including ones cut by the borders.
TEST(RenderRowWalk, AgreesWithTheGeneralPath)
{
    render::canvas canvas(width, height);
    render::painter p(canvas.view());
    std::int64_t worst = 0;
    auto compare = [&](std::span<const point> contour) {
        const std::vector<point> kept(contour.begin(), contour.end());
        const std::vector<std::int64_t> walked = coverage(kept, true), general = coverage(kept, false);
        for (std::size_t k = 0; k < walked.size(); ++k)
            worst = std::max(worst, std::abs(walked[k] - general[k]));
    };
    for (const segment& s : random_segments(11, 300))
        compare(p.capsule_outline(s.a, s.b, s.w));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    int monotone = 0;
    for (int i = 0; i < 300; ++i) {
        const double cx = -20 + u(rng) * (width + 40), cy = -20 + u(rng) * (height + 40), r = 2 + u(rng) * 40;
        const int n = 3 + static_cast<int>(u(rng) * 9);
        std::vector<point> poly;
        for (int k = 0; k < n; ++k) {
            const double a = 2 * M_PI * (k + 0.8 * u(rng)) / n, rr = r * (0.5 + 0.5 * u(rng));
            poly.push_back(render::pt(cx + rr * std::cos(a), cy + rr * std::sin(a)));
        }
        if (!render::is_y_monotone<point>(poly))
            continue;
        ++monotone;
        compare(poly);
    }
    EXPECT_GT(monotone, 100);
    EXPECT_LE(worst, render::coverage_one / 1024) << "largest difference " << worst;
}

// The row walk cuts a path into bands of rows, each edge resuming where the
// band before left it: bands of a single row (every edge resumed on every
// row) give the same coverage, bit for bit, as the path in one band.
TEST(RenderRowWalk, BandsOfOneRowGiveTheSameCoverage)
{
    render::canvas canvas(width, height);
    render::painter p(canvas.view());
    int compared = 0;
    auto compare = [&](std::span<const point> contour) {
        const std::vector<point> kept(contour.begin(), contour.end());
        ASSERT_EQ(coverage(kept, true), coverage(kept, true, 1));
        ++compared;
    };
    for (const segment& s : random_segments(17, 200))
        compare(p.capsule_outline(s.a, s.b, s.w));
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 200; ++i) {
        const double cx = -20 + u(rng) * (width + 40), cy = -20 + u(rng) * (height + 40), r = 2 + u(rng) * 60;
        std::vector<point> poly;
        const int n = 3 + static_cast<int>(u(rng) * 6);
        for (int k = 0; k < n; ++k) {
            const double a = 2 * M_PI * (k + 0.5 * u(rng)) / n;
            poly.push_back(render::pt(cx + r * std::cos(a), cy + r * std::sin(a)));
        }
        if (render::is_y_monotone<point>(poly))
            compare(poly);
    }
    EXPECT_GT(compared, 300);
}

TEST(RenderRowWalk, MonotoneTestCountsDirectionChanges)
{
    const std::vector<point> square = {render::pt(1, 1), render::pt(5, 1), render::pt(5, 5), render::pt(1, 5)};
    const std::vector<point> zigzag = {render::pt(0, 0), render::pt(4, 3), render::pt(8, 0), render::pt(12, 3), render::pt(6, 9)};
    const std::vector<point> crescent = {render::pt(0, 0), render::pt(9, 4), render::pt(0, 8), render::pt(4, 4)};
    EXPECT_TRUE(render::is_y_monotone<point>(square));
    EXPECT_FALSE(render::is_y_monotone<point>(zigzag));   // y turns four times
    EXPECT_TRUE(render::is_y_monotone<point>(crescent));  // concave, yet monotone in y
}

// A non-monotone contour still goes the general way, and every rule agrees.
TEST(RenderRowWalk, ConcaveAndNonMonotoneContoursMatchExactArea)
{
    const std::vector<point> zigzag = {render::pt(2.3, 3.1), render::pt(30.7, 40.2), render::pt(55.5, 4.9), render::pt(80.1, 44.4),
                                       render::pt(40.6, 58.3)};
    const std::vector<point> crescent = {render::pt(3.2, 2.5), render::pt(90.3, 30.1), render::pt(4.4, 59.7), render::pt(50.5, 29.9)};
    for (const auto* c : {&zigzag, &crescent})
        expect_near_reference(*c, coverage(*c, true), 0);
}

// Through the painter: a stroke drawn by line() is the fill of its outline
// by the general path, within one 8-bit step per channel.
TEST(RenderRowWalk, PainterStrokesMatchTheGeneralFill)
{
    render::canvas drawn(width, height), general(width, height);
    render::painter p(drawn.view()), q(general.view());
    p.clear(0x102030);
    q.clear(0x102030);
    for (const segment& s : random_segments(3, 200)) {
        p.line(s.a, s.b, s.w, {0xffc040, 200});
        const std::span<const point> drawn_outline = p.capsule_outline(s.a, s.b, s.w);
        const std::vector<point> outline(drawn_outline.begin(), drawn_outline.end());
        render::rasterizer& path = q.begin_path();
        path.set_row_walk(false);
        path.add_contour(outline);
        q.fill_path({0xffc040, 200}, fill_rule::nonzero);
        path.set_row_walk(true);
    }
    int worst = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int shift : {0, 8, 16})
                worst = std::max(worst, std::abs(static_cast<int>((drawn.view().row(y)[x] >> shift) & 255) -
                                                 static_cast<int>((general.view().row(y)[x] >> shift) & 255)));
    EXPECT_LE(worst, 1);
}

}  // namespace
