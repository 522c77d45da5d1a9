// Scanline rasterizer with exact-area anti-aliasing (signed-area cells).
//
// Edges are clipped to the canvas in 26.6 (64-bit products, see fixed.h),
// then walked in an internal 16.16 grid. Each pixel cell crossed by an edge
// accumulates
//     cover = sum of dy                (how much the edge spans vertically)
//     area  = sum of dy * (fx0 + fx1)  (twice the area left of the edge)
// so the winding-weighted area of pixel x on its row is
//     v(x) = 2*ONE * (sum of cover of cells left of x) + 2*ONE*cover(x) - area(x)
// in units of 2*ONE^2 = one fully covered pixel. That is the exact area of
// the polygon inside the pixel wherever the polygon's edges do not cross
// inside that pixel. Edges are always walked top to bottom, so an edge
// shared by two polygons produces bit-identical, opposite cells: a tiling
// sums to full coverage with no seam and no double coverage.
//
// Fill rules act on v per pixel: nonzero takes min(|v|, 1); even-odd folds
// |v| with period 2 into a triangle wave (1 for odd windings, 0 for even).
// Where edges of overlapping contours cross inside one pixel this is the
// usual area approximation of vector rasterizers.
//
// Geometry outside the canvas costs nothing per pixel: rows above and below
// are cut away, and parts left (right) of the canvas are projected onto its
// left (right) border, where their cover still reaches the pixels inside.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "render/fixed.h"

namespace render {

enum class fill_rule { nonzero, even_odd };

// Coverage handed to span sinks: 0 (empty) .. coverage_one (full).
constexpr std::int32_t coverage_one = 1 << 16;

class rasterizer {
public:
    // Starts an empty path clipped to [0, width) x [0, height).
    void reset(int width, int height);

    // Adds one closed contour (the last point joins the first). Contours of
    // one path combine by the fill rule (holes: opposite orientation for
    // nonzero, any orientation for even-odd).
    void add_contour(std::span<const point> contour);
    void add_edge(point a, point b);

    bool empty() const { return min_row_ > max_row_; }

    // Calls sink(y, x, length, coverage) for every run of pixels with equal
    // non-zero coverage, rows in increasing y, runs in increasing x.
    template <class Sink>
    void sweep(fill_rule rule, Sink&& sink) const;

private:
    struct cell {
        std::int32_t x;
        std::int32_t next;  // index in cells_, -1 ends the row
        std::int64_t cover;
        std::int64_t area;
    };

    void add_clipped(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, int sign);
    void walk_line(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, int sign);
    void walk_row(int row, std::int64_t xa, std::int64_t ya, std::int64_t xb, std::int64_t yb, int sign);
    void add_cell(int row, std::int32_t x, std::int64_t cover, std::int64_t area);
    static std::int32_t coverage(std::int64_t v, fill_rule rule);

    int width_ = 0;
    int height_ = 0;
    int min_row_ = 0;
    int max_row_ = -1;
    std::vector<cell> cells_;
    std::vector<std::int32_t> heads_;  // first cell of each row, -1 if none
    std::vector<std::int32_t> hints_;  // last cell touched in each row
};

inline std::int32_t rasterizer::coverage(std::int64_t v, fill_rule rule)
{
    constexpr std::int64_t full = std::int64_t{1} << 33;  // 2 * ONE^2, ONE = 2^16
    std::int64_t a = v < 0 ? -v : v;
    if (rule == fill_rule::nonzero) {
        if (a > full)
            a = full;
    } else {
        a &= 2 * full - 1;
        if (a > full)
            a = 2 * full - a;
    }
    return static_cast<std::int32_t>(a >> 17);
}

template <class Sink>
void rasterizer::sweep(fill_rule rule, Sink&& sink) const
{
    constexpr std::int64_t two_one = std::int64_t{2} << 16;
    for (int y = min_row_; y <= max_row_; ++y) {
        std::int64_t acc = 0;
        int x = 0;
        for (std::int32_t i = heads_[static_cast<std::size_t>(y)]; i >= 0;) {
            const cell& c = cells_[static_cast<std::size_t>(i)];
            if (c.x > x && acc != 0) {
                const std::int32_t cov = coverage(acc * two_one, rule);
                if (cov)
                    sink(y, x, c.x - x, cov);
            }
            const std::int32_t cov = coverage((acc + c.cover) * two_one - c.area, rule);
            if (cov)
                sink(y, c.x, 1, cov);
            acc += c.cover;
            x = c.x + 1;
            i = c.next;
        }
        if (acc != 0 && x < width_) {
            const std::int32_t cov = coverage(acc * two_one, rule);
            if (cov)
                sink(y, x, width_ - x, cov);
        }
    }
}

}  // namespace render
