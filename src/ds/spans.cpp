// Ellipses as pixel runs.
#include "ds/spans.h"

#include <algorithm>
#include <cmath>

namespace ds {

namespace {

// One pixel at x with `cover` of it inside (0..1), blended straight into the target.
void edge_pixel(render::painter& p, int x, int y, double cover, render::colour c)
{
    auto a = static_cast<std::uint32_t>(cover * c.alpha + 0.5);
    if (a == 0) return;
    std::uint32_t* px = p.target().row(y) + x;
    if (a >= 255) {
        *px = c.rgb;
        return;
    }
    // Red and blue blended together in one word, green apart (weights out of 256).
    std::uint32_t d = *px, s = c.rgb, w = a + (a >> 7), v = 256 - w;
    std::uint32_t rb = ((s & 0xFF00FFu) * w + (d & 0xFF00FFu) * v) >> 8 & 0xFF00FFu;
    std::uint32_t g = ((s & 0xFF00u) * w + (d & 0xFF00u) * v) >> 8 & 0xFF00u;
    *px = rb | g;
}

// The row y covered over [x0, x1): full pixels as one run (opaque ones stored straight), the
// partial ends by their coverage.
void row(render::painter& p, int y, double x0, double x1, int width, render::colour c)
{
    x0 = std::max(x0, 0.0);
    x1 = std::min(x1, static_cast<double>(width));
    if (!(x1 > x0)) return;
    int first = static_cast<int>(x0), last = static_cast<int>(x1);  // x0, x1 >= 0: truncation is floor
    if (first == last) {
        edge_pixel(p, first, y, x1 - x0, c);
        return;
    }
    edge_pixel(p, first, y, first + 1 - x0, c);
    if (int n = last - first - 1; n > 0) {
        if (c.alpha == 255) {
            std::uint32_t* run = p.target().row(y) + first + 1;
            for (int i = 0; i < n; ++i) run[i] = c.rgb;
        } else {
            p.blend_run(first + 1, y, n, c);
        }
    }
    if (last < width) edge_pixel(p, last, y, x1 - last, c);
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
    const render::image_view& t = p.target();
    int y0 = std::max(0, static_cast<int>(std::floor(cy - reach_y)));
    int y1 = std::min(t.height - 1, static_cast<int>(std::ceil(cy + reach_y)));
    double over = 1 / n11;
    for (int y = y0; y <= y1; ++y) {
        double dy = y + 0.5 - cy;
        double b = n12 * dy, disc = b * b - n11 * (n22 * dy * dy - 1);
        if (!(disc > 0)) continue;
        double root = std::sqrt(disc);
        row(p, y, cx + (-b - root) * over, cx + (-b + root) * over, t.width, c);
    }
}

// Row by row, the part of the annulus on the row centre: one run where the row misses the
// inner circle, else the two runs between the circles.
void fill_ring(render::painter& p, double cx, double cy, double inner, double outer, render::colour c)
{
    const render::image_view& t = p.target();
    int y0 = std::max(0, static_cast<int>(std::floor(cy - outer)));
    int y1 = std::min(t.height - 1, static_cast<int>(std::ceil(cy + outer)));
    for (int y = y0; y <= y1; ++y) {
        double dy = y + 0.5 - cy, out2 = outer * outer - dy * dy, in2 = inner * inner - dy * dy;
        if (!(out2 > 0)) continue;
        double xo = std::sqrt(out2);
        if (!(in2 > 0)) {
            row(p, y, cx - xo, cx + xo, t.width, c);
            continue;
        }
        double xi = std::sqrt(in2);
        row(p, y, cx - xo, cx - xi, t.width, c);
        row(p, y, cx + xi, cx + xo, t.width, c);
    }
}

}  // namespace ds
