// The row-by-row walk of y-monotone paths (see convex.h): the edge walk of
// raster.cpp cut into rows, and the two chains it is run on.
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
    if (row != last_row)
        xcross.start((next_y - e.y0) * dx, grid_one * dx, dy);
    xcross.q += e.x0;
}

namespace {

// The body of edge_cursor::walk_row, inlined into the chain walk. The slots
// are restrict: stores into them cannot change the cursor, whose fields so
// stay in registers.
inline bool walk_cursor_row(edge_cursor& e, std::int64_t* __restrict slots, column_range& cols)
{
    std::int64_t &x = e.x, &y = e.y, &col = e.col, &row = e.row, &next_y = e.next_y, &rise = e.rise;
    const std::int64_t x1 = e.x1, y1 = e.y1, last_row = e.last_row;
    const int inc = e.inc, sign = e.sign;
    exact_stepper& xcross = e.xcross;
    const std::int64_t sg = sign, step = inc, x0 = x, y0 = y;
    auto deposit = [slots, sg](std::int64_t c, std::int64_t fx0, std::int64_t fx1, std::int64_t dy) {
        const std::int64_t cover = sg * dy, area = cover * (fx0 + fx1);
        slots[c] += 2 * grid_one * cover - area;
        slots[c + 1] += area;
    };
    const bool last = row == last_row;
    const std::int64_t xe = last ? x1 : xcross.q, ye = last ? y1 : next_y;
    const std::int64_t c0 = col;
    const std::int64_t c1 = step > 0 ? std::max(c0, (xe - 1) >> grid_bits) : step < 0 ? std::min(c0, xe >> grid_bits) : c0;
    const std::int64_t base0 = c0 << grid_bits;
    if (c1 == c0) {
        deposit(c0, x0 - base0, xe - base0, ye - y0);
    } else {
        // Entering side and leaving side of a whole column crossed.
        if (rise < 0)
            rise = (y1 - y0) * grid_one / (step * (x1 - x0));  // (y1 - y) / (x1 - x) is the edge's slope
        const std::int64_t in = step > 0 ? 0 : grid_one, out = grid_one - in, per_column = rise;
        std::int64_t left = ye - y0;
        std::int64_t d = std::min(((out - (x0 - base0)) * step * per_column) >> grid_bits, left);
        deposit(c0, x0 - base0, out, d);
        left -= d;
        for (std::int64_t c = c0 + step; c != c1; c += step) {
            d = std::min(per_column, left);
            deposit(c, in, out, d);
            left -= d;
        }
        deposit(c1, in, xe - (c1 << grid_bits), left);
    }
    col = c1;
    cols.lo = std::min(cols.lo, static_cast<int>(std::min(c0, c1)));
    cols.hi = std::max(cols.hi, static_cast<int>(std::max(c0, c1)));
    if (last)
        return true;
    x = xe;
    y = ye;
    ++row;
    next_y += grid_one;
    xcross.next();
    return false;
}

}  // namespace

bool edge_cursor::walk_row(std::int64_t* slots, column_range& cols) { return walk_cursor_row(*this, slots, cols); }

void convex_chains::start(std::span<const clipped_edge> edges, int width)
{
    for (chain& c : chains_) {
        c.edges.clear();
        c.next = 0;
        c.active = false;
    }
    for (const clipped_edge& e : edges) {
        // A vertical edge on the right border covers only what lies right of
        // every pixel (raster.cpp's walk_line skips it too).
        if (e.x0 == e.x1 && (e.x0 >> grid_bits) >= width)
            continue;
        chains_[e.sign > 0 ? 0 : 1].edges.push_back(e);
    }
    for (chain& c : chains_) {
        // Few edges, mostly in order already (a contour's run, rotated).
        for (std::size_t i = 1; i < c.edges.size(); ++i)
            for (std::size_t j = i; j > 0 && c.edges[j - 1].y0 > c.edges[j].y0; --j)
                std::swap(c.edges[j - 1], c.edges[j]);
    }
}

void convex_chains::walk_chain_row(chain& c, int y, std::int64_t* slots, column_range& cols)
{
    for (;;) {
        if (!c.active) {
            if (c.next == c.edges.size() || (c.edges[c.next].y0 >> grid_bits) > y)
                return;
            c.at.start(c.edges[c.next++]);
            c.active = true;
        }
        if (!walk_cursor_row(c.at, slots, cols))
            return;
        c.active = false;  // ended on this row: the next edge may start on it
    }
}

void convex_chains::walk_row(int y, std::int64_t* slots, column_range& a, column_range& b)
{
    walk_chain_row(chains_[0], y, slots, a);
    walk_chain_row(chains_[1], y, slots, b);
}

}  // namespace render
