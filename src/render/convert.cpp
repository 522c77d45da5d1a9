// Output conversion: working format to XRGB8888/XBGR8888/RGB565/BGR565,
// any destination stride, ordered dithering for 16 bpp, four rotations.
#include "render/convert.h"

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
    const std::uint32_t* origin;
    std::ptrdiff_t along;  // per destination pixel
    std::ptrdiff_t down;   // per destination row
};

walk make_walk(const image_view& src, rotation rot)
{
    const std::ptrdiff_t s = src.stride;
    const std::uint32_t* p = src.pixels;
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

}  // namespace

void convert(const image_view& src, pixel_format format, void* dst, std::size_t dst_stride, bool dither, rotation rot)
{
    const bool quarter = rot == rotation::r90 || rot == rotation::r270;
    const int width = quarter ? src.height : src.width;
    const int height = quarter ? src.width : src.height;
    const walk w = make_walk(src, rot);
    auto* out = static_cast<std::uint8_t*>(dst);
    for (int y = 0; y < height; ++y) {
        const std::uint32_t* s = w.origin + y * w.down;
        std::uint8_t* d = out + static_cast<std::size_t>(y) * dst_stride;
        switch (format) {
        case pixel_format::xrgb8888: row_8888(s, w.along, width, d, false); break;
        case pixel_format::xbgr8888: row_8888(s, w.along, width, d, true); break;
        case pixel_format::rgb565:
        case pixel_format::bgr565:
            row_565(s, w.along, width, d, format == pixel_format::rgb565, dither ? bayer4[y & 3] : nullptr);
            break;
        }
    }
}

}  // namespace render
