// Rasterizer: clipping in 26.6 with 64-bit products, edge walking in 16.16,
// and the sorted per-row cell lists the sweep reads (see raster.h).
#include "render/raster.h"

#include <algorithm>

namespace render {

namespace {

constexpr int grid_bits = 16;                      // internal 16.16 grid
constexpr std::int64_t grid_one = std::int64_t{1} << grid_bits;
constexpr int up_shift = grid_bits - fixed::frac_bits;  // 26.6 -> 16.16

// Floor division for a positive denominator.
inline std::int64_t floor_div(std::int64_t num, std::int64_t den)
{
    std::int64_t q = num / den;
    if ((num % den) < 0)
        --q;
    return q;
}

// u0 + (u1 - u0) * (t - t0) / (t1 - t0), the coordinates in 26.6 and the
// result in 16.16: the 26.6 product is below 2^62 (fixed.h's overflow rule)
// and the remainder is refined separately so no product exceeds 2^42.
std::int64_t lerp_to_grid(std::int64_t u0, std::int64_t u1, std::int64_t t0, std::int64_t t1, std::int64_t t)
{
    std::int64_t num = (u1 - u0) * (t - t0);
    std::int64_t den = t1 - t0;
    if (den < 0) {
        num = -num;
        den = -den;
    }
    const std::int64_t q = floor_div(num, den);
    const std::int64_t r = num - q * den;
    return ((u0 + q) << up_shift) + ((r << up_shift) / den);
}

}  // namespace

void rasterizer::reset(int width, int height)
{
    if (static_cast<int>(heads_.size()) != height) {
        heads_.assign(static_cast<std::size_t>(height), -1);
        hints_.assign(static_cast<std::size_t>(height), -1);
    } else {
        for (int y = min_row_; y <= max_row_; ++y) {
            heads_[static_cast<std::size_t>(y)] = -1;
            hints_[static_cast<std::size_t>(y)] = -1;
        }
    }
    width_ = width;
    height_ = height;
    min_row_ = height;
    max_row_ = -1;
    cells_.clear();
}

void rasterizer::add_contour(std::span<const point> contour)
{
    const std::size_t n = contour.size();
    if (n < 2)
        return;
    for (std::size_t i = 0; i < n; ++i)
        add_edge(contour[i], contour[i + 1 == n ? 0 : i + 1]);
}

// Cuts the edge to the rows of the canvas and splits it where it crosses the
// left and right borders; the pieces outside are then flattened onto those
// borders by clamping x.
void rasterizer::add_edge(point a, point b)
{
    std::int64_t x0 = a.x.raw, y0 = a.y.raw, x1 = b.x.raw, y1 = b.y.raw;
    if (y0 == y1)
        return;
    int sign = 1;
    if (y0 > y1) {
        std::swap(x0, x1);
        std::swap(y0, y1);
        sign = -1;
    }
    const std::int64_t bottom = std::int64_t{height_} << fixed::frac_bits;
    const std::int64_t right = std::int64_t{width_} << fixed::frac_bits;
    if (y1 <= 0 || y0 >= bottom)
        return;

    struct vertex {
        std::int64_t x, y;
    };
    vertex pts[4];
    int count = 0;
    const std::int64_t ya = std::max<std::int64_t>(y0, 0), yb = std::min(y1, bottom);
    pts[count++] = {ya == y0 ? x0 << up_shift : lerp_to_grid(x0, x1, y0, y1, ya), ya << up_shift};
    for (std::int64_t border : {std::int64_t{0}, right}) {
        if ((x0 - border) * (x1 - border) >= 0)
            continue;  // the edge does not cross this border
        const std::int64_t yc = lerp_to_grid(y0, y1, x0, x1, border);
        if (yc > (ya << up_shift) && yc < (yb << up_shift))
            pts[count++] = {border << up_shift, yc};
    }
    pts[count++] = {yb == y1 ? x1 << up_shift : lerp_to_grid(x0, x1, y0, y1, yb), yb << up_shift};
    if (count == 4 && pts[1].y > pts[2].y)
        std::swap(pts[1], pts[2]);
    const std::int64_t max_x = right << up_shift;
    for (int i = 0; i + 1 < count; ++i) {
        add_clipped(std::clamp<std::int64_t>(pts[i].x, 0, max_x), pts[i].y, std::clamp<std::int64_t>(pts[i + 1].x, 0, max_x),
                    pts[i + 1].y, sign);
    }
}

void rasterizer::add_clipped(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, int sign)
{
    if (y0 < y1)
        walk_line(x0, y0, x1, y1, sign);
}

// Splits a top-to-bottom edge (16.16, inside the canvas) at row boundaries.
// x at each boundary is the floor of the exact value, computed from the
// edge's ends only, so both polygons sharing the edge get the same points.
void rasterizer::walk_line(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, int sign)
{
    const int first = static_cast<int>(y0 >> grid_bits);
    const int last = static_cast<int>((y1 - 1) >> grid_bits);
    const std::int64_t dx = x1 - x0, dy = y1 - y0;
    std::int64_t xa = x0, ya = y0;
    for (int row = first; row <= last; ++row) {
        const std::int64_t base = std::int64_t{row} << grid_bits;
        std::int64_t yb, xb;
        if (row == last) {
            yb = y1;
            xb = x1;
        } else {
            yb = base + grid_one;
            xb = dx == 0 ? x0 : x0 + floor_div(dx * (yb - y0), dy);
        }
        walk_row(row, xa, ya - base, xb, yb - base, sign);
        xa = xb;
        ya = yb;
    }
}

// One row's piece of an edge, rows-relative y in [0, ONE]: split at pixel
// column boundaries and deposited into cells.
void rasterizer::walk_row(int row, std::int64_t xa, std::int64_t ya, std::int64_t xb, std::int64_t yb, int sign)
{
    if (ya == yb)
        return;
    auto deposit = [&](std::int64_t col, std::int64_t fx0, std::int64_t fx1, std::int64_t dy) {
        if (col < width_)
            add_cell(row, static_cast<std::int32_t>(col), sign * dy, sign * dy * (fx0 + fx1));
    };
    if (xa == xb) {
        const std::int64_t col = xa >> grid_bits;
        const std::int64_t fx = xa - (col << grid_bits);
        deposit(col, fx, fx, yb - ya);
        return;
    }
    const std::int64_t dx = xb - xa, dy = yb - ya;
    std::int64_t x = xa, y = ya;
    if (dx > 0) {
        const std::int64_t c0 = xa >> grid_bits, c1 = (xb - 1) >> grid_bits;
        for (std::int64_t col = c0; col <= c1; ++col) {
            const std::int64_t left = col << grid_bits;
            const std::int64_t xn = col == c1 ? xb : left + grid_one;
            const std::int64_t yn = col == c1 ? yb : ya + floor_div(dy * (xn - xa), dx);
            deposit(col, x - left, xn - left, yn - y);
            x = xn;
            y = yn;
        }
    } else {
        const std::int64_t c0 = (xa - 1) >> grid_bits, c1 = xb >> grid_bits;
        for (std::int64_t col = c0; col >= c1; --col) {
            const std::int64_t left = col << grid_bits;
            const std::int64_t xn = col == c1 ? xb : left;
            const std::int64_t yn = col == c1 ? yb : ya + floor_div(dy * (xa - xn), -dx);
            deposit(col, x - left, xn - left, yn - y);
            x = xn;
            y = yn;
        }
    }
}

// Inserts into the row's list, kept sorted by x. Edges move monotonically
// in x within a row, so the search starts at the row's last touched cell.
void rasterizer::add_cell(int row, std::int32_t x, std::int64_t cover, std::int64_t area)
{
    if (cover == 0 && area == 0)
        return;
    const auto r = static_cast<std::size_t>(row);
    std::int32_t prev = -1, cur = heads_[r];
    const std::int32_t hint = hints_[r];
    if (hint >= 0 && cells_[static_cast<std::size_t>(hint)].x <= x) {
        prev = hint;
        cur = hint;
        if (cells_[static_cast<std::size_t>(hint)].x < x)
            cur = cells_[static_cast<std::size_t>(hint)].next;
        else
            prev = -2;  // found: the hint itself
    }
    if (prev != -2) {
        while (cur >= 0 && cells_[static_cast<std::size_t>(cur)].x < x) {
            prev = cur;
            cur = cells_[static_cast<std::size_t>(cur)].next;
        }
    }
    if (cur >= 0 && cells_[static_cast<std::size_t>(cur)].x == x) {
        cells_[static_cast<std::size_t>(cur)].cover += cover;
        cells_[static_cast<std::size_t>(cur)].area += area;
        hints_[r] = cur;
        return;
    }
    const auto index = static_cast<std::int32_t>(cells_.size());
    cells_.push_back({x, cur, cover, area});
    if (prev < 0)
        heads_[r] = index;
    else
        cells_[static_cast<std::size_t>(prev)].next = index;
    hints_[r] = index;
    min_row_ = std::min(min_row_, row);
    max_row_ = std::max(max_row_, row);
}

}  // namespace render
