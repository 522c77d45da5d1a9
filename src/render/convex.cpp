// The band-by-band walk of y-monotone paths (see convex.h): the edge walk of
// raster.cpp cut into rows, each edge walked over a band of rows at a time.
#include "render/convex.h"

#include <algorithm>

namespace render {

namespace {

constexpr int grid_bits = 16;  // the rasterizer's internal 16.16 grid
constexpr std::int64_t grid_one = std::int64_t{1} << grid_bits;

}  // namespace

void exact_stepper::start(std::int64_t num, std::int64_t step, std::int64_t denominator)
{
    den = denominator;
    q = floor_div(num, den);
    r = num - q * den;
    dq = floor_div(step, den);
    dr = step - dq * den;
}

// The row crossings (x at each y = k*ONE) are floors of the exact values,
// stepped from the edge's top end (the stepper starts only when the edge
// crosses a row boundary: divisions are the costly part of short edges).
void edge_cursor::start(const clipped_edge& e)
{
    const std::int64_t dx = e.x1 - e.x0, dy = e.y1 - e.y0;
    x = e.x0;
    y = e.y0;
    x1 = e.x1;
    y1 = e.y1;
    sign = e.sign;
    row = e.y0 >> grid_bits;
    last_row = (e.y1 - 1) >> grid_bits;
    inc = dx > 0 ? 1 : dx < 0 ? -1 : 0;
    // Heading right a position on a column boundary belongs to the column
    // on its left, heading left to the one on its right (as in walk_edge).
    col = dx > 0 ? e.x0 >> grid_bits : dx < 0 ? (e.x0 - 1) >> grid_bits : e.x0 >> grid_bits;
    rise = -1;  // divided out when the edge first crosses a column within a row
    next_y = (row + 1) << grid_bits;
    done = false;
    if (row != last_row)
        xcross.start((next_y - e.y0) * dx, grid_one * dx, dy);
    xcross.q += e.x0;
}

namespace {

// The column an edge heading `step` ends a row in, from the column it
// entered in and where it leaves the row (heading right a position on a
// column boundary belongs to the column on its left, heading left to the
// one on its right).
template <int step>
std::int64_t last_column(std::int64_t c0, std::int64_t xe)
{
    return step > 0 ? std::max(c0, (xe - 1) >> grid_bits) : step < 0 ? std::min(c0, xe >> grid_bits) : c0;
}

// An edge's pieces on one row, from (x, y) in column c0 to (xe, ye) in
// column c1, into the row's slots s (slot c gets 2*ONE*cover - area, slot
// c+1 area). Each column crossed whole gets the edge's rise per column
// (divided out, from the edge's end (x1, y1), on the first row that needs
// it), the last the rest.
template <int step>
[[gnu::always_inline]] inline void row_pieces(std::int64_t* __restrict s, std::int64_t sg, std::int64_t x, std::int64_t y, std::int64_t xe, std::int64_t ye,
                       std::int64_t x1, std::int64_t y1, std::int64_t c0, std::int64_t c1, std::int64_t& rise)
{
    auto deposit = [s, sg](std::int64_t c, std::int64_t fx0, std::int64_t fx1, std::int64_t dy) {
        const std::int64_t cover = sg * dy, area = cover * (fx0 + fx1);
        s[c] += 2 * grid_one * cover - area;
        s[c + 1] += area;
    };
    const std::int64_t base0 = c0 << grid_bits;
    if (c1 == c0) {
        deposit(c0, x - base0, xe - base0, ye - y);
        return;
    }
    if (rise < 0)
        rise = (y1 - y) * grid_one / (step * (x1 - x));  // (y1 - y) / (x1 - x) is the edge's slope
    constexpr std::int64_t in = step > 0 ? 0 : grid_one, out = grid_one - in;
    std::int64_t left = ye - y;
    std::int64_t d = std::min(((out - (x - base0)) * step * rise) >> grid_bits, left);
    deposit(c0, x - base0, out, d);
    left -= d;
    for (std::int64_t c = c0 + step; c != c1; c += step) {
        d = std::min(rise, left);
        deposit(c, in, out, d);
        left -= d;
    }
    deposit(c1, in, xe - (c1 << grid_bits), left);
}

// The columns an edge's pieces on a row span, into the row's range.
template <int step>
inline void widen(column_range& cols, std::int64_t c0, std::int64_t c1)
{
    // Heading right the row's columns run from c0 to c1, heading left
    // from c1 to c0.
    cols.lo = std::min(cols.lo, static_cast<int>(step < 0 ? c1 : c0));
    cols.hi = std::max(cols.hi, static_cast<int>(step < 0 ? c0 : c1));
}

// One edge over band rows [edge row, end): its pieces into the band's slots
// (row i of the band at slots + i * stride) and its columns into chain_cols
// (two per band row, this chain's first). Columns and x are taken relative
// to col0 inside (a shift by whole columns: every floor stays the same).
// The direction is a template parameter and the cursor's fields are copied
// to locals: the loop keeps them in registers (stores into the slots cannot
// change them).
template <int step>
void walk_band(edge_cursor& e, std::int64_t* __restrict slots, std::size_t stride, int col0, int top, int end,
               column_range* __restrict chain_cols)
{
    const std::int64_t shift = std::int64_t{col0} << grid_bits;
    std::int64_t x = e.x - shift, y = e.y, col = e.col - col0, row = e.row, next_y = e.next_y, rise = e.rise;
    const std::int64_t x1 = e.x1 - shift, y1 = e.y1, last_row = e.last_row, sg = e.sign;
    exact_stepper xcross = e.xcross;
    xcross.q -= shift;
    std::int64_t* s = slots + static_cast<std::size_t>(row - top) * stride;
    column_range* cols = chain_cols + 2 * (row - top);
    // Rows the edge leaves at their bottom, up to its last row or the band's
    // end, then the last row if it lies in the band. Past the edge's first
    // row those rows are whole: y is the row's top, their height ONE.
    const std::int64_t through = std::min<std::int64_t>(end, last_row);
    auto leave_row = [&](std::int64_t top_y) {
        const std::int64_t xe = xcross.q, c0 = col, c1 = last_column<step>(c0, xe);
        row_pieces<step>(s, sg, x, top_y, xe, next_y, x1, y1, c0, c1, rise);
        col = c1;
        widen<step>(*cols, c0, c1);
        x = xe;
        y = next_y;
        next_y += grid_one;
        xcross.next();
        ++row;
        s += stride;
        cols += 2;
    };
    if (row < through && y != next_y - grid_one)
        leave_row(y);
    while (row < through)
        leave_row(next_y - grid_one);
    if (row == last_row && row < end) {
        const std::int64_t c1 = last_column<step>(col, x1);
        row_pieces<step>(s, sg, x, y, x1, y1, x1, y1, col, c1, rise);
        widen<step>(*cols, col, c1);
        e.done = true;
        return;
    }
    e.x = x + shift;
    e.y = y;
    e.col = col + col0;
    e.row = row;
    e.next_y = next_y;
    e.rise = rise;
    e.xcross = xcross;
    e.xcross.q += shift;
}

}  // namespace

// The pieces of an edge that lies within one or two rows of the first band
// go in at once; other edges get a cursor that next() walks band by band.
void monotone_band::start(std::span<const clipped_edge> edges, int width, int col0, int col1, int row0, int row1)
{
    col0_ = col0;
    stride_ = static_cast<std::size_t>(col1 - col0 + 2);
    band_rows_ = static_cast<int>(std::max<std::size_t>(1, limit_ / stride_));
    top_ = row0;
    rows_ = 0;
    last_row_ = row1;
    const int first_rows = std::min(band_rows_, row1 - row0 + 1);
    const std::size_t slots_needed = stride_ * static_cast<std::size_t>(first_rows);
    if (box_.size() < slots_needed)
        box_.resize(slots_needed, 0);  // grows geometrically: a few times per painter
    if (columns_.size() < static_cast<std::size_t>(2 * first_rows))
        columns_.resize(static_cast<std::size_t>(2 * first_rows));
    cursors_.clear();
    for (const clipped_edge& e : edges) {
        // A vertical edge on the right border covers only what lies right of
        // every pixel (raster.cpp's walk_line skips it too).
        if (e.x0 == e.x1 && (e.x0 >> grid_bits) >= width)
            continue;
        const std::int64_t row = e.y0 >> grid_bits, rows = ((e.y1 - 1) >> grid_bits) - row + 1;
        if (rows > 2 || row + rows > row0 + first_rows) {
            cursors_.emplace_back().start(e);
            continue;
        }
        const int i = static_cast<int>(row - row0), n = static_cast<int>(rows);
        if (e.x1 > e.x0)
            short_edge<1>(e, i, n);
        else if (e.x1 < e.x0)
            short_edge<-1>(e, i, n);
        else
            short_edge<0>(e, i, n);
    }
}

// An edge within band rows i and i + rows - 1 (rows 1 or 2): the walk's rows
// with no cursor (a stroke's round caps are mostly such short edges). Two
// rows meet where the exact floor of the crossing puts them, as the
// cursor's stepper would.
template <int step>
void monotone_band::short_edge(const clipped_edge& e, int i, int rows)
{
    const std::int64_t shift = std::int64_t{col0_} << grid_bits;
    const std::int64_t x0 = e.x0 - shift, x1 = e.x1 - shift, sg = e.sign;
    std::int64_t* s = box_.data() + static_cast<std::size_t>(i) * stride_;
    column_range* cols = columns_.data() + 2 * i + (e.sign > 0 ? 0 : 1);
    std::int64_t rise = -1, x = x0, y = e.y0;
    std::int64_t c0 = step < 0 ? (x0 - 1) >> grid_bits : x0 >> grid_bits;
    if (rows == 2) {
        const std::int64_t yb = (e.y0 | (grid_one - 1)) + 1;  // the next row's top
        const std::int64_t xb = x0 + floor_div((yb - e.y0) * (e.x1 - e.x0), e.y1 - e.y0);
        const std::int64_t c1 = last_column<step>(c0, xb);
        row_pieces<step>(s, sg, x, y, xb, yb, x1, e.y1, c0, c1, rise);
        widen<step>(*cols, c0, c1);
        s += stride_;
        cols += 2;
        x = xb;
        y = yb;
        c0 = c1;
    }
    const std::int64_t c1 = last_column<step>(c0, x1);
    row_pieces<step>(s, sg, x, y, x1, e.y1, x1, e.y1, c0, c1, rise);
    widen<step>(*cols, c0, c1);
}

bool monotone_band::next()
{
    top_ += rows_;
    if (top_ > last_row_)
        return false;
    rows_ = std::min(band_rows_, last_row_ - top_ + 1);
    const int end = top_ + rows_;
    for (edge_cursor& c : cursors_) {
        if (c.done || c.row >= end)
            continue;
        column_range* cols = columns_.data() + (c.sign > 0 ? 0 : 1);
        if (c.inc > 0)
            walk_band<1>(c, box_.data(), stride_, col0_, top_, end, cols);
        else if (c.inc < 0)
            walk_band<-1>(c, box_.data(), stride_, col0_, top_, end, cols);
        else
            walk_band<0>(c, box_.data(), stride_, col0_, top_, end, cols);
    }
    return true;
}

}  // namespace render
