// The two accumulations of the rasterizer (dense buffer over the path's box,
// sorted cells) give the same coverage, bit for bit, on random paths, and so
// do the two ways of handing it over (runs, or pixel batches and runs).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "render/fixed.h"
#include "render/raster.h"

namespace {

using render::fill_rule;
using render::point;

constexpr int width = 97, height = 61;

// Coverage per pixel, summed over the runs of the sweep.
std::vector<std::int64_t> swept(render::rasterizer& r, fill_rule rule)
{
    std::vector<std::int64_t> cov(width * height, 0);
    r.sweep(rule, [&](int y, int x, int length, std::int32_t c) {
        ASSERT_TRUE(x >= 0 && length > 0 && x + length <= width && y >= 0 && y < height);
        for (int i = 0; i < length; ++i)
            cov[static_cast<std::size_t>(y * width + x + i)] += c;
    });
    return cov;
}

// The same through sweep_spans, checking that spans come in row order,
// left to right, inside the canvas.
std::vector<std::int64_t> swept_spans(render::rasterizer& r, fill_rule rule)
{
    struct sink {
        std::vector<std::int64_t>& cov;
        int last_y = -1, next_x = 0;

        struct line {
            sink& s;
            int y;
            void at(int x, int length)
            {
                ASSERT_TRUE(x >= 0 && length > 0 && x + length <= width && y >= 0 && y < height);
                ASSERT_TRUE(y > s.last_y || (y == s.last_y && x >= s.next_x)) << y << "," << x;
                s.last_y = y;
                s.next_x = x + length;
            }
            void run(int x, int length, std::int32_t c)
            {
                at(x, length);
                ASSERT_NE(c, 0);
                for (int i = 0; i < length; ++i)
                    s.cov[static_cast<std::size_t>(y * width + x + i)] += c;
            }
            void pixel(int x, std::int32_t c)
            {
                at(x, 1);
                s.cov[static_cast<std::size_t>(y * width + x)] += c;
            }
        };
        line row(int y) { return {*this, y}; }
    };
    std::vector<std::int64_t> cov(width * height, 0);
    sink out{cov};
    r.sweep_spans(rule, out);
    return cov;
}

// A few star contours, some huge or off the canvas, on one path.
void add_random_path(render::rasterizer& r, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0, 1);
    const int contours = 1 + static_cast<int>(u(rng) * 3);
    for (int c = 0; c < contours; ++c) {
        const double reach = u(rng) < 0.2 ? 1e6 : 40;
        const double cx = -20 + u(rng) * (width + 40), cy = -20 + u(rng) * (height + 40);
        const int n = 3 + static_cast<int>(u(rng) * 9);
        std::vector<point> pts;
        for (int k = 0; k < n; ++k) {
            const double a = 2 * M_PI * (k + 0.9 * u(rng)) / n, d = reach * (0.05 + u(rng));
            pts.push_back(render::pt(cx + d * std::cos(a), cy + d * std::sin(a)));
        }
        r.add_contour(pts);
    }
}

TEST(RenderDense, SameCoverageAsSortedCells)
{
    std::mt19937 rng(77);
    render::rasterizer dense, sorted;
    sorted.set_dense_limit(0);
    int nonempty = 0;
    for (int i = 0; i < 300; ++i) {
        const fill_rule rule = i % 2 ? fill_rule::even_odd : fill_rule::nonzero;
        dense.reset(width, height);
        sorted.reset(width, height);
        std::mt19937 copy = rng;
        add_random_path(dense, rng);
        add_random_path(sorted, copy);
        const auto a = swept(dense, rule), b = swept(sorted, rule);
        ASSERT_EQ(a, b) << "path " << i;
        for (std::int64_t v : a)
            if (v != 0) {
                ++nonempty;
                break;
            }
        // Sweeping again gives the same: the dense buffer was left zero.
        ASSERT_EQ(swept(dense, rule), a) << "path " << i;
        ASSERT_EQ(swept_spans(dense, rule), a) << "path " << i;
        ASSERT_EQ(swept_spans(sorted, rule), a) << "path " << i;
    }
    EXPECT_GT(nonempty, 200);
}

}  // namespace
