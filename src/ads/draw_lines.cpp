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

    void plot(int x, int y, double weight) const
    {
        if (x < 0 || y < 0 || x >= t.width || y >= t.height) return;
        auto a = static_cast<std::uint32_t>(weight * 255 + 0.5);
        if (a == 0) return;
        std::uint32_t* px = t.row(y) + x;
        *px = a >= 255 ? rgb : mix(*px, rgb, a);
    }
};

// The segment from a to b (pixel coordinates, pixel (i, j) covering [i, i+1) x [j, j+1)):
// at each pixel centre of the major axis in [a, b), the minor coordinate of the line.
void segment(const canvas_ref& c, double ax, double ay, double bx, double by)
{
    bool steep = std::fabs(by - ay) > std::fabs(bx - ax);
    if (steep) std::swap(ax, ay), std::swap(bx, by);
    if (ax > bx) std::swap(ax, bx), std::swap(ay, by);
    const render::image_view& t = c.t;
    double major_end = steep ? t.height : t.width;
    double from = std::fmax(std::ceil(ax - 0.5), 0.0), to = std::fmin(std::ceil(bx - 0.5), major_end);
    if (!(to > from) || to - from > 1e5) return;
    double slope = (by - ay) / (bx - ax);
    for (double i = from; i < to; ++i) {
        double minor = ay + (i + 0.5 - ax) * slope - 0.5;
        double j = std::floor(minor), frac = minor - j;
        int ii = static_cast<int>(i), jj = static_cast<int>(std::fmax(-2.0, std::fmin(j, 1e6)));
        if (steep) {
            c.plot(jj, ii, 1 - frac);
            c.plot(jj + 1, ii, frac);
        } else {
            c.plot(ii, jj, 1 - frac);
            c.plot(ii, jj + 1, frac);
        }
    }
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
