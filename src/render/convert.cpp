// Output conversion: working format to XRGB8888/XBGR8888/RGB565/BGR565,
// any destination stride, ordered dithering for 16 bpp, four rotations.
#include "render/convert.h"
#include "render/convert_565.h"
#include "render/fill.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

namespace render {

namespace {

// Bayer 4x4 threshold matrix (values 0..15), indexed [y & 3][x & 3] in
// destination coordinates so the pattern is fixed on the screen.
constexpr int bayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

// Quantisation of an 8-bit channel to `levels`-1 steps. Without dithering it
// rounds to nearest: q = (v*(L-1) + 127) / 255. With dithering the added
// threshold t = 16*b + 8 spans [8, 248], uniform over the 4x4 cell, so the
// average of q over a cell is v*(L-1)/255: the mean colour is preserved.
struct channel_tables {
    std::array<std::uint8_t, 256> plain5, plain6;
    std::array<std::array<std::uint8_t, 256>, 16> dither5, dither6;
};

constexpr std::uint8_t quantise(int v, int max, int threshold) { return static_cast<std::uint8_t>((v * max + threshold) / 255); }

constexpr channel_tables make_tables()
{
    channel_tables t{};
    for (int v = 0; v < 256; ++v) {
        t.plain5[v] = quantise(v, 31, 127);
        t.plain6[v] = quantise(v, 63, 127);
        for (int b = 0; b < 16; ++b) {
            t.dither5[b][v] = quantise(v, 31, 16 * b + 8);
            t.dither6[b][v] = quantise(v, 63, 16 * b + 8);
        }
    }
    return t;
}

constexpr channel_tables tables = make_tables();

// The source pixel that lands on destination (dx, dy) is src(x0 + dx*step_x
// + dy*step_y): for each rotation a start and two pointer steps.
struct walk {
    std::uint32_t* origin;
    std::ptrdiff_t along;  // per destination pixel
    std::ptrdiff_t down;   // per destination row
};

walk make_walk(const image_view& src, rotation rot)
{
    const std::ptrdiff_t s = src.stride;
    std::uint32_t* p = src.pixels;
    const int w = src.width, h = src.height;
    switch (rot) {
    case rotation::r0: return {p, 1, s};
    // Clockwise: destination (dx, dy) shows source (dy, h-1-dx).
    case rotation::r90: return {p + (h - 1) * s, -s, 1};
    case rotation::r180: return {p + (h - 1) * s + (w - 1), -1, -s};
    // Counter-clockwise: destination (dx, dy) shows source (w-1-dy, dx).
    case rotation::r270: return {p + (w - 1), s, -1};
    }
    return {p, 1, s};
}

inline std::uint32_t swap_red_blue(std::uint32_t c) { return (c & 0x0000ff00u) | ((c >> 16) & 0xffu) | ((c & 0xffu) << 16); }

// One destination row of 16-bit pixels; `red_high` says RGB565 (red in the
// top five bits) or BGR565.
void row_565(const std::uint32_t* s, std::ptrdiff_t along, int width, std::uint8_t* d, bool red_high, const int* bayer_row)
{
    for (int x = 0; x < width; ++x, s += along) {
        const std::uint32_t c = *s;
        const int r8 = (c >> 16) & 0xff, g8 = (c >> 8) & 0xff, b8 = c & 0xff;
        int r, g, b;
        if (bayer_row) {
            const int k = bayer_row[x & 3];
            r = tables.dither5[k][r8];
            g = tables.dither6[k][g8];
            b = tables.dither5[k][b8];
        } else {
            r = tables.plain5[r8];
            g = tables.plain6[g8];
            b = tables.plain5[b8];
        }
        const std::uint16_t out = static_cast<std::uint16_t>(red_high ? (r << 11) | (g << 5) | b : (b << 11) | (g << 5) | r);
        std::memcpy(d + 2 * x, &out, 2);
    }
}

// A copy and a clear in one loop of 16-byte loads and stores: one pass at
// the speed of a memcpy of the row (a memcpy and then a fill of the row take
// nearly twice as long).
template <bool swap>
void row_8888_clear(std::uint32_t* s, int width, std::uint8_t* d, std::uint32_t rgb)
{
    const std::uint32_t quad[4] = {rgb, rgb, rgb, rgb};
    int i = 0;
    for (; i + 4 <= width; i += 4) {
        std::uint32_t q[4];
        std::memcpy(q, s + i, sizeof q);
        for (std::uint32_t& c : q)
            c = swap ? swap_red_blue(c) : c & 0x00ffffffu;
        std::memcpy(d + 4 * i, q, sizeof q);
        std::memcpy(s + i, quad, sizeof quad);
    }
    for (; i < width; ++i) {
        const std::uint32_t c = swap ? swap_red_blue(s[i]) : s[i] & 0x00ffffffu;
        std::memcpy(d + 4 * i, &c, 4);
        s[i] = rgb;
    }
}

void row_8888(const std::uint32_t* s, std::ptrdiff_t along, int width, std::uint8_t* d, bool swap)
{
    if (along == 1 && !swap) {
        std::memcpy(d, s, static_cast<std::size_t>(width) * 4);
        return;
    }
    for (int x = 0; x < width; ++x, s += along) {
        const std::uint32_t c = swap ? swap_red_blue(*s) : (*s & 0x00ffffffu);
        std::memcpy(d + 4 * x, &c, 4);
    }
}

// Converts destination rows one at a time. With `clear` (unrotated only)
// each source row is set to *clear once converted.
void convert_rows(const image_view& src, pixel_format format, void* dst, std::size_t dst_stride, bool dither, rotation rot,
                  const std::uint32_t* clear)
{
    const bool quarter = rot == rotation::r90 || rot == rotation::r270;
    const int width = quarter ? src.height : src.width;
    const int height = quarter ? src.width : src.height;
    const walk w = make_walk(src, rot);
    auto* out = static_cast<std::uint8_t*>(dst);
    // Thresholds (plus one, see convert_565.cpp) of the four Bayer rows, and
    // the rounding one.
    std::uint16_t thresholds[5][4];
    for (int i = 0; i < 4; ++i) {
        for (int k = 0; k < 4; ++k)
            thresholds[k][i] = static_cast<std::uint16_t>(16 * bayer4[k][i] + 8 + 1);
        thresholds[4][i] = 127 + 1;
    }
    for (int y = 0; y < height; ++y) {
        std::uint32_t* s = w.origin + y * w.down;
        std::uint32_t* row = clear ? s : nullptr;  // unrotated when clearing: s is row y
        std::uint8_t* d = out + static_cast<std::size_t>(y) * dst_stride;
        const std::uint16_t* threshold = thresholds[dither ? (y & 3) : 4];
        switch (format) {
        case pixel_format::xrgb8888:
        case pixel_format::xbgr8888: {
            const bool swap = format == pixel_format::xbgr8888;
            if (row && swap)
                row_8888_clear<true>(row, width, d, *clear);
            else if (row)
                row_8888_clear<false>(row, width, d, *clear);
            else
                row_8888(s, w.along, width, d, swap);
            break;
        }
        case pixel_format::rgb565:
        case pixel_format::bgr565:
            if (w.along == 1)
                detail::row_565(s, width, d, threshold, format == pixel_format::rgb565, clear);
            else
                row_565(s, w.along, width, d, format == pixel_format::rgb565, dither ? bayer4[y & 3] : nullptr);
            break;
        }
    }
}

}  // namespace

void convert(const image_view& src, pixel_format format, void* dst, std::size_t dst_stride, bool dither, rotation rot)
{
    convert_rows(src, format, dst, dst_stride, dither, rot, nullptr);
}

// Unrotated, destination row y is source row y: it is cleared in the same
// pass. Rotated, a destination row reads a source column, so the clear
// follows the whole conversion.
void convert_and_clear(const image_view& src, pixel_format format, void* dst, std::size_t dst_stride, bool dither,
                       std::uint32_t clear_rgb, rotation rot)
{
    const std::uint32_t rgb = clear_rgb & 0xffffffu;
    if (rot == rotation::r0) {
        convert_rows(src, format, dst, dst_stride, dither, rot, &rgb);
        return;
    }
    convert_rows(src, format, dst, dst_stride, dither, rot, nullptr);
    for (int y = 0; y < src.height; ++y)
        fill_pixels(src.row(y), src.width, rgb);
}

void unpack(const void* src, std::size_t src_stride, pixel_format format, const image_view& dst)
{
    const auto* in = static_cast<const std::uint8_t*>(src);
    for (int y = 0; y < dst.height; ++y) {
        const std::uint8_t* s = in + static_cast<std::size_t>(y) * src_stride;
        std::uint32_t* d = dst.row(y);
        for (int x = 0; x < dst.width; ++x) {
            if (bytes_per_pixel(format) == 4) {
                std::uint32_t v;
                std::memcpy(&v, s + 4 * x, 4);
                d[x] = format == pixel_format::xbgr8888 ? swap_red_blue(v) : v & 0x00ffffffu;
                continue;
            }
            std::uint16_t v;
            std::memcpy(&v, s + 2 * x, 2);
            const std::uint32_t high = v >> 11, g6 = (v >> 5) & 63, low = v & 31;
            const std::uint32_t r5 = format == pixel_format::rgb565 ? high : low;
            const std::uint32_t b5 = format == pixel_format::rgb565 ? low : high;
            d[x] = ((r5 << 3 | r5 >> 2) << 16) | ((g6 << 2 | g6 >> 4) << 8) | (b5 << 3 | b5 >> 2);
        }
    }
}

namespace {

constexpr pixel_format all_formats[] = {pixel_format::xrgb8888, pixel_format::xbgr8888, pixel_format::rgb565, pixel_format::bgr565};

}  // namespace

const char* format_name(pixel_format format)
{
    switch (format) {
    case pixel_format::xrgb8888: return "xrgb8888";
    case pixel_format::xbgr8888: return "xbgr8888";
    case pixel_format::rgb565: return "rgb565";
    case pixel_format::bgr565: return "bgr565";
    }
    return "unknown";
}

bool parse_format(const char* name, pixel_format& out)
{
    for (pixel_format f : all_formats) {
        if (std::strcmp(name, format_name(f)) == 0) {
            out = f;
            return true;
        }
    }
    return false;
}

}  // namespace render
