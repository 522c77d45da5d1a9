// Bitmap fonts in the PSF formats of the Linux console (/usr/share/consolefonts):
// PSF2 (any glyph width) and the older PSF1 (8 pixels wide), with their
// Unicode tables. One font, Terminus Bold 10x20, is compiled in.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace render {

class painter;
struct colour;

class font {
public:
    int width() const { return width_; }
    int height() const { return height_; }
    int glyph_count() const { return count_; }

    // The glyph showing code point c: through the Unicode table when the
    // font has one, else glyph c itself; '?' (or glyph 0) when missing.
    // Latin-1 with a glyph of its own is one lookup, inline (text is mostly that).
    int glyph_index(char32_t c) const { return c < 256 && latin_[c] >= 0 ? latin_[c] : lookup_glyph(c); }
    // Row-major bitmap, row_bytes() bytes per row, most significant bit left.
    const std::uint8_t* glyph(int index) const { return bitmaps_.data() + static_cast<std::size_t>(index) * glyph_bytes_; }
    int row_bytes() const { return (width_ + 7) / 8; }
    // The rows [first, last) of a glyph that hold any ink.
    std::pair<int, int> ink_rows(int index) const { return ink_[static_cast<std::size_t>(index)]; }
    // The glyph's height() rows as text draws them: bit k of a row is the
    // pixel k columns from the left (the low bit leftmost, so a row placed n
    // pixels right is the row << n), bits past the width zero.
    const std::uint64_t* glyph_rows(int index) const
    {
        return rows_.data() + static_cast<std::size_t>(index) * static_cast<std::size_t>(height_);
    }

    // Parses PSF2 or PSF1 bytes. On malformed input returns false, leaves
    // `out` untouched and sets `error` to one line saying what is wrong
    // (the caller prefixes where it came from).
    static bool parse_psf(std::span<const unsigned char> bytes, font& out, std::string& error);

private:
    bool parse_psf2(std::span<const unsigned char> bytes, std::string& error);
    bool parse_psf1(std::span<const unsigned char> bytes, std::string& error);
    int lookup_glyph(char32_t c) const;  // glyph_index past the inline case
    void index_unicode();
    void index_rows();

    int width_ = 0;
    int height_ = 0;
    int count_ = 0;
    std::size_t glyph_bytes_ = 0;
    std::vector<std::uint8_t> bitmaps_;
    std::vector<std::uint64_t> rows_;  // glyph_rows of every glyph
    std::vector<std::pair<int, int>> ink_;
    std::vector<std::pair<char32_t, std::uint16_t>> unicode_;  // sorted by code point
    std::vector<std::int32_t> latin_;                          // glyph of U+0000..U+00FF, -1 if none
};

// The compiled-in font (parsed once, on first use).
const font& builtin_font();
std::span<const unsigned char> builtin_font_bytes();

// Draws UTF-8 `text` with its top-left corner at pixel (x, y), each font
// pixel as a scale x scale block (scale clamped to 1..256); '\n' starts a new line. Malformed UTF-8
// shows as the replacement glyph. Returns the width of the widest line.
int draw_text(painter& p, const font& f, int x, int y, std::string_view text, colour c, int scale = 1);

// Width and height in pixels that draw_text would cover.
std::pair<int, int> text_extent(const font& f, std::string_view text, int scale = 1);

}  // namespace render
