// The band-by-band walk of a y-monotone path (used by rasterizer, raster.h).
//
// A contour that changes vertical direction only twice (every convex one,
// many star-shaped ones), clipped like any path (rows cut, x clamped onto
// the canvas borders, see raster.cpp), has its downward edges in one chain
// and its upward edges in another, each crossing every row at most once.
// So the columns each chain touches on a row are known, and the columns
// between the chains' pieces (the inside) become one run without being
// read. The cells are those of the general walk (the same signed cover and
// area), the row crossings exact, the column crossings within a row stepped
// by the edge's rounded rise per column (see edge_cursor): the coverage
// agrees with the general path's to a few 2^-16 px per pixel.
#pragma once

#include <cstdint>
#include <cstddef>
#include <span>
#include <vector>

namespace render {

// An edge clipped to the canvas, in the 16.16 grid, top to bottom, with the
// winding sign of its original direction (+1 downward).
struct clipped_edge {
    std::int64_t x0, y0, x1, y1;
    int sign;
};

// Floor division for a positive denominator.
inline std::int64_t floor_div(std::int64_t num, std::int64_t den)
{
    std::int64_t q = num / den;
    if ((num % den) < 0)
        --q;
    return q;
}

// An exact floor((num + k * step) / den) for k = 0, 1, 2..., den > 0,
// advanced by additions only.
struct exact_stepper {
    std::int64_t q = 0, r = 0, dq = 0, dr = 0, den = 1;

    void start(std::int64_t num, std::int64_t step, std::int64_t denominator);
    // The carry is taken without a branch: it comes with the fraction of the
    // step, so it hardly repeats in a pattern a predictor could follow.
    void next()
    {
        r += dr;
        const std::int64_t carry = r >= den;
        q += dq + carry;
        r -= den & -carry;
    }
};

// The columns whose pixels received pieces on a row (empty: lo > hi).
struct column_range {
    int lo = INT32_MAX, hi = -1;
    bool empty() const { return lo > hi; }
};

// An edge walked a row at a time. Where it crosses a row boundary is exact
// (the floor stepped by additions, as in raster.cpp's walk_edge); within a
// row, each column it crosses whole gets the edge's rise per column and the
// last one the rest, so a row's pieces add up to its exact height and the
// run right of them is exact. (Rounding the rise per column moves an
// edge pixel's area by at most 2^-16 px per column crossed.)
struct edge_cursor {
    std::int64_t x = 0, y = 0, x1 = 0, y1 = 0;
    std::int64_t col = 0;
    std::int64_t row = 0, last_row = 0, next_y = 0;
    std::int64_t rise = 0;  // y advance per whole column crossed (16.16)
    int inc = 0;            // +1 heading right, -1 left, 0 vertical
    int sign = 1;
    bool done = false;
    exact_stepper xcross;

    void start(const clipped_edge& e);
};

// The pieces of a y-monotone path, a band of rows at a time. Each edge is
// walked over the band's rows on its own, its state in registers, into a
// box of slots (slot c gets 2*ONE*cover - area, slot c+1 area, so a row's
// prefix sum is the signed area of the cells left of a pixel); the columns
// each chain (downward edges: chain 0, upward: chain 1) touched on a row
// are kept per row. Integer sums do not depend on order, so walking edge by
// edge gives the slots a row-by-row walk of both chains would.
class monotone_band {
public:
    // Edges clipped to a canvas `width` wide, their cells within columns
    // [col0, col1] and rows [row0, row1].
    void start(std::span<const clipped_edge> edges, int width, int col0, int col1, int row0, int row1);
    // Walks every edge's pieces on the next band of rows; false past the last.
    bool next();
    int top() const { return top_; }
    int rows() const { return rows_; }
    // Slots of band row i, indexed by column - col0; emptied by the reader.
    std::int64_t* slots(int i) { return box_.data() + static_cast<std::size_t>(i) * stride_; }
    // Columns (less col0) chain k touched on band row i; reset by the reader.
    column_range& columns(int k, int i) { return columns_[static_cast<std::size_t>(2 * i + k)]; }

    // Bands hold at most this many slots (256 KiB by default), so a
    // stroke's or a polygon's box stays in the cache and a full-screen shape
    // is a few dozen bands; at least one row. Settable so that tests can
    // cut paths into bands of one row.
    void set_limit(std::size_t slots) { limit_ = slots; }

private:
    template <int step>
    void short_edge(const clipped_edge& e, int i, int rows);

    std::vector<edge_cursor> cursors_;
    std::vector<std::int64_t> box_;       // all zero between bands
    std::vector<column_range> columns_;  // all empty between bands
    std::size_t limit_ = std::size_t{1} << 15;
    std::size_t stride_ = 0;
    int col0_ = 0, top_ = 0, rows_ = 0, band_rows_ = 0, last_row_ = -1;
};

// Whether a closed contour is y-monotone: going round it, y changes
// direction at most twice (horizontal edges aside), so its downward edges
// form one chain and its upward edges another, each crossing a row at most
// once. Convex contours are; so are many star-shaped ones. Nothing else is
// required: the row walk sums the same pieces as the general one whatever
// the chains do between them.
template <class Point>
bool is_y_monotone(std::span<const Point> contour)
{
    int flips = 0, dir = 0, first = 0;
    const std::size_t n = contour.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::int32_t y0 = contour[k].y.raw, y1 = contour[k + 1 == n ? 0 : k + 1].y.raw;
        const int d = y1 > y0 ? 1 : y1 < y0 ? -1 : 0;
        if (d == 0)
            continue;
        if (first == 0)
            first = d;
        else if (d != dir)
            ++flips;
        dir = d;
    }
    if (first != 0 && dir != first)
        ++flips;  // the turn from the last edge back to the first
    return flips <= 2;
}

}  // namespace render
