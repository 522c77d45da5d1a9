// Rasterizer: clipping in 26.6 with 64-bit products, edge walking in 16.16,
// and the two accumulations the sweep reads (see raster.h): a dense buffer
// over the path's box (no sorting), or sorted per-row cells for huge boxes.
#include "render/raster.h"

#include <algorithm>

namespace render {

namespace {

constexpr int grid_bits = 16;                      // internal 16.16 grid
constexpr std::int64_t grid_one = std::int64_t{1} << grid_bits;
constexpr int up_shift = grid_bits - fixed::frac_bits;  // 26.6 -> 16.16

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
    width_ = width;
    height_ = height;
    edges_.clear();
    inputs_ = 0;
    monotone_ = false;
}

// A contour inside the canvas (the usual case) needs no clipping: one pass
// over its points gives their box, which says whether they all lie inside
// and is the path's box (the points of a closed contour span what its
// edges span), and its edges go straight in; anything else goes through
// add_edge's clipping.
void rasterizer::add_contour(std::span<const point> contour)
{
    const std::size_t n = contour.size();
    monotone_ = inputs_++ == 0 && is_y_monotone(contour);
    if (n < 2)
        return;
    std::int32_t x_lo = contour[0].x.raw, x_hi = x_lo, y_lo = contour[0].y.raw, y_hi = y_lo;
    for (const point& p : contour) {
        x_lo = std::min(x_lo, p.x.raw);
        x_hi = std::max(x_hi, p.x.raw);
        y_lo = std::min(y_lo, p.y.raw);
        y_hi = std::max(y_hi, p.y.raw);
    }
    if (x_lo < 0 || y_lo < 0 || x_hi > width_ << fixed::frac_bits || y_hi > height_ << fixed::frac_bits) {
        for (std::size_t i = 0; i < n; ++i)
            cut_edge(contour[i], contour[i + 1 == n ? 0 : i + 1]);
        return;
    }
    const bool first = edges_.empty();
    for (std::size_t i = 0; i < n; ++i) {
        const point a = contour[i], b = contour[i + 1 == n ? 0 : i + 1];
        if (a.y.raw == b.y.raw)
            continue;
        const bool down = a.y.raw < b.y.raw;
        const point top = down ? a : b, end = down ? b : a;
        edges_.push_back({std::int64_t{top.x.raw} << up_shift, std::int64_t{top.y.raw} << up_shift,
                          std::int64_t{end.x.raw} << up_shift, std::int64_t{end.y.raw} << up_shift, down ? 1 : -1});
    }
    const std::int64_t bx0 = std::int64_t{x_lo} << up_shift, bx1 = std::int64_t{x_hi} << up_shift;
    const std::int64_t by0 = std::int64_t{y_lo} << up_shift, by1 = std::int64_t{y_hi} << up_shift;
    min_x_ = first ? bx0 : std::min(min_x_, bx0);
    max_x_ = first ? bx1 : std::max(max_x_, bx1);
    min_y_ = first ? by0 : std::min(min_y_, by0);
    max_y_ = first ? by1 : std::max(max_y_, by1);
}

void rasterizer::add_edge(point a, point b)
{
    ++inputs_;
    monotone_ = false;
    cut_edge(a, b);
}

// Cuts the edge to the rows of the canvas and splits it where it crosses the
// left and right borders; the pieces outside are then flattened onto those
// borders by clamping x.
void rasterizer::cut_edge(point a, point b)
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
    if (y0 >= 0 && y1 <= bottom && std::min(x0, x1) >= 0 && std::max(x0, x1) <= right) {
        add_clipped(x0 << up_shift, y0 << up_shift, x1 << up_shift, y1 << up_shift, sign);  // inside: nothing to cut
        return;
    }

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
    if (y0 >= y1)
        return;
    if (edges_.empty()) {
        min_x_ = max_x_ = x0;
        min_y_ = y0;
        max_y_ = y1;
    }
    min_x_ = std::min({min_x_, x0, x1});
    max_x_ = std::max({max_x_, x0, x1});
    min_y_ = std::min(min_y_, y0);
    max_y_ = std::max(max_y_, y1);
    edges_.push_back({x0, y0, x1, y1, sign});
}


// Walks a top-to-bottom edge (16.16, inside the canvas) through the pixel
// cells it crosses, in order, one row at a time. The crossings with row
// boundaries (x at each y = k*ONE) and with column boundaries (y at each
// x = k*ONE) are the floors of the exact values, stepped from the edge's ends
// by two steppers, so two polygons sharing the edge deposit bit-identical
// pieces. The target (a copy, so its fields stay in registers) is told the
// first row, then per row the pieces (deposit), the row's column range, and
// the step to the next row.
namespace {

enum class heading { right, left, down };

template <heading dir, class Target>
void walk_edge(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, Target target)
{
    constexpr std::int64_t col_inc = dir == heading::right ? 1 : -1;
    constexpr std::int64_t col_step = col_inc * grid_one;
    const std::int64_t dx = x1 - x0, dy = y1 - y0;
    std::int64_t row = y0 >> grid_bits;
    const std::int64_t last_row = (y1 - 1) >> grid_bits;
    std::int64_t col, last_col, boundary = 0;  // the next column boundary crossed
    exact_stepper ycross, xcross;                    // their q include y0 and x0
    // (A stepper is started only when its crossings exist: the divisions
    // are the costly part of short edges.)
    if constexpr (dir == heading::right) {
        col = x0 >> grid_bits;
        last_col = (x1 - 1) >> grid_bits;
        boundary = (col + 1) << grid_bits;
        if (col != last_col)
            ycross.start((boundary - x0) * dy, grid_one * dy, dx);
    } else if constexpr (dir == heading::left) {
        col = (x0 - 1) >> grid_bits;
        last_col = x1 >> grid_bits;
        boundary = col << grid_bits;
        if (col != last_col)
            ycross.start((x0 - boundary) * dy, grid_one * dy, -dx);
    } else {
        col = last_col = x0 >> grid_bits;
    }
    ycross.q += y0;
    std::int64_t next_y = (row + 1) << grid_bits;
    if (row != last_row)
        xcross.start((next_y - y0) * dx, grid_one * dx, dy);
    xcross.q += x0;
    std::int64_t x = x0, y = y0;
    target.first_row(static_cast<int>(row));
    for (;;) {
        const bool last = row == last_row;
        const std::int64_t row_end_x = last ? x1 : xcross.q, row_end_y = last ? y1 : next_y;
        const std::int64_t row_first_col = col;
        std::int64_t base_x = col << grid_bits;
        if constexpr (dir != heading::down) {
            while (col != last_col) {
                const std::int64_t yc = std::min(std::max(ycross.q, y), row_end_y);
                if (yc >= row_end_y && !last)
                    break;  // the next column boundary is crossed on a later row
                target.deposit(col, x - base_x, boundary - base_x, yc - y);
                x = boundary;
                y = yc;
                col += col_inc;
                base_x += col_step;
                boundary += col_step;
                ycross.next();
            }
        }
        target.deposit(col, x - base_x, row_end_x - base_x, row_end_y - y);
        if constexpr (dir == heading::right)
            target.columns(row_first_col, col);
        else
            target.columns(col, row_first_col);
        if (last)
            return;
        x = row_end_x;
        y = row_end_y;
        ++row;
        next_y += grid_one;
        xcross.next();
        target.next_row();
    }
}

}  // namespace

template <class Target>
void rasterizer::walk_line(const edge& e, Target& target)
{
    target.sign = e.sign;
    if (e.x1 > e.x0) {
        walk_edge<heading::right>(e.x0, e.y0, e.x1, e.y1, target);
    } else if (e.x1 < e.x0) {
        walk_edge<heading::left>(e.x0, e.y0, e.x1, e.y1, target);
    } else if ((e.x0 >> grid_bits) < target.width) {
        // (A vertical edge on the right border covers only what lies right
        // of every pixel: nothing to deposit.)
        walk_edge<heading::down>(e.x0, e.y0, e.x1, e.y1, target);
    }
}

// Consecutive pieces in one pixel (an edge leaving the pixel it entered, two
// edges meeting at a vertex) merge into the last cell.
struct rasterizer::cell_list {
    std::vector<cell>* cells;
    int width;
    int sign = 1;
    int row = 0;

    void first_row(int r) { row = r; }
    void next_row() { ++row; }
    void columns(std::int64_t, std::int64_t) {}
    void deposit(std::int64_t col, std::int64_t fx0, std::int64_t fx1, std::int64_t dy)
    {
        if (dy == 0 || col >= width)
            return;
        const std::int64_t cover = sign * dy, area = cover * (fx0 + fx1);
        if (!cells->empty() && cells->back().x == col && cells->back().row == row) {
            cells->back().cover += cover;
            cells->back().area += area;
            return;
        }
        cells->push_back({static_cast<std::int32_t>(col), row, cover, area});
    }
};

// The dense buffer's deposit: two additions; the row's touched range is
// widened once per row. Pieces of zero height add zero and are not tested
// for (they may widen a range by a slot of zeros, which the sweeps skip).
struct rasterizer::dense_grid {
    std::int64_t* slots;  // of the box's first row
    std::int32_t* first;
    std::int32_t* last;
    std::ptrdiff_t stride;
    int col0, row0, width;
    int sign = 1;
    std::ptrdiff_t at = 0;  // slots[at + col] is the current row's slot of col

    void first_row(int r)
    {
        at = (r - row0) * stride - col0;
        first += r - row0;
        last += r - row0;
    }
    void next_row()
    {
        at += stride;
        ++first;
        ++last;
    }
    void deposit(std::int64_t col, std::int64_t fx0, std::int64_t fx1, std::int64_t dy)
    {
        const std::int64_t cover = sign * dy, area = cover * (fx0 + fx1);
        slots[at + col] += 2 * grid_one * cover - area;
        slots[at + col + 1] += area;
    }
    void columns(std::int64_t from, std::int64_t to)
    {
        *first = std::min(*first, static_cast<std::int32_t>(from - col0));
        *last = std::max(*last, static_cast<std::int32_t>(to - col0 + 1));
    }
};

bool rasterizer::build_dense()
{
    const int col0 = static_cast<int>(min_x_ >> grid_bits);
    const int col1 = static_cast<int>(std::min<std::int64_t>(max_x_ >> grid_bits, width_ - 1));
    min_row_ = static_cast<int>(min_y_ >> grid_bits);
    max_row_ = static_cast<int>((max_y_ - 1) >> grid_bits);
    if (col1 < col0)
        return false;
    const auto stride = static_cast<std::size_t>(col1 - col0 + 2);
    const auto rows = static_cast<std::size_t>(max_row_ - min_row_ + 1);
    if (stride * rows > dense_limit_)
        return false;
    // New slots zero, old ones left zero by the sweep. The first growth takes
    // 1 MiB at once (a huge page where the platform provides them, see
    // memory.h) instead of a chain of reallocations through fresh pages as
    // the first frame's shapes get larger.
    constexpr std::size_t first_slots = (std::size_t{1} << 20) / sizeof(std::int64_t);
    if (dense_.size() < stride * rows)
        dense_.resize(std::max(stride * rows, std::min(first_slots, dense_limit_)), 0);
    if (row_first_.size() < rows) {
        row_first_.resize(rows, INT32_MAX);
        row_last_.resize(rows, -1);
    }
    dense_col_ = col0;
    dense_stride_ = static_cast<int>(stride);
    dense_grid grid{dense_.data(), row_first_.data(), row_last_.data(), static_cast<std::ptrdiff_t>(stride), col0, min_row_, width_};
    for (const edge& e : edges_)
        walk_line(e, grid);
    return true;
}

// Counting sort by row, then each row by x: rows hold few cells (insertion
// sort) except under long shallow edges (std::sort).
void rasterizer::build_sorted_cells()
{
    cells_.clear();
    cell_list list{&cells_, width_};
    for (const edge& e : edges_)
        walk_line(e, list);
    min_row_ = height_;
    max_row_ = -1;
    for (const cell& c : cells_) {
        min_row_ = std::min(min_row_, c.row);
        max_row_ = std::max(max_row_, c.row);
    }
    if (cells_.empty())
        return;
    const std::size_t rows = static_cast<std::size_t>(max_row_ - min_row_ + 1);
    row_start_.assign(rows + 1, 0);
    for (const cell& c : cells_)
        ++row_start_[static_cast<std::size_t>(c.row - min_row_ + 1)];
    for (std::size_t r = 1; r <= rows; ++r)
        row_start_[r] += row_start_[r - 1];
    sorted_.resize(cells_.size());
    std::vector<std::int32_t>& fill = scatter_;
    fill.assign(row_start_.begin(), row_start_.end() - 1);
    for (const cell& c : cells_)
        sorted_[static_cast<std::size_t>(fill[static_cast<std::size_t>(c.row - min_row_)]++)] = c;
    for (std::size_t r = 0; r < rows; ++r) {
        cell* first = sorted_.data() + row_start_[r];
        cell* last = sorted_.data() + row_start_[r + 1];
        if (last - first > 24) {
            std::sort(first, last, [](const cell& a, const cell& b) { return a.x < b.x; });
            continue;
        }
        for (cell* i = first + 1; i < last; ++i) {
            const cell v = *i;
            cell* j = i;
            for (; j > first && (j - 1)->x > v.x; --j)
                *j = *(j - 1);
            *j = v;
        }
    }
}

}  // namespace render
