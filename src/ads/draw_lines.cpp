// Anti-aliased hairlines for the tile outlines: one pixel wide, drawn column by column (or row
// by row for steep segments), each step shared between the two pixels the line's centre falls
// between, in proportion to how near it is to each (the classic two-pixel scheme).
//
// An outline as a second, inset fill costs a whole extra polygon sweep per tile; a hairline
// costs two blended pixels per pixel of length.
#include <algorithm>
#include <cmath>

#include "ads/draw_scene.h"

namespace ads {
namespace {

// dst * (255 - a) + src * a, over 255, for red and blue in one word and green in another
// ((x + 128) * 257 >> 16 is x / 255 rounded, for x up to 255 * 255).
inline std::uint32_t mix(std::uint32_t dst, std::uint32_t src, std::uint32_t a)
{
    std::uint32_t na = 255 - a;
    std::uint32_t rb = (dst & 0xFF00FF) * na + (src & 0xFF00FF) * a + 0x800080;
    std::uint32_t g = (dst & 0x00FF00) * na + (src & 0x00FF00) * a + 0x008000;
    rb = ((rb + ((rb >> 8) & 0xFF00FF)) >> 8) & 0xFF00FF;
    g = ((g + ((g >> 8) & 0x00FF00)) >> 8) & 0x00FF00;
    return rb | g;
}

struct canvas_ref {
    const render::image_view& t;
    std::uint32_t rgb;

    // a in 0..255 (255: opaque); mix is exact at 0 and 255.
    void plot(int x, int y, std::uint32_t a) const
    {
        if (static_cast<unsigned>(x) >= static_cast<unsigned>(t.width) ||
            static_cast<unsigned>(y) >= static_cast<unsigned>(t.height))
            return;
        std::uint32_t* px = t.row(y) + x;
        *px = mix(*px, rgb, a);
    }
    void plot_inside(int x, int y, std::uint32_t a) const
    {
        std::uint32_t* px = t.row(y) + x;
        *px = mix(*px, rgb, a);
    }
};

// floor and ceil of a finite coordinate far inside the int64 range, without a library call.
inline std::int64_t floor_int(double v)
{
    auto t = static_cast<std::int64_t>(v);
    return t - (static_cast<double>(t) > v);
}
inline double ceil_of(double v) { return static_cast<double>(-floor_int(-v)); }

// The steps i in [from, end) of one segment, m the minor coordinate in 16.16: each splits
// 255 between the pixel rows (or columns) m >> 16 and the next.
template <bool steep, bool checked>
void steps(const canvas_ref& c, int from, int end, std::int64_t m, std::int64_t dm)
{
    for (int i = from; i < end; ++i, m += dm) {
        int j = static_cast<int>(m >> 16);
        auto below = static_cast<std::uint32_t>((m & 0xFFFF) * 255 >> 16);
        int x0 = steep ? j : i, y0 = steep ? i : j, x1 = steep ? j + 1 : i, y1 = steep ? i : j + 1;
        if (checked) {
            c.plot(x0, y0, 255 - below);
            c.plot(x1, y1, below);
        } else {
            c.plot_inside(x0, y0, 255 - below);
            c.plot_inside(x1, y1, below);
        }
    }
}

// The segment from a to b (pixel coordinates, pixel (i, j) covering [i, i+1) x [j, j+1)): at
// each pixel centre i + 1/2 of the major axis in [a, b), the line's minor coordinate m - 1/2
// (kept in 16.16 fixed point, stepping by the slope) splits 255 between rows floor and
// floor + 1. Segments that stay inside the target skip the per-pixel clipping.
void segment(const canvas_ref& c, double ax, double ay, double bx, double by)
{
    bool steep = std::fabs(by - ay) > std::fabs(bx - ax);
    if (steep) std::swap(ax, ay), std::swap(bx, by);
    if (ax > bx) std::swap(ax, bx), std::swap(ay, by);
    double major_end = steep ? c.t.height : c.t.width, minor_end = steep ? c.t.width : c.t.height;
    double from = std::fmax(ceil_of(ax - 0.5), 0.0), to = std::fmin(ceil_of(bx - 0.5), major_end);
    if (!(to > from)) return;
    double slope = (by - ay) / (bx - ax);
    double first = ay + (from + 0.5 - ax) * slope - 0.5;
    double last = first + (to - 1 - from) * slope;
    if (!(std::fabs(first) < 4 * minor_end + 1e4) || !(std::fabs(last) < 4 * minor_end + 1e4)) return;  // far off
    constexpr double one = 65536;
    std::int64_t m = floor_int(first * one);
    auto dm = static_cast<std::int64_t>(slope * one + (slope < 0 ? -0.5 : 0.5));
    int i0 = static_cast<int>(from), i1 = static_cast<int>(to);
    bool inside = std::fmin(first, last) >= 1 && std::fmax(first, last) + 2 < minor_end;
    if (steep) inside ? steps<true, false>(c, i0, i1, m, dm) : steps<true, true>(c, i0, i1, m, dm);
    else inside ? steps<false, false>(c, i0, i1, m, dm) : steps<false, true>(c, i0, i1, m, dm);
}

}  // namespace

void hairline_loop(render::painter& p, std::span<const render::point> poly, std::uint32_t rgb)
{
    canvas_ref c{p.target(), rgb & 0xFFFFFF};
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const render::point &a = poly[i], &b = poly[(i + 1) % poly.size()];
        segment(c, a.x.to_double(), a.y.to_double(), b.x.to_double(), b.y.to_double());
    }
}

}  // namespace ads
