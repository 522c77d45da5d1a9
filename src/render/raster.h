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
// A path of one y-monotone contour (strokes, convex and most star-shaped
// polygons) is walked a band of rows at a time instead (convex.h), each
// chain's columns kept per row, and each row painted at once with the
// inside between the chains as one run. Other small paths need
// no cells either: pieces are added into a dense buffer over the path's box
// as two slot increments whose prefix sum along the row is v (the
// signed-area accumulation of font rasterizers). Integer sums do not depend
// on order, so the dense and the cell accumulations give the same v, bit
// for bit.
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

#include <algorithm>
#include <cstdint>
#include <cstddef>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "render/convex.h"
#include "render/fixed.h"
#include "render/memory.h"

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

    bool empty() const { return edges_.empty(); }

    // Calls sink(y, x, length, coverage) for every run of pixels with equal
    // non-zero coverage, rows in increasing y, runs in increasing x. Walks
    // the edges into its scratch cells first, so it is not const; the path
    // stays as it was.
    template <class Sink>
    void sweep(fill_rule rule, Sink&& sink);

    // The same coverage, handed over a row at a time: for each row with any
    // coverage, `auto line = sink.row(y)`, then line.pixel(x, coverage) for
    // single pixels (coverage may be 0) and line.run(x, length, coverage)
    // for runs of one non-zero coverage, left to right. Rows in increasing y.
    // Nothing is buffered: the painter blends while the sweep sums.
    template <class Sink>
    void sweep_spans(fill_rule rule, Sink&& sink);

    // Paths whose box holds at most this many pixels are accumulated in a
    // dense buffer, larger ones in sorted cells; both give identical runs
    // (the limit is settable so tests can compare the two).
    void set_dense_limit(std::size_t pixels) { dense_limit_ = pixels; }
    // A path of one y-monotone contour (convex.h) is walked in bands of
    // rows, each row painted at once; its coverage agrees with the general
    // path's within 1/1024 (36/65536 seen). Tests turn this off to compare.
    void set_row_walk(bool on) { row_walk_ = on; }
    // The row walk goes a band of rows at a time (convex.h); bands hold at
    // most this many slots. Tests make bands of one row to compare.
    void set_band_limit(std::size_t slots) { band_.set_limit(slots); }

private:
    // A clipped edge in the 16.16 grid, top to bottom, with its winding sign.
    using edge = clipped_edge;
    struct cell {
        std::int32_t x;
        std::int32_t row;
        std::int64_t cover;
        std::int64_t area;
    };
    // Where walk_line puts the pieces: appended cells or the dense buffer.
    struct cell_list;
    struct dense_grid;

    void cut_edge(point a, point b);
    void add_clipped(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, int sign);
    template <class Target>
    static void walk_line(const edge& e, Target& target);
    // Walks every edge into cells_ and orders them by row (counting sort
    // into sorted_) and each row by x.
    void build_sorted_cells();
    // Walks every edge into dense_ over the path's box; returns false (and
    // does nothing) when the box is larger than dense_limit_.
    bool build_dense();
    template <class Sink>
    void sweep_sorted(fill_rule rule, Sink& sink);
    template <fill_rule rule, class Sink>
    void sweep_dense_rows(Sink& sink);
    // The dense rows to a row sink (sweep_spans's kind); sweep hands them
    // to its run sink through runs_of_rows.
    template <class Sink>
    void sweep_dense(fill_rule rule, Sink& sink);
    template <class RunSink>
    struct runs_of_rows;
    static std::int32_t coverage(std::int64_t v, fill_rule rule);
    template <class Sink>
    void sweep_monotone(fill_rule rule, Sink& sink);
    template <fill_rule rule, class Sink>
    void sweep_monotone_rows(Sink& sink);
    template <fill_rule rule, class Line>
    static void sweep_cells(Line& line, std::int64_t* slots, int col0, int from, int to, std::int64_t& v);

    int width_ = 0;
    int height_ = 0;
    std::vector<edge> edges_;
    int inputs_ = 0;         // contours and edges added since reset
    bool monotone_ = false;  // one y-monotone contour (convex.h)
    bool row_walk_ = true;
    monotone_band band_;
    std::int64_t min_x_ = 0, max_x_ = 0, min_y_ = 0, max_y_ = 0;  // box of edges_ (16.16)

    int min_row_ = 0;
    int max_row_ = -1;
    std::vector<cell> cells_;   // in the order the edges deposit them
    std::vector<cell> sorted_;  // by row, then x
    std::vector<std::int32_t> row_start_;  // sorted_ index of each row from min_row_, one past the end last
    std::vector<std::int32_t> scatter_;    // next free slot of each row while sorting

    // Dense accumulation: for a piece (cover, area) in pixel x the slot x
    // gets 2*ONE*cover - area and slot x+1 gets area, so the prefix sum of a
    // row's slots up to x is exactly the v(x) of the cells above. Rows are
    // dense_stride_ slots wide from column dense_col_; slots touched on a row
    // lie in [row_first_, row_last_]; the sweep zeroes what it reads, so the
    // buffer is all zero between paths.
    std::size_t dense_limit_ = std::size_t{1} << 19;
    std::vector<std::int64_t, buffer_allocator<std::int64_t>> dense_;
    std::vector<std::int32_t> row_first_, row_last_;
    int dense_col_ = 0;
    int dense_stride_ = 0;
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
    if (edges_.empty())
        return;
    if (monotone_ && row_walk_) {
        runs_of_rows<std::remove_reference_t<Sink>> rows{sink};
        sweep_monotone(rule, rows);
        return;
    }
    if (build_dense()) {
        runs_of_rows<std::remove_reference_t<Sink>> rows{sink};
        sweep_dense(rule, rows);
        return;
    }
    build_sorted_cells();
    sweep_sorted(rule, sink);
}

// Single pixels of zero coverage are dropped; runs are passed on.
template <class RunSink>
struct rasterizer::runs_of_rows {
    RunSink& sink;

    struct line {
        RunSink& sink;
        int y;
        void pixel(int x, std::int32_t coverage) const
        {
            if (coverage)
                sink(y, x, 1, coverage);
        }
        void run(int x, int length, std::int32_t coverage) const { sink(y, x, length, coverage); }
    };
    line row(int y) const { return {sink, y}; }
};

template <class Sink>
void rasterizer::sweep_spans(fill_rule rule, Sink&& sink)
{
    if (edges_.empty())
        return;
    if (monotone_ && row_walk_) {
        sweep_monotone(rule, sink);
        return;
    }
    if (build_dense()) {
        sweep_dense(rule, sink);
        return;
    }
    build_sorted_cells();
    auto runs = [&sink](int y, int x, int length, std::int32_t cov) { sink.row(y).run(x, length, cov); };
    sweep_sorted(rule, runs);
}

template <class Sink>
void rasterizer::sweep_dense(fill_rule rule, Sink& sink)
{
    if (rule == fill_rule::nonzero)
        sweep_dense_rows<fill_rule::nonzero>(sink);
    else
        sweep_dense_rows<fill_rule::even_odd>(sink);
}

// A row's prefix sums: a slot followed by zero slots starts a run of one
// coverage (the inside of a shape), other slots are single pixels; from the
// last slot the coverage holds to the right border.
template <fill_rule rule, class Sink>
void rasterizer::sweep_dense_rows(Sink& sink)
{
    for (int y = min_row_; y <= max_row_; ++y) {
        const auto r = static_cast<std::size_t>(y - min_row_);
        const int first = row_first_[r], last = row_last_[r];
        if (first > last)
            continue;
        row_first_[r] = INT32_MAX;
        row_last_[r] = -1;
        std::int64_t* slots = dense_.data() + r * static_cast<std::size_t>(dense_stride_);
        auto line = sink.row(y);
        std::int64_t v = 0;
        for (int x = first; x < last;) {
            v += slots[x];
            slots[x] = 0;
            const std::int32_t c = coverage(v, rule);
            int next = x + 1;
            while (next < last && slots[next] == 0)
                ++next;
            if (next == x + 1)
                line.pixel(dense_col_ + x, c);
            else if (c)
                line.run(dense_col_ + x, next - x, c);
            x = next;
        }
        v += slots[last];
        slots[last] = 0;
        const int px = dense_col_ + last;
        const std::int32_t tail = coverage(v, rule);
        if (tail && px < width_)
            line.run(px, width_ - px, tail);
    }
}

template <class Sink>
void rasterizer::sweep_monotone(fill_rule rule, Sink& sink)
{
    if (rule == fill_rule::nonzero)
        sweep_monotone_rows<fill_rule::nonzero>(sink);
    else
        sweep_monotone_rows<fill_rule::even_odd>(sink);
}

template <fill_rule rule, class Line>
void rasterizer::sweep_cells(Line& line, std::int64_t* slots, int col0, int from, int to, std::int64_t& v)
{
    for (int x = from; x <= to; ++x) {
        v += slots[x];
        slots[x] = 0;
        line.pixel(col0 + x, coverage(v, rule));
    }
}

// Each band of rows: the edges' pieces into the band's slots, then on each
// row the chains' columns pixel by pixel and the columns between them (and
// right of them, where a chain was clamped onto the left border) as runs.
// The two column ranges merge when they touch. Columns are counted from
// col0 (the slots' first) until handed to the sink.
template <fill_rule rule, class Sink>
void rasterizer::sweep_monotone_rows(Sink& sink)
{
    const int col0 = static_cast<int>(min_x_ >> 16), col1 = static_cast<int>(std::min<std::int64_t>(max_x_ >> 16, width_ - 1));
    const int first_row = static_cast<int>(min_y_ >> 16), last_row = static_cast<int>((max_y_ - 1) >> 16);
    if (col1 < col0)
        return;  // only edges on the right border: nothing inside the canvas
    band_.start(edges_, width_, col0, col1, first_row, last_row);
    while (band_.next()) {
        for (int i = 0; i < band_.rows(); ++i) {
            column_range a = band_.columns(0, i), b = band_.columns(1, i);
            band_.columns(0, i) = {};
            band_.columns(1, i) = {};
            if (a.empty())
                std::swap(a, b);
            if (a.empty())
                continue;
            if (!b.empty() && b.lo < a.lo)
                std::swap(a, b);
            if (!b.empty() && b.lo <= a.hi + 1) {
                a.hi = std::max(a.hi, b.hi);
                b = {};
            }
            std::int64_t* slots = band_.slots(i);
            auto line = sink.row(band_.top() + i);
            std::int64_t v = 0;
            sweep_cells<rule>(line, slots, col0, a.lo, a.hi, v);
            int x = a.hi + 1;
            if (!b.empty()) {
                v += slots[x];
                slots[x] = 0;
                const std::int32_t inside = coverage(v, rule);
                if (inside)
                    line.run(col0 + x, b.lo - x, inside);
                sweep_cells<rule>(line, slots, col0, b.lo, b.hi, v);
                x = b.hi + 1;
            }
            v += slots[x];
            slots[x] = 0;
            const std::int32_t tail = coverage(v, rule);
            if (tail && col0 + x < width_)
                line.run(col0 + x, width_ - col0 - x, tail);
        }
    }
}

template <class Sink>
void rasterizer::sweep_sorted(fill_rule rule, Sink& sink)
{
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
