// Ellipses as pixel runs.
#include "ds/spans.h"

#include <algorithm>
#include <cmath>

#include "render/fill.h"

namespace ds {

namespace {

// The source colour premultiplied by the weight w (out of 256) and the weight left for the
// destination: red and blue blended together in one word, green apart.
struct blend {
    std::uint32_t rb, g, v;
    [[gnu::always_inline]] std::uint32_t over(std::uint32_t d) const
    {
        return ((rb + (d & 0xFF00FFu) * v) >> 8 & 0xFF00FFu) | ((g + (d & 0xFF00u) * v) >> 8 & 0xFF00u);
    }
};
[[gnu::always_inline]] inline blend blend_of(std::uint32_t rgb, std::uint32_t a)
{
    std::uint32_t w = a + (a >> 7);
    return {(rgb & 0xFF00FFu) * w, (rgb & 0xFF00u) * w, 256 - w};
}

// One pixel with `cover` of it inside (0..1), blended straight into the target.
[[gnu::always_inline]] inline void edge_pixel(std::uint32_t* px, double cover, render::colour c)
{
    auto a = static_cast<std::uint32_t>(cover * c.alpha + 0.5);
    if (a == 0) return;
    *px = a >= 255 ? c.rgb : blend_of(c.rgb, a).over(*px);
}

// The row y covered over [x0, x1): full pixels as one run (opaque ones stored four at a
// time), the partial ends by their coverage. Clipped to [0, width) unless the caller knows
// the span lies inside. `line` is row y of the target, formed by the caller: a pointer held in
// a local, since the stores (32-bit words) could alias the target's int stride and would make
// the compiler reload it through the painter for every row.
template <bool clip>
[[gnu::always_inline]] inline void row(render::painter& p, std::uint32_t* line, int y, double x0, double x1, int width,
                                       render::colour c)
{
    if constexpr (clip) {
        x0 = std::max(x0, 0.0);
        x1 = std::min(x1, static_cast<double>(width));
        if (!(x1 > x0)) return;
    }
    int first = static_cast<int>(x0), last = static_cast<int>(x1);  // x0, x1 >= 0: truncation is floor
    if (first == last) {
        edge_pixel(line + first, x1 - x0, c);
        return;
    }
    edge_pixel(line + first, first + 1 - x0, c);
    if (int n = last - first - 1; n > 0) {
        if (c.alpha == 255) render::fill_pixels(line + first + 1, n, c.rgb);
        else p.blend_run(first + 1, y, n, c);
    }
    if (!clip || last < width) edge_pixel(line + last, x1 - last, c);
}

}  // namespace

// With M = [a b], the ellipse is |M^-1 u| <= 1 for u = (x, y) - c, i.e. u^T N u <= 1 with
// N = M^-T M^-1 = [[ay^2 + by^2, -(ax ay + bx by)], [., ax^2 + bx^2]] / det^2. On a row at
// height dy that is the quadratic n11 x^2 + 2 n12 dy x + (n22 dy^2 - 1) <= 0; the rows span
// |dy| <= sqrt(ay^2 + by^2) (the y extent of M M^T).
void fill_ellipse(render::painter& p, double cx, double cy, double ax, double ay, double bx, double by, render::colour c)
{
    double det = ax * by - ay * bx;
    if (!(std::fabs(det) > 1e-9)) return;
    double inv = 1 / (det * det);
    double n11 = (ay * ay + by * by) * inv, n12 = -(ax * ay + bx * by) * inv, n22 = (ax * ax + bx * bx) * inv;
    double reach_y = std::sqrt(ay * ay + by * by);
    const render::image_view t = p.target();
    int y0 = std::max(0, static_cast<int>(std::floor(cy - reach_y)));
    int y1 = std::min(t.height - 1, static_cast<int>(std::ceil(cy + reach_y)));
    double over = 1 / n11;
    // The x extent of M M^T: when the whole ellipse lies inside the target's columns (a pixel
    // of margin against rounding) the rows need no clipping.
    double reach_x = std::sqrt(ax * ax + bx * bx);
    bool inside = cx - reach_x >= 1 && cx + reach_x <= t.width - 1;
    // The rows' ends are computed a chunk at a time apart from the stores, so that the square
    // roots run as a vector loop (a row the ellipse misses gets an empty span).
    constexpr int chunk = 64;
    double lo[chunk], hi[chunk];
    for (int y = y0; y <= y1; y += chunk) {
        int n = std::min(chunk, y1 - y + 1);
        for (int k = 0; k < n; ++k) {
            double dy = y + k + 0.5 - cy;
            double b = n12 * dy, disc = b * b - n11 * (n22 * dy * dy - 1);
            double root = std::sqrt(std::max(disc, 0.0));
            lo[k] = cx + (-b - root) * over;
            hi[k] = cx + (-b + root) * over;
        }
        std::uint32_t* line = t.row(y);
        if (inside) {
            for (int k = 0; k < n; ++k, line += t.stride)
                if (hi[k] > lo[k]) row<false>(p, line, y + k, lo[k], hi[k], t.width, c);
        } else {
            for (int k = 0; k < n; ++k, line += t.stride)
                if (hi[k] > lo[k]) row<true>(p, line, y + k, lo[k], hi[k], t.width, c);
        }
    }
}

// Row by row, the part of the annulus on the row centre: one run where the row misses the
// inner circle, else the two runs between the circles.
void fill_ring(render::painter& p, double cx, double cy, double inner, double outer, render::colour c)
{
    const render::image_view t = p.target();
    int y0 = std::max(0, static_cast<int>(std::floor(cy - outer)));
    int y1 = std::min(t.height - 1, static_cast<int>(std::ceil(cy + outer)));
    for (int y = y0; y <= y1; ++y) {
        double dy = y + 0.5 - cy, out2 = outer * outer - dy * dy, in2 = inner * inner - dy * dy;
        if (!(out2 > 0)) continue;
        double xo = std::sqrt(out2);
        if (!(in2 > 0)) {
            row<true>(p, t.row(y), y, cx - xo, cx + xo, t.width, c);
            continue;
        }
        double xi = std::sqrt(in2);
        row<true>(p, t.row(y), y, cx - xo, cx - xi, t.width, c);
        row<true>(p, t.row(y), y, cx + xi, cx + xo, t.width, c);
    }
}

}  // namespace ds
