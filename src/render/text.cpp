// Bitmap text: the rows of consecutive glyphs (font::glyph_rows, widened at
// larger scales) are placed side by side in rows of bits, one
// painter::fill_bits call per canvas row of a line; glyphs cut by a side of
// the canvas, or wider than a run allows, are drawn one by one (at larger
// scales through byte masks and painter::fill_mask); clipped to the canvas.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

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

// Bits of a row in the byte order painter::fill_bits reads: bit k of
// `bits` goes to bit k % 8 of byte k / 8 of the eight bytes at `to`.
void store_bits(std::uint8_t* to, std::uint64_t bits)
{
    for (int i = 0; i < 8; ++i)
        to[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}

// The same, ORed into the eight bytes at `to` (one load, OR and store on a
// little-endian processor).
void or_bits(std::uint8_t* to, std::uint64_t bits)
{
    if constexpr (std::endian::native == std::endian::big)
        bits = __builtin_bswap64(bits);
    std::uint64_t v;
    std::memcpy(&v, to, sizeof v);
    v |= bits;
    std::memcpy(to, &v, sizeof v);
}

// The rows of the glyph that hold ink, clipped to the canvas: at scale 1 each
// row's bits go to painter::fill_bits, at larger scales the row is widened
// into a byte mask once and drawn `scale` times by painter::fill_mask.
void draw_glyph(painter& p, const font& f, int glyph, int x, int y, colour c, int scale)
{
    const image_view& t = p.target();
    const int w = f.width();
    const auto [ink_top, ink_bottom] = f.ink_rows(glyph);
    const int left = std::max(x, 0), right = std::min(x + w * scale, t.width);
    if (left >= right)
        return;
    std::uint8_t wide[max_glyph_row];
    const std::uint64_t* rows = f.glyph_rows(glyph);
    for (int row = ink_top; row < ink_bottom; ++row) {
        const int top = std::max(y + row * scale, 0), bottom = std::min(y + (row + 1) * scale, t.height);
        const std::uint64_t bits = rows[row];
        if (top >= bottom || bits == 0)
            continue;
        if (scale == 1) {
            std::uint8_t cut[8];
            store_bits(cut, bits >> (left - x));  // left - x < w <= 64
            p.fill_bits(left, top, cut, right - left, c);
            continue;
        }
        for (int i = 0; i < w; ++i)
            std::fill(wide + i * scale, wide + (i + 1) * scale, static_cast<std::uint8_t>(bits >> i & 1));
        for (int yy = top; yy < bottom; ++yy)
            p.fill_mask(left, yy, wide + (left - x), right - left, c);
    }
}

// Each font pixel of a glyph row as `scale` pixels: bit k becomes bits
// [k * scale, (k + 1) * scale); the result fits in 64 bits (glyph_run::fits).
std::uint64_t widened(std::uint64_t bits, int scale)
{
    const std::uint64_t block = (std::uint64_t{1} << scale) - 1;
    std::uint64_t wide = 0;
    for (; bits; bits &= bits - 1)
        wide |= block << (std::countr_zero(bits) * scale);
    return wide;
}

// Glyphs lying wholly within the canvas's columns, side by side from x, each
// W = font width * scale pixels wide. The n-th glyph's rows are ORed into
// the run's rows of bits as it comes, at bit n * W: an unaligned 64-bit
// read, OR and write at byte n * W / 8 of the row with the glyph row
// (widened at larger scales) shifted by n * W % 8 < 8, so for W up to 57
// pixels; on the glyph's inked rows only. Each font row of the run is then one
// painter::fill_bits call per canvas row it covers. Glyphs never overlap
// (the advance is the width), so the pixels are those of draw_glyph one
// glyph after another. `scaled` false is scale 1, known when compiling.
template <bool scaled>
class glyph_run {
public:
    static bool fits(const font& f, int scale) { return f.width() * scale <= 57; }

    glyph_run(painter& p, const font& f, colour c, int scale)
        : p_(p), f_(f), c_(c), scale_(scaled ? scale : 1), width_(f.width() * scale_),
          capacity_(fits(f, scale) ? (row_bytes - 8) * 8 / width_ : 0)
    {
    }

    bool empty() const { return count_ == 0; }
    bool full() const { return count_ == capacity_; }
    // The font rows [top_, bottom_) are those on the canvas's rows.
    void start(int x, int y)
    {
        x_ = x;
        y_ = y;
        top_ = y < 0 ? -y / scale() : 0;
        bottom_ = std::min(f_.height(), (p_.target().height - y + scale() - 1) / scale());
    }

    void add(int glyph)
    {
        const int at = count_++ * width_, shift = at % 8;
        clear_to(at / 8 + 8);
        const auto [ink_top, ink_bottom] = f_.ink_rows(glyph);
        const int first = std::max(ink_top, top_), last = std::min(ink_bottom, bottom_);
        const std::uint64_t* rows = f_.glyph_rows(glyph);
        std::uint8_t* to = bits_ + at / 8;
        if constexpr (!scaled) {
            // Four rows per turn: the loop's own counting costs as much as a row.
#pragma GCC unroll 4
            for (int row = first; row < last; ++row)
                or_bits(to + row * row_bytes, rows[row] << shift);
        } else {
            for (int row = first; row < last; ++row)
                or_bits(to + row * row_bytes, widened(rows[row], scale()) << shift);
        }
        if (first < last) {
            ink_top_ = std::min(ink_top_, first);
            ink_bottom_ = std::max(ink_bottom_, last);
        }
    }

    void draw()
    {
        const int length = count_ * width_, height = p_.target().height;
        for (int row = ink_top_; row < ink_bottom_; ++row) {
            const int top = std::max(y_ + row * scale(), 0), bottom = std::min(y_ + (row + 1) * scale(), height);
            for (int y = top; y < bottom; ++y)
                p_.fill_bits(x_, y, bits_ + row * row_bytes, length, c_);
        }
        count_ = 0;
        cleared_ = 0;
        ink_top_ = max_rows;
        ink_bottom_ = 0;
    }

private:
    int scale() const { return scaled ? scale_ : 1; }

    // A row holds up to 1984 pixels of glyphs (and the eight bytes the
    // last glyph's write may reach); fonts are at most 64 rows high.
    static constexpr int row_bytes = 256, max_rows = 64, chunk = 64;

    // Zeroes the rows on the canvas up to byte `bytes`, a chunk at a time
    // (the bits are not cleared for each line nor for the whole buffer).
    void clear_to(int bytes)
    {
        for (; cleared_ < bytes; cleared_ += chunk)
            for (int row = top_; row < bottom_; ++row)
                std::memset(bits_ + row * row_bytes + cleared_, 0, chunk);
    }

    painter& p_;
    const font& f_;
    colour c_;
    int scale_, width_, capacity_;
    int x_ = 0, y_ = 0, top_ = 0, bottom_ = 0;
    int count_ = 0, cleared_ = 0;
    int ink_top_ = max_rows, ink_bottom_ = 0;
    std::uint8_t bits_[max_rows * row_bytes];
};

// Per line, whether it meets the canvas's rows; per glyph, whether it meets
// its columns, and whether it lies wholly within them (pens in
// [0, run_last]: drawn in a run, when the scaled glyph fits one) or is cut
// by a side (draw_glyph).
template <bool scaled>
int draw_lines(painter& p, const font& f, int x, int y, std::string_view text, colour c, int scale)
{
    if constexpr (!scaled)
        scale = 1;  // a constant for the compiler
    const int advance = f.width() * scale, line_height = f.height() * scale;
    const image_view& t = p.target();
    const int run_last = glyph_run<scaled>::fits(f, scale) ? t.width - advance : -1;
    const auto on_rows = [&] { return c.alpha && y < t.height && y + line_height > 0; };
    bool visible = on_rows();
    int pen = x, widest = 0;
    glyph_run<scaled> run(p, f, c, scale);
    for (std::size_t i = 0; i < text.size();) {
        const auto byte = static_cast<unsigned char>(text[i]);
        const char32_t ch = byte < 0x80 ? (++i, byte) : decode(text, i);  // ASCII, the usual case, inline
        if (ch == '\n') {
            run.draw();
            widest = std::max(widest, pen - x);
            pen = x;
            y += line_height;
            visible = on_rows();
            continue;
        }
        if (visible && pen < t.width && pen + advance > 0) {
            const int glyph = f.glyph_index(ch);
            if (pen >= 0 && pen <= run_last) {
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

}  // namespace

int draw_text(painter& p, const font& f, int x, int y, std::string_view text, colour c, int scale)
{
    scale = std::clamp(scale, 1, max_scale);
    return scale == 1 ? draw_lines<false>(p, f, x, y, text, c, 1) : draw_lines<true>(p, f, x, y, text, c, scale);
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
