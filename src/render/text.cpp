// Bitmap text: at scale 1 the rows of consecutive glyphs are joined into
// rows of bits (painter::fill_bits); at larger scales each glyph row is its
// byte mask, widened, drawn by painter::fill_mask on every row it covers;
// clipped to the canvas.
#include <algorithm>
#include <cstdint>

#include "render/font.h"
#include "render/painter.h"

namespace render {

namespace {

// Scales beyond max_scale would make glyphs larger than any screen (and
// their pixel coordinates overflow int); fonts are at most 64 pixels wide
// (font.cpp).
constexpr int max_scale = 256;
constexpr int max_glyph_row = 64 * max_scale;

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

// The rows of the glyph that hold ink, clipped to the canvas: at scale 1 each
// row's bits go to painter::fill_bits, at larger scales the row is widened
// into a byte mask once and drawn `scale` times by painter::fill_mask.
void draw_glyph(painter& p, const font& f, int glyph, int x, int y, colour c, int scale)
{
    const image_view& t = p.target();
    const int w = f.width(), stride = f.row_bytes();
    const auto [ink_top, ink_bottom] = f.ink_rows(glyph);
    const int left = std::max(x, 0), right = std::min(x + w * scale, t.width);
    if (left >= right)
        return;
    std::uint8_t wide[max_glyph_row];
    const std::uint8_t* bitmap = f.glyph(glyph);
    for (int row = ink_top; row < ink_bottom; ++row) {
        const int top = std::max(y + row * scale, 0), bottom = std::min(y + (row + 1) * scale, t.height);
        if (top >= bottom)
            continue;
        const std::uint64_t bits = row_bits(bitmap + row * stride, stride) & (~std::uint64_t{0} << (64 - w));
        if (bits == 0)
            continue;
        if (scale == 1) {
            p.fill_bits(left, top, bits << (left - x), right - left, c);
            continue;
        }
        for (int i = 0; i < w; ++i)
            std::fill(wide + i * scale, wide + (i + 1) * scale, static_cast<std::uint8_t>((bits << i) >> 63));
        for (int yy = top; yy < bottom; ++yy)
            p.fill_mask(left, yy, wide + (left - x), right - left, c);
    }
}

// Glyphs at scale 1 lying wholly within the canvas's columns, side by side
// from x: each font row of all of them is one row of bits (up to 64 pixels
// per painter::fill_bits call) instead of a call per glyph and row. Glyphs
// never overlap (the advance is the width), so the pixels are those of
// draw_glyph one glyph after another.
class glyph_run {
public:
    glyph_run(painter& p, const font& f, colour c) : p_(p), f_(f), c_(c) {}

    bool empty() const { return count_ == 0; }
    bool full() const { return count_ == max_glyphs; }
    void start(int x, int y)
    {
        x_ = x;
        y_ = y;
    }
    void add(int glyph) { glyphs_[count_++] = f_.glyph(glyph); }

    void draw()
    {
        const int w = f_.width(), stride = f_.row_bytes(), height = p_.target().height;
        const std::uint64_t keep = ~std::uint64_t{0} << (64 - w);
        const int top = std::max(0, -y_), bottom = std::min(f_.height(), height - y_);
        for (int row = top; row < bottom; ++row) {
            std::uint64_t bits = 0;
            int x = x_, length = 0;
            for (int i = 0; i < count_; ++i) {
                if (length + w > 64) {
                    flush(x, row, bits, length);
                    x += length;
                    bits = 0;
                    length = 0;
                }
                bits |= (bits_of(glyphs_[i] + row * stride, stride) & keep) >> length;
                length += w;
            }
            flush(x, row, bits, length);
        }
        count_ = 0;
    }

private:
    static constexpr int max_glyphs = 64;

    // row_bits, with the usual widths (up to 16 pixels) unrolled.
    static std::uint64_t bits_of(const std::uint8_t* row, int bytes)
    {
        if (bytes == 1)
            return std::uint64_t{row[0]} << 56;
        if (bytes == 2)
            return std::uint64_t{row[0]} << 56 | std::uint64_t{row[1]} << 48;
        return row_bits(row, bytes);
    }

    void flush(int x, int row, std::uint64_t bits, int length)
    {
        if (bits)
            p_.fill_bits(x, y_ + row, bits, length, c_);
    }

    painter& p_;
    const font& f_;
    colour c_;
    int x_ = 0, y_ = 0;
    int count_ = 0;
    const std::uint8_t* glyphs_[max_glyphs];
};

}  // namespace

int draw_text(painter& p, const font& f, int x, int y, std::string_view text, colour c, int scale)
{
    scale = std::clamp(scale, 1, max_scale);
    const int advance = f.width() * scale, line_height = f.height() * scale;
    const image_view& t = p.target();
    int pen = x, widest = 0;
    glyph_run run(p, f, c);
    for (std::size_t i = 0; i < text.size();) {
        const char32_t ch = decode(text, i);
        if (ch == '\n') {
            run.draw();
            widest = std::max(widest, pen - x);
            pen = x;
            y += line_height;
            continue;
        }
        if (c.alpha && pen < t.width && pen + advance > 0 && y < t.height && y + line_height > 0) {
            const int glyph = f.glyph_index(ch);
            if (scale == 1 && pen >= 0 && pen + advance <= t.width) {
                if (run.empty())
                    run.start(pen, y);
                run.add(glyph);
                if (run.full())
                    run.draw();
            } else {
                run.draw();
                draw_glyph(p, f, glyph, pen, y, c, scale);
            }
        } else {
            run.draw();
        }
        pen += advance;
    }
    run.draw();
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
