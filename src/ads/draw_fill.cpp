// Opaque polygon fills sampled at pixel centres, for the tiles of the map.
//
// Every tile edge is covered by an anti-aliased hairline drawn after all the fills
// (draw_lines.cpp), so the fill under it needs no coverage of its own: a pixel belongs to the
// polygon when its centre does. That turns a tile into one run of pixels per row, written a
// few pixels per store, where the exact-area rasterizer sums coverage over the tile's whole
// box; the sweep then costs the rows times the edges crossing them, plus the pixels at memory
// speed.
//
// Pixel (i, j) is inside when (i + 1/2, j + 1/2) is, with edges half-open (a row centre on a
// vertex is counted once, a pixel centre on an edge goes to the polygon on its right): two
// polygons sharing an edge (the same two points) cover its pixels exactly once between them.
#include <algorithm>
#include <cstring>

#include "ads/draw_scene.h"

namespace ads {
namespace {

// Row centres are at raw 64 j + 32 (26.6): the rows [first, end) whose centres lie in
// [lo, hi) (raw), clamped to [0, height).
inline std::pair<int, int> rows_between(std::int32_t lo, std::int32_t hi, int height)
{
    auto first_centre_from = [](std::int32_t v) { return static_cast<int>((std::int64_t{v} - 32 + 63) >> 6); };
    return {std::clamp(first_centre_from(lo), 0, height), std::clamp(first_centre_from(hi), 0, height)};
}

// An edge's crossing x (26.6 raw) is stepped from row to row exactly, as a whole raw part and
// a remainder over the edge's height (the classic exact line walk): no rounding at all, so a
// pixel is filled exactly when its centre is inside, and both tiles of a shared edge (walked
// from the same top point) agree on every crossing.
struct exact_x {
    std::int64_t whole, rem;  // x = whole + rem / dy, 0 <= rem < dy

    // The first column whose centre, raw 64 i + 32, is at or right of x.
    int first_column() const { return static_cast<int>((whole - 32 + 64 - (rem == 0)) >> 6); }
};

// floor(a / b) for b > 0.
inline std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a / b - (a % b != 0 && a < 0); }

// Sorts the few crossings of one row (usually two).
void sort_small(int* x, int n)
{
    for (int i = 1; i < n; ++i)
        for (int k = i; k > 0 && x[k] < x[k - 1]; --k) std::swap(x[k], x[k - 1]);
}

}  // namespace

namespace {

// n pixels in 16-byte stores, the last one ending at the run's end (overlapping the one before
// it) in place of a tail loop: one loop exit per run for the branch predictor to miss, not two.
inline void fill_run(std::uint32_t* p, int n, std::uint32_t rgb)
{
    if (n < 4) {
        for (int i = 0; i < n; ++i) p[i] = rgb;
        return;
    }
    const std::uint32_t quad[4] = {rgb, rgb, rgb, rgb};
    for (int i = 0; i + 4 < n; i += 4) std::memcpy(p + i, quad, sizeof quad);
    std::memcpy(p + n - 4, quad, sizeof quad);
}

// The pixels [a, b) of row j, clamped to the target.
inline void span(const render::image_view& t, int j, int a, int b, std::uint32_t rgb)
{
    int i0 = std::clamp(a, 0, t.width), i1 = std::clamp(b, 0, t.width);
    if (i1 > i0) fill_run(t.row(j) + i0, i1 - i0, rgb);
}

// An edge walked downwards from `top`, from row j0 on (its first row, clamped): its crossing at
// the centre of each row, exactly. |raw| <= 2^30 (fixed.h), so every product fits in 62 bits.
struct edge_walk {
    exact_x x{0, 0};
    std::int64_t step_whole = 0, step_rem = 0, dy = 1;

    edge_walk() = default;
    edge_walk(render::point top, render::point bottom, int j0)
    {
        std::int64_t dx = std::int64_t{bottom.x.raw} - top.x.raw;
        dy = std::int64_t{bottom.y.raw} - top.y.raw;
        std::int64_t product = dx * (64 * std::int64_t{j0} + 32 - top.y.raw), whole = floor_div(product, dy);
        x = {top.x.raw + whole, product - whole * dy};
        step_whole = floor_div(64 * dx, dy), step_rem = 64 * dx - step_whole * dy;
    }
    // The crossing's column at this row; then on to the next row.
    int column_then_step()
    {
        int c = x.first_column();
        x.whole += step_whole, x.rem += step_rem;
        std::int64_t carry = x.rem >= dy;  // 0 or 1, without a branch: the carries follow the slope
        x.whole += carry, x.rem -= dy & -carry;
        return c;
    }
};

// Whether every row is crossed by one edge going down and one going up: the edges that cross
// rows, taken cyclically, change direction exactly twice (edges between two rows, such as the
// small zigzags rounding leaves on a nearly level edge, cross none and do not count); and the
// top vertex, from which both sides go down.
bool two_sided(std::span<const render::point> poly, int height, std::size_t& top)
{
    std::size_t n = poly.size();
    int turns = 0, first = 0, last = 0;
    top = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (poly[k].y.raw < poly[top].y.raw) top = k;
        std::int32_t a = poly[k].y.raw, b = poly[k + 1 < n ? k + 1 : 0].y.raw;
        auto [j0, j1] = rows_between(std::min(a, b), std::max(a, b), height);
        if (j0 >= j1) continue;
        int sign = b > a ? 1 : -1;
        if (last == 0) first = sign;
        else turns += sign != last;
        last = sign;
    }
    turns += last != first;
    return turns == 2;
}

// One side of a two-sided outline, from the top vertex down, edge after edge (forward or
// backward through the vertices).
struct side {
    std::span<const render::point> poly;
    std::size_t at;
    bool forward;
    int end = 0;  // the row after the current edge's last
    edge_walk walk;

    // The next edge that crosses a row; its first row is `j` (the sides partition the rows).
    void next_edge(int height)
    {
        std::size_t n = poly.size();
        for (std::size_t tries = 0; tries < n; ++tries) {
            std::size_t to = forward ? (at + 1) % n : (at + n - 1) % n;
            render::point top = poly[at], bottom = poly[to];
            at = to;
            auto [j0, j1] = rows_between(top.y.raw, bottom.y.raw, height);
            if (j0 >= j1) continue;
            walk = edge_walk(top, bottom, j0);
            end = j1;
            return;
        }
        end = height;  // not reached for a two-sided outline
    }
};

void fill_monotone(const render::image_view& t, std::span<const render::point> poly, std::size_t top, int r0, int r1,
                   std::uint32_t rgb)
{
    side a{poly, top, true, r0, {}}, b{poly, top, false, r0, {}};
    for (int j = r0; j < r1; ++j) {
        if (j == a.end) a.next_edge(t.height);
        if (j == b.end) b.next_edge(t.height);
        int xa = a.walk.column_then_step(), xb = b.walk.column_then_step();
        span(t, j, std::min(xa, xb), std::max(xa, xb), rgb);
    }
}

// Any outline: the crossings of each row by a counting sort, filled between pairs.
void fill_sorted(const render::image_view& t, std::span<const render::point> poly, int r0, int r1, std::uint32_t rgb,
                 fill_scratch& s)
{
    std::size_t n = poly.size();
    // The number of edges crossing each row (a difference array over each edge's rows), then
    // their x where they cross it.
    std::size_t rows = static_cast<std::size_t>(r1 - r0);
    s.start.assign(rows + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
        std::int32_t ay = poly[k].y.raw, by = poly[(k + 1) % n].y.raw;
        auto [j0, j1] = rows_between(std::min(ay, by), std::max(ay, by), t.height);
        if (j0 >= j1) continue;
        ++s.start[static_cast<std::size_t>(j0 - r0)];
        --s.start[static_cast<std::size_t>(j1 - r0)];
    }
    int running = 0, total = 0;
    for (std::size_t j = 0; j <= rows; ++j) {
        running += s.start[j];
        s.start[j] = total;
        total += running;
    }
    s.crossings.resize(static_cast<std::size_t>(total));
    s.next.assign(s.start.begin(), s.start.end());
    for (std::size_t k = 0; k < n; ++k) {
        render::point top = poly[k], bottom = poly[(k + 1) % n];
        if (top.y.raw > bottom.y.raw) std::swap(top, bottom);  // walked downwards, as its neighbour does
        auto [j0, j1] = rows_between(top.y.raw, bottom.y.raw, t.height);
        if (j0 >= j1) continue;
        edge_walk walk(top, bottom, j0);
        int* next = s.next.data() - r0;
        for (int j = j0; j < j1; ++j) s.crossings[static_cast<std::size_t>(next[j]++)] = walk.column_then_step();
    }
    // Even-odd between the sorted crossings of each row.
    for (int j = r0; j < r1; ++j) {
        int from = s.start[static_cast<std::size_t>(j - r0)], to = s.start[static_cast<std::size_t>(j - r0 + 1)];
        int* x = s.crossings.data() + from;
        sort_small(x, to - from);
        for (int k = 0; k + 1 < to - from; k += 2) span(t, j, x[k], x[k + 1], rgb);
    }
}

}  // namespace

void fill_centres(const render::image_view& t, std::span<const render::point> poly, std::uint32_t rgb, fill_scratch& s)
{
    if (poly.size() < 3) return;
    std::int32_t lo = poly[0].y.raw, hi = lo;
    for (const render::point& q : poly) lo = std::min(lo, q.y.raw), hi = std::max(hi, q.y.raw);
    auto [r0, r1] = rows_between(lo, hi, t.height);
    if (r0 >= r1) return;
    std::size_t top = 0;
    if (two_sided(poly, t.height, top)) fill_monotone(t, poly, top, r0, r1, rgb);
    else fill_sorted(t, poly, r0, r1, rgb, s);
}

}  // namespace ads
