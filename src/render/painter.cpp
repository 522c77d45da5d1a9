// Painter: clears, rectangles, polygon fills and the blending of coverage runs.
#include "render/painter.h"
#include "render/fill.h"
#include "render/fill_bits.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace render {

namespace {

// out = dst + (src - dst) * a / 256 on the red+blue and green lanes at once;
// a in 0..256. Lanes hold at most 255*256, so nothing carries across.
inline std::uint32_t blend(std::uint32_t dst, std::uint32_t src, std::uint32_t a)
{
    const std::uint32_t na = 256 - a;
    const std::uint32_t rb = ((src & 0xff00ffu) * a + (dst & 0xff00ffu) * na) >> 8;
    const std::uint32_t g = ((src & 0x00ff00u) * a + (dst & 0x00ff00u) * na) >> 8;
    return (rb & 0xff00ffu) | (g & 0x00ff00u);
}

// 0..255 opacity to the 0..256 weight of blend().
inline std::uint32_t weight(std::uint32_t alpha) { return alpha + (alpha >> 7); }

void blend_span(std::uint32_t* p, int length, std::uint32_t rgb, std::uint32_t alpha)
{
    if (alpha >= 255) {
        fill_pixels(p, length, rgb);
        return;
    }
    // Two pixels per 64-bit word: the red+blue lanes and the green lanes of
    // both hold at most 255*256 and never carry into each other, so this is
    // blend() on each pixel, exactly.
    constexpr std::uint64_t rb_mask = 0x00ff00ff00ff00ffu, g_mask = 0x0000ff000000ff00u;
    const std::uint32_t a = weight(alpha);
    const std::uint64_t na = 256 - a, pair = rgb | std::uint64_t{rgb} << 32;
    const std::uint64_t src_rb = (pair & rb_mask) * a, src_g = (pair & g_mask) * a;
    int i = 0;
    for (; i + 2 <= length; i += 2) {
        std::uint64_t d;
        std::memcpy(&d, p + i, sizeof d);
        d = (((src_rb + (d & rb_mask) * na) >> 8) & rb_mask) | (((src_g + (d & g_mask) * na) >> 8) & g_mask);
        std::memcpy(p + i, &d, sizeof d);
    }
    if (i < length)
        p[i] = blend(p[i], rgb, a);
}

}  // namespace

void painter::clear(std::uint32_t rgb)
{
    for (int y = 0; y < target_.height; ++y)
        fill_pixels(target_.row(y), target_.width, rgb & 0xffffffu);
}

void painter::fill_rect(int x, int y, int w, int h, colour c)
{
    const int x0 = std::max(x, 0), y0 = std::max(y, 0);
    const int x1 = std::min<long long>(static_cast<long long>(x) + w, target_.width);
    const int y1 = std::min<long long>(static_cast<long long>(y) + h, target_.height);
    if (c.alpha == 0)
        return;
    for (int row = y0; row < y1; ++row)
        if (x1 > x0)
            blend_span(target_.row(row) + x0, x1 - x0, c.rgb, c.alpha);
}

void painter::blend_run(int x, int y, int length, colour c) { blend_span(target_.row(y) + x, length, c.rgb, c.alpha); }

// Two loops without branches on the mask, which compilers vectorise.
void painter::fill_mask(int x, int y, const std::uint8_t* mask, int length, colour c)
{
    std::uint32_t* p = target_.row(y) + x;
    const std::uint32_t rgb = c.rgb & 0xffffffu;
    if (c.alpha == 255) {
        for (int i = 0; i < length; ++i)
            p[i] = mask[i] ? rgb : p[i];
        return;
    }
    const std::uint32_t a = weight(c.alpha);
    for (int i = 0; i < length; ++i)
        p[i] = blend(p[i], rgb, mask[i] ? a : 0);
}

namespace {

// The set bits of each byte, found by counting trailing zeros, blended
// (clear pixels cost nothing). Out of line, so that fill_bits's opaque path
// saves no registers for this loop.
[[gnu::noinline]] void blend_bits(std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb, std::uint32_t alpha)
{
    const std::uint32_t a = weight(alpha);
    for (int i = 0; i < length; i += 8) {
        unsigned byte = bits[i / 8];
        if (length - i < 8)
            byte &= (1u << (length - i)) - 1;
        for (; byte; byte &= byte - 1) {
            std::uint32_t& q = p[i + std::countr_zero(byte)];
            q = blend(q, rgb, a);
        }
    }
}

}  // namespace

// Opaque: masked stores where the processor has them (fill_bits.cpp).
void painter::fill_bits(int x, int y, const std::uint8_t* bits, int length, colour c)
{
    std::uint32_t* p = target_.row(y) + x;
    if (c.alpha == 255)
        detail::fill_bit_row(p, bits, length, c.rgb & 0xffffffu);
    else
        blend_bits(p, bits, length, c.rgb & 0xffffffu, c.alpha);
}

rasterizer& painter::begin_path()
{
    raster_.reset(target_.width, target_.height);
    return raster_;
}

// Coverage times the colour's opacity gives each pixel's alpha; full
// coverage of an opaque colour becomes plain stores. blend() with weight 256
// (alpha 255) gives the colour and with weight 0 the pixel, exactly, so the
// per-pixel path below draws what a run of the same alpha would.
namespace {

struct span_painter {
    const image_view& target;
    std::uint32_t rgb;
    std::int64_t opacity;

    struct line {
        std::uint32_t* p;
        std::uint32_t rgb;
        std::int64_t opacity;

        std::uint32_t alpha(std::int32_t coverage) const
        {
            return static_cast<std::uint32_t>((coverage * opacity + coverage_one / 2) >> 16);
        }
        void pixel(int x, std::int32_t coverage) const
        {
            const std::uint32_t a = alpha(coverage);
            if (a >= 255)
                p[x] = rgb;
            else if (a)
                p[x] = blend(p[x], rgb, weight(a));
        }
        void run(int x, int length, std::int32_t coverage) const
        {
            const std::uint32_t a = alpha(coverage);
            if (length == 1 && a < 255)
                p[x] = blend(p[x], rgb, weight(a));  // edge pixels
            else if (a)
                blend_span(p + x, length, rgb, a);
        }
    };
    line row(int y) const { return {target.row(y), rgb, opacity}; }
};

}  // namespace

void painter::fill_path(colour c, fill_rule rule)
{
    if (c.alpha == 0 || raster_.empty())
        return;
    raster_.sweep_spans(rule, span_painter{target_, c.rgb & 0xffffffu, c.alpha});
}

void painter::fill_polygon(std::span<const point> contour, colour c, fill_rule rule)
{
    begin_path().add_contour(contour);
    fill_path(c, rule);
}

void painter::fill_contours(std::span<const std::span<const point>> contours, colour c, fill_rule rule)
{
    begin_path();
    for (const auto& contour : contours)
        raster_.add_contour(contour);
    fill_path(c, rule);
}

}  // namespace render
