// Test fonts: PSF2 files made in memory (a 32-byte little-endian header:
// magic, version 0, header size 32, flags, glyph count, bytes per glyph,
// height, width; then the glyphs' rows of bits).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace psf2_support {

inline void put32(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        b[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(v >> (8 * i));
}

// The header and `count` blank glyphs of width x height pixels; flag 1 says
// a Unicode table follows the glyphs (the caller appends it).
inline std::vector<unsigned char> blank_font(std::uint32_t count, int width, int height, bool unicode_table)
{
    const auto size = static_cast<std::uint32_t>(height * ((width + 7) / 8));
    std::vector<unsigned char> b(32 + count * size, 0);
    const unsigned char magic[4] = {0x72, 0xb5, 0x4a, 0x86};
    std::copy(magic, magic + 4, b.begin());
    put32(b, 8, 32);
    put32(b, 12, unicode_table ? 1 : 0);
    put32(b, 16, count);
    put32(b, 20, size);
    put32(b, 24, static_cast<std::uint32_t>(height));
    put32(b, 28, static_cast<std::uint32_t>(width));
    return b;
}

}  // namespace psf2_support
