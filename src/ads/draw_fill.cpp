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
#include <cmath>

#include "ads/draw_scene.h"
#include "render/fill.h"

namespace ads {
namespace {

// Row centres are at raw 64 j + 32 (26.6): the rows [first, end) whose centres lie in
// [lo, hi) (raw), clamped to [0, height).
inline std::pair<int, int> rows_between(std::int32_t lo, std::int32_t hi, int height)
{
    auto first_centre_from = [](std::int32_t v) { return static_cast<int>((std::int64_t{v} - 32 + 63) >> 6); };
    return {std::clamp(first_centre_from(lo), 0, height), std::clamp(first_centre_from(hi), 0, height)};
}

// The first column whose centre i + 1/2 is at or right of x, clamped to [0, width]: x lies
// within the 26.6 range (|x| < 2^25), so adding 2^26 makes the truncation a floor.
inline int first_column_from(double x, int width)
{
    constexpr double offset = 67108864.0;
    double v = std::clamp(x - 0.5, -offset / 2, offset / 2);
    auto f = static_cast<std::int64_t>(v + offset) - static_cast<std::int64_t>(offset);  // floor(v)
    return static_cast<int>(std::clamp<std::int64_t>(f + (static_cast<double>(f) < v), 0, width));
}

// Sorts the few crossings of one row (usually two).
void sort_small(double* x, int n)
{
    for (int i = 1; i < n; ++i)
        for (int k = i; k > 0 && x[k] < x[k - 1]; --k) std::swap(x[k], x[k - 1]);
}

}  // namespace

void fill_centres(const render::image_view& t, std::span<const render::point> poly, std::uint32_t rgb, fill_scratch& s)
{
    std::size_t n = poly.size();
    if (n < 3) return;
    std::int32_t lo = poly[0].y.raw, hi = lo;
    for (const render::point& q : poly) lo = std::min(lo, q.y.raw), hi = std::max(hi, q.y.raw);
    auto [r0, r1] = rows_between(lo, hi, t.height);
    if (r0 >= r1) return;
    // Counting sort of the edge crossings by row: the number of edges crossing each row
    // (a difference array over each edge's rows), then their x where they cross it.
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
        double x0 = top.x.to_double(), y0 = top.y.to_double();
        double slope = (bottom.x.to_double() - x0) / (bottom.y.to_double() - y0);
        int* next = s.next.data() - r0;
        for (int j = j0; j < j1; ++j) s.crossings[static_cast<std::size_t>(next[j]++)] = x0 + (j + 0.5 - y0) * slope;
    }
    // Even-odd between the sorted crossings of each row (a tile is a simple polygon).
    for (int j = r0; j < r1; ++j) {
        int from = s.start[static_cast<std::size_t>(j - r0)], to = s.start[static_cast<std::size_t>(j - r0 + 1)];
        double* x = s.crossings.data() + from;
        sort_small(x, to - from);
        std::uint32_t* row = t.row(j);
        for (int k = 0; k + 1 < to - from; k += 2) {
            int i0 = first_column_from(x[k], t.width), i1 = first_column_from(x[k + 1], t.width);
            if (i1 > i0) render::fill_pixels(row + i0, i1 - i0, rgb);
        }
    }
}

}  // namespace ads
