// Ellipses as pixel runs.
#include "ds/spans.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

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

// The rows of a chunk as the stores need them: the first and last pixel touched and their
// weights (0..256 against the destination's 256 - w; w_first covers [lo, hi) when first == last).
template <int n>
struct row_ends {
    int first[n], last[n];
    std::uint32_t w_first[n], w_last[n];
};

// A pixel blended with weight w out of 256 of the colour (rb, g its red-blue and green parts):
// w = 256 stores the colour and w = 0 leaves the pixel, exactly, so no branch is needed.
[[gnu::always_inline]] inline std::uint32_t weighted(std::uint32_t d, std::uint32_t rb, std::uint32_t g, std::uint32_t w)
{
    std::uint32_t v = 256 - w;
    return ((rb * w + (d & 0xFF00FFu) * v) >> 8 & 0xFF00FFu) | ((g * w + (d & 0xFF00u) * v) >> 8 & 0xFF00u);
}

// The ends of the rows' spans [lo, hi) (already clipped to [0, width]): arithmetic only, without
// branches, so that it runs as a vector loop. The weights are those of edge_pixel: when the span
// lies in one pixel min(hi, first + 1) is hi and its cover is hi - lo.
template <int chunk>
void ends_of(const double* lo, const double* hi, int n, double alpha, row_ends<chunk>& e)
{
    for (int k = 0; k < n; ++k) {
        int first = static_cast<int>(lo[k]), last = static_cast<int>(hi[k]);  // >= 0: truncation is floor
        double cover_first = std::min(hi[k], first + 1.0) - lo[k], cover_last = hi[k] - last;
        auto a_first = static_cast<std::uint32_t>(static_cast<int>(cover_first * alpha + 0.5));
        auto a_last = static_cast<std::uint32_t>(static_cast<int>(cover_last * alpha + 0.5));
        e.first[k] = first, e.last[k] = last;
        e.w_first[k] = a_first + (a_first >> 7), e.w_last[k] = a_last + (a_last >> 7);
    }
}

// The rows of a chunk from their ends: the edge pixels weighted, the full pixels between them
// one run. `clip`: a row may end at the target's right edge (its last pixel then has weight 0
// and is not touched).
template <bool clip, int chunk>
void store_rows(render::painter& p, std::uint32_t* line, int stride, int y, const double* lo, const double* hi,
                const row_ends<chunk>& e, int n, render::colour c)
{
    std::uint32_t rb = c.rgb & 0xFF00FFu, g = c.rgb & 0xFF00u;
    for (int k = 0; k < n; ++k, line += stride) {
        if (!(hi[k] > lo[k])) continue;
        int first = e.first[k], last = e.last[k];
        line[first] = weighted(line[first], rb, g, e.w_first[k]);
        if (first == last) continue;
        if (int full = last - first - 1; full > 0) {
            if (c.alpha == 255) render::fill_pixels(line + first + 1, full, c.rgb);
            else p.blend_run(first + 1, y + k, full, c);
        }
        if (!clip || e.w_last[k] > 0) line[last] = weighted(line[last], rb, g, e.w_last[k]);
    }
}

// Two neighbouring pixels blended with weights w0, w1 (0..256) of the colour, in 16-bit lanes
// (b, g, r, x of each): c w + d (256 - w) <= 255 * 256 fits, and each channel is the one
// `weighted` computes; the x byte is cleared as there.
using u8x8 = std::uint8_t __attribute__((vector_size(8)));
using u16x8 = std::uint16_t __attribute__((vector_size(16)));
[[gnu::always_inline]] inline void weighted_pair(std::uint32_t* px, u16x8 colour, std::uint16_t w0, std::uint16_t w1)
{
    u8x8 bytes;
    std::memcpy(&bytes, px, sizeof bytes);
    u16x8 d = __builtin_convertvector(bytes, u16x8);
    u16x8 w = {w0, w0, w0, w0, w1, w1, w1, w1};
    u16x8 blended = (colour * w + d * (256 - w)) >> 8;
    bytes = __builtin_convertvector(blended, u8x8);
    std::uint64_t out;
    std::memcpy(&out, &bytes, sizeof out);
    out &= 0x00FFFFFF00FFFFFFull;
    std::memcpy(px, &out, sizeof out);
}

// A hairline: an ellipse whose rows are all narrower than a pixel (2 / sqrt(n11) < 1) and that
// lies inside the target's columns. Each row then touches pixels `first` and `first + 1` only,
// the second with cover hi - (first + 1) or none, so every row is the same few operations, two
// pixels blended at once, without a branch (a cover of 0 leaves its pixel as it is). The rows
// are those whose centres lie within the ellipse's height. The weights are edge_pixel's.
DS_VECTOR_CLONES void fill_hairline(const render::image_view& t, int y0, int y1, double cx, double cy, double n11, double n12,
                   double n22, render::colour c)
{
    double over = 1 / n11, alpha = c.alpha;
    u16x8 colour;
    for (int i = 0; i < 8; ++i) colour[i] = i % 4 == 3 ? 0 : (c.rgb >> (8 * (i % 4))) & 0xFF;
    constexpr int chunk = 64;
    int first[chunk];
    std::uint16_t w0[chunk], w1[chunk];
    for (int y = y0; y <= y1; y += chunk) {
        int n = std::min(chunk, y1 - y + 1);
        for (int k = 0; k < n; ++k) {
            double dy = y + k + 0.5 - cy;
            double b = n12 * dy, disc = b * b - n11 * (n22 * dy * dy - 1);
            double root = std::sqrt(std::max(disc, 0.0));
            double lo = cx + (-b - root) * over, hi = cx + (-b + root) * over;
            int f = static_cast<int>(lo);  // >= 0: truncation is floor
            double next = f + 1.0;
            double cover0 = std::min(hi, next) - lo, cover1 = std::max(hi - next, 0.0);
            auto a0 = static_cast<std::uint16_t>(static_cast<int>(cover0 * alpha + 0.5));
            auto a1 = static_cast<std::uint16_t>(static_cast<int>(cover1 * alpha + 0.5));
            first[k] = f;
            w0[k] = static_cast<std::uint16_t>(a0 + (a0 >> 7));
            w1[k] = static_cast<std::uint16_t>(a1 + (a1 >> 7));
        }
        std::uint32_t* line = t.row(y);
        for (int k = 0; k < n; ++k, line += t.stride) weighted_pair(line + first[k], colour, w0[k], w1[k]);
    }
}

// With M = [a b], the ellipse is |M^-1 u| <= 1 for u = (x, y) - c, i.e. u^T N u <= 1 with
// N = M^-T M^-1 = [[ay^2 + by^2, -(ax ay + bx by)], [., ax^2 + bx^2]] / det^2. On a row at
// height dy that is the quadratic n11 x^2 + 2 n12 dy x + (n22 dy^2 - 1) <= 0; the rows span
// |dy| <= sqrt(ay^2 + by^2) and the columns |dx| <= sqrt(ax^2 + bx^2) (the extents of M M^T).
struct quadratic {
    double n11, n12, n22, reach_x, reach_y;
};
std::optional<quadratic> quadratic_of(double ax, double ay, double bx, double by)
{
    double det = ax * by - ay * bx;
    if (!(std::fabs(det) > 1e-9)) return std::nullopt;
    double inv = 1 / (det * det);
    return quadratic{(ay * ay + by * by) * inv, -(ax * ay + bx * by) * inv, (ax * ax + bx * bx) * inv,
                     std::sqrt(ax * ax + bx * bx), std::sqrt(ay * ay + by * by)};
}

// Whether the whole ellipse lies inside the target's columns, with a pixel of margin against
// rounding: its rows then need no clipping.
bool inside_columns(const render::image_view& t, double cx, const quadratic& q)
{
    return cx - q.reach_x >= 1 && cx + q.reach_x <= t.width - 1;
}

// Any ellipse, row by row. The rows' ends and weights are computed a chunk at a time apart from
// the stores, so that the square roots and conversions run as vector loops (a row the ellipse
// misses gets an empty span).
DS_VECTOR_CLONES void fill_rows(render::painter& p, double cx, double cy, const quadratic& q, render::colour c)
{
    const render::image_view t = p.target();
    int y0 = std::max(0, static_cast<int>(std::floor(cy - q.reach_y)));
    int y1 = std::min(t.height - 1, static_cast<int>(std::ceil(cy + q.reach_y)));
    double n11 = q.n11, n12 = q.n12, n22 = q.n22, over = 1 / n11, width = t.width;
    bool inside = inside_columns(t, cx, q);
    constexpr int chunk = 64;
    double lo[chunk], hi[chunk];
    row_ends<chunk> ends;
    for (int y = y0; y <= y1; y += chunk) {
        int n = std::min(chunk, y1 - y + 1);
        for (int k = 0; k < n; ++k) {
            double dy = y + k + 0.5 - cy;
            double b = n12 * dy, disc = b * b - n11 * (n22 * dy * dy - 1);
            double root = std::sqrt(std::max(disc, 0.0));
            lo[k] = std::max(cx + (-b - root) * over, 0.0);
            hi[k] = std::min(cx + (-b + root) * over, width);
        }
        ends_of(lo, hi, n, c.alpha, ends);
        if (inside) store_rows<false>(p, t.row(y), t.stride, y, lo, hi, ends, n, c);
        else store_rows<true>(p, t.row(y), t.stride, y, lo, hi, ends, n, c);
    }
}

}  // namespace

// Most rows of a frame are those of hairline arcs near the horizon (bullets contracted by their
// speed to a small fraction of a pixel), a pixel or two each: they go the branch-free way.
void fill_ellipse(render::painter& p, double cx, double cy, double ax, double ay, double bx, double by, render::colour c)
{
    auto q = quadratic_of(ax, ay, bx, by);
    if (!q) return;
    const render::image_view t = p.target();
    if (q->n11 > 4 && inside_columns(t, cx, *q)) {
        fill_hairline(t, std::max(0, static_cast<int>(std::ceil(cy - q->reach_y - 0.5))),
                      std::min(t.height - 1, static_cast<int>(std::floor(cy + q->reach_y - 0.5))), cx, cy, q->n11,
                      q->n12, q->n22, c);
        return;
    }
    fill_rows(p, cx, cy, *q, c);
}

void fill_ellipse_by_rows(render::painter& p, double cx, double cy, double ax, double ay, double bx, double by,
                          render::colour c)
{
    if (auto q = quadratic_of(ax, ay, bx, by)) fill_rows(p, cx, cy, *q, c);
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
