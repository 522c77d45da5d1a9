// Bitmap text: glyph rows become runs of set bits, each blended as one span
// per scaled row, clipped to the canvas.
#include <algorithm>
#include <bit>
#include <cstdint>

#include "render/font.h"
#include "render/painter.h"

namespace render {

namespace {

// Next code point of UTF-8 text at s[i]; malformed bytes give U+FFFD and
// advance by one so that text is never read past its end.
char32_t decode(std::string_view s, std::size_t& i)
{
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80 ? 0 : (c & 0xe0) == 0xc0 ? 1 : (c & 0xf0) == 0xe0 ? 2 : (c & 0xf8) == 0xf0 ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size()) {
        ++i;
        return 0xfffd;
    }
    char32_t v = extra == 0 ? c : c & (0x3f >> extra);
    for (int k = 1; k <= extra; ++k) {
        const auto n = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
        if ((n & 0xc0) != 0x80) {
            ++i;
            return 0xfffd;
        }
        v = v << 6 | (n & 0x3f);
    }
    i += static_cast<std::size_t>(extra) + 1;
    return v;
}

// The bits of one glyph row, leftmost pixel in the top bit (fonts are at
// most 64 pixels wide, see font.cpp).
std::uint64_t row_bits(const std::uint8_t* bits, int bytes)
{
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i)
        v |= std::uint64_t{bits[i]} << (56 - 8 * i);
    return v;
}

void draw_glyph(painter& p, const font& f, int glyph, int x, int y, colour c, int scale)
{
    const image_view& t = p.target();
    const std::uint8_t* bits = f.glyph(glyph);
    const int w = f.width(), stride = f.row_bytes();
    const bool opaque = c.alpha == 255;
    for (int row = 0; row < f.height(); ++row, bits += stride) {
        const int top = std::max(y + row * scale, 0), bottom = std::min(y + (row + 1) * scale, t.height);
        std::uint64_t v = row_bits(bits, stride);
        if (top >= bottom || v == 0)
            continue;
        // Runs of set bits, found by counting leading zeros and ones.
        int col = 0;
        while (v != 0 && col < w) {
            const int skip = std::countl_zero(v);
            v <<= skip;
            const int len = std::countl_one(v);
            v = len < 64 ? v << len : 0;
            const int start = col + skip, end = std::min(start + len, w);
            col = end;
            const int left = std::max(x + start * scale, 0), right = std::min(x + end * scale, t.width);
            if (left >= right)
                continue;
            for (int yy = top; yy < bottom; ++yy) {
                if (opaque)
                    std::fill(t.row(yy) + left, t.row(yy) + right, c.rgb & 0xffffffu);
                else
                    p.blend_run(left, yy, right - left, c);
            }
        }
    }
}

}  // namespace

// Scales beyond max_scale would make glyphs larger than any screen (and
// their pixel coordinates overflow int).
constexpr int max_scale = 256;

int draw_text(painter& p, const font& f, int x, int y, std::string_view text, colour c, int scale)
{
    scale = std::clamp(scale, 1, max_scale);
    const int advance = f.width() * scale, line_height = f.height() * scale;
    const image_view& t = p.target();
    int pen = x, widest = 0;
    for (std::size_t i = 0; i < text.size();) {
        const char32_t ch = decode(text, i);
        if (ch == '\n') {
            widest = std::max(widest, pen - x);
            pen = x;
            y += line_height;
            continue;
        }
        if (c.alpha && pen < t.width && pen + advance > 0 && y < t.height && y + line_height > 0)
            draw_glyph(p, f, f.glyph_index(ch), pen, y, c, scale);
        pen += advance;
    }
    return std::max(widest, pen - x);
}

std::pair<int, int> text_extent(const font& f, std::string_view text, int scale)
{
    scale = std::clamp(scale, 1, max_scale);
    int columns = 0, widest = 0, lines = text.empty() ? 0 : 1;
    for (std::size_t i = 0; i < text.size();) {
        if (decode(text, i) == '\n') {
            widest = std::max(widest, columns);
            columns = 0;
            ++lines;
        } else {
            ++columns;
        }
    }
    widest = std::max(widest, columns);
    return {widest * f.width() * scale, lines * f.height() * scale};
}

}  // namespace render
