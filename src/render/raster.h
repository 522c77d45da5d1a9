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

    bool empty() const { return cells_.empty(); }

    // Calls sink(y, x, length, coverage) for every run of pixels with equal
    // non-zero coverage, rows in increasing y, runs in increasing x. Sorts
    // the cells first, so it is not const; the path stays as it was.
    template <class Sink>
    void sweep(fill_rule rule, Sink&& sink);

private:
    struct cell {
        std::int32_t x;
        std::int32_t row;
        std::int64_t cover;
        std::int64_t area;
    };

    void add_clipped(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, int sign);
    void walk_line(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, int sign);
    void deposit(int row, std::int64_t col, std::int64_t fx0, std::int64_t fx1, std::int64_t dy, int sign);
    // Orders cells_ by row (counting sort into sorted_) and each row by x.
    void sort_cells();
    static std::int32_t coverage(std::int64_t v, fill_rule rule);

    int width_ = 0;
    int height_ = 0;
    int min_row_ = 0;
    int max_row_ = -1;
    std::vector<cell> cells_;   // in the order the edges deposit them
    std::vector<cell> sorted_;  // by row, then x
    std::vector<std::int32_t> row_start_;  // sorted_ index of each row from min_row_, one past the end last
    std::vector<std::int32_t> scatter_;    // next free slot of each row while sorting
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
void rasterizer::sweep(fill_rule rule, Sink&& sink)
{
    if (cells_.empty())
        return;
    sort_cells();
    constexpr std::int64_t two_one = std::int64_t{2} << 16;
    const cell* c = sorted_.data();
    for (int y = min_row_; y <= max_row_; ++y) {
        const cell* end = sorted_.data() + row_start_[static_cast<std::size_t>(y - min_row_ + 1)];
        std::int64_t acc = 0;
        int x = 0;
        while (c < end) {
            // Cells of one pixel may come from several edges: merge them.
            const int cx = c->x;
            std::int64_t cover = c->cover, area = c->area;
            for (++c; c < end && c->x == cx; ++c) {
                cover += c->cover;
                area += c->area;
            }
            if (cx > x && acc != 0) {
                const std::int32_t cov = coverage(acc * two_one, rule);
                if (cov)
                    sink(y, x, cx - x, cov);
            }
            const std::int32_t cov = coverage((acc + cover) * two_one - area, rule);
            if (cov)
                sink(y, cx, 1, cov);
            acc += cover;
            x = cx + 1;
        }
        if (acc != 0 && x < width_) {
            const std::int32_t cov = coverage(acc * two_one, rule);
            if (cov)
                sink(y, x, width_ - x, cov);
        }
    }
}

}  // namespace render
