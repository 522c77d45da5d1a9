// Painter: clears, rectangles, polygon fills and the blending of coverage runs.
#include "render/painter.h"
#include "render/fill.h"
#include "render/fill_bits.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace render {

namespace {

// A pixel's three channels spread into 16-bit lanes of a 64-bit word: blue
// in bits 0..15, red in 16..31, green in 32..47.
inline std::uint64_t spread(std::uint32_t c) { return (c | std::uint64_t{c} << 24) & 0x000000ff00ff00ffu; }

// out = (src * a + dst * (256 - a)) / 256 per channel, rounded down; a in
// 0..256. Each lane holds at most 255*256, so nothing carries across, and
// the three channels take two multiplications.
inline std::uint32_t blend(std::uint32_t dst, std::uint32_t src, std::uint32_t a)
{
    const std::uint64_t x = (spread(src) * a + spread(dst) * (256 - a)) >> 8;
    return static_cast<std::uint32_t>((x & 0xff00ffu) | ((x >> 24) & 0xff00u));
}

// 0..255 opacity to the 0..256 weight of blend().
inline std::uint32_t weight(std::uint32_t alpha) { return alpha + (alpha >> 7); }

using u32x4 = std::uint32_t __attribute__((vector_size(16)));
using u16x8 = std::uint16_t __attribute__((vector_size(16)));

// blend() of four pixels at once in 16-bit lanes (SSE2 on x86-64, NEON on
// the Pi): the red+blue halves and the green+zero halves of a pixel hold at
// most 255*256 each, so 16-bit products and sums never carry, and a lane's
// >> 8 is blend()'s shift and mask. Exactly blend() on each pixel.
inline u32x4 blend4(u32x4 dst, u16x8 src_rb_w, u16x8 src_g_w, u16x8 nw)
{
    const u32x4 lanes = u32x4{} + 0x00ff00ffu;
    const u16x8 rb = (src_rb_w + reinterpret_cast<u16x8>(dst & lanes) * nw) >> 8;
    const u16x8 g = (src_g_w + reinterpret_cast<u16x8>((dst >> 8) & lanes) * nw) >> 8;
    return reinterpret_cast<u32x4>(rb) | (reinterpret_cast<u32x4>(g) << 8);
}

void blend_span(std::uint32_t* p, int length, std::uint32_t rgb, std::uint32_t alpha)
{
    if (alpha >= 255) {
        fill_pixels(p, length, rgb);
        return;
    }
    const std::uint32_t a = weight(alpha);
    const u16x8 w = u16x8{} + static_cast<std::uint16_t>(a), nw = u16x8{} + static_cast<std::uint16_t>(256 - a);
    const u16x8 src_rb_w = reinterpret_cast<u16x8>(u32x4{} + (rgb & 0xff00ffu)) * w;
    const u16x8 src_g_w = reinterpret_cast<u16x8>(u32x4{} + ((rgb >> 8) & 0xffu)) * w;
    int i = 0;
    for (; i + 4 <= length; i += 4) {
        u32x4 d;
        std::memcpy(&d, p + i, sizeof d);
        d = blend4(d, src_rb_w, src_g_w, nw);
        std::memcpy(p + i, &d, sizeof d);
    }
    for (; i < length; ++i)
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
        // No branches on the coverage of an edge pixel, which hardly
        // repeats from one pixel to the next.
        void pixel(int x, std::int32_t coverage) const { p[x] = blend(p[x], rgb, weight(alpha(coverage))); }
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
