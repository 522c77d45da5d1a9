// PSF2/PSF1 parsing with every length checked against the file before use.
#include "render/font.h"

#include <algorithm>

namespace render {

namespace {

constexpr unsigned char psf2_magic[4] = {0x72, 0xb5, 0x4a, 0x86};
constexpr unsigned char psf1_magic[2] = {0x36, 0x04};
constexpr std::uint32_t psf2_has_unicode = 1;
constexpr int max_glyph_side = 64;
constexpr std::uint32_t max_glyphs = 65536;

std::uint32_t le32(std::span<const unsigned char> b, std::size_t at)
{
    return std::uint32_t{b[at]} | std::uint32_t{b[at + 1]} << 8 | std::uint32_t{b[at + 2]} << 16 | std::uint32_t{b[at + 3]} << 24;
}

// Decodes one UTF-8 sequence at b[i]; returns false on malformed input.
bool next_utf8(std::span<const unsigned char> b, std::size_t& i, char32_t& out)
{
    const unsigned char c = b[i];
    int extra = c < 0x80 ? 0 : (c & 0xe0) == 0xc0 ? 1 : (c & 0xf0) == 0xe0 ? 2 : (c & 0xf8) == 0xf0 ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= b.size())
        return false;
    char32_t v = extra == 0 ? c : c & (0x3f >> extra);
    for (int k = 1; k <= extra; ++k) {
        if ((b[i + k] & 0xc0) != 0x80)
            return false;
        v = v << 6 | (b[i + k] & 0x3f);
    }
    i += static_cast<std::size_t>(extra) + 1;
    out = v;
    return true;
}

// The byte with its bits in the opposite order (swapped nibbles, then pairs,
// then neighbours).
std::uint8_t reversed(std::uint8_t b)
{
    unsigned v = b;
    v = (v & 0xf0u) >> 4 | (v & 0x0fu) << 4;
    v = (v & 0xccu) >> 2 | (v & 0x33u) << 2;
    v = (v & 0xaau) >> 1 | (v & 0x55u) << 1;
    return static_cast<std::uint8_t>(v);
}

}  // namespace

bool font::parse_psf(std::span<const unsigned char> bytes, font& out, std::string& error)
{
    font f;
    bool ok;
    if (bytes.size() >= 4 && std::equal(psf2_magic, psf2_magic + 4, bytes.begin()))
        ok = f.parse_psf2(bytes, error);
    else if (bytes.size() >= 2 && std::equal(psf1_magic, psf1_magic + 2, bytes.begin()))
        ok = f.parse_psf1(bytes, error);
    else {
        error = "not a PSF font (bad magic number)";
        ok = false;
    }
    if (!ok)
        return false;
    f.index_unicode();
    f.index_rows();
    out = std::move(f);
    return true;
}

bool font::parse_psf2(std::span<const unsigned char> b, std::string& error)
{
    if (b.size() < 32) {
        error = "PSF2 header truncated";
        return false;
    }
    const std::uint32_t header = le32(b, 8), flags = le32(b, 12), count = le32(b, 16), size = le32(b, 20);
    const std::uint32_t height = le32(b, 24), width = le32(b, 28);
    if (header < 32 || header > b.size()) {
        error = "PSF2 header size " + std::to_string(header) + " out of range";
        return false;
    }
    if (width == 0 || height == 0 || width > max_glyph_side || height > max_glyph_side) {
        error = "PSF2 glyph size " + std::to_string(width) + "x" + std::to_string(height) + " out of range";
        return false;
    }
    if (size != height * ((width + 7) / 8)) {
        error = "PSF2 glyph byte count " + std::to_string(size) + " does not match " + std::to_string(width) + "x" +
                std::to_string(height);
        return false;
    }
    if (count == 0 || count > max_glyphs || std::uint64_t{count} * size > b.size() - header) {
        error = "PSF2 glyph table of " + std::to_string(count) + " glyphs runs past the end of the file";
        return false;
    }
    width_ = static_cast<int>(width);
    height_ = static_cast<int>(height);
    count_ = static_cast<int>(count);
    glyph_bytes_ = size;
    bitmaps_.assign(b.begin() + header, b.begin() + header + static_cast<std::ptrdiff_t>(count * size));
    if (!(flags & psf2_has_unicode))
        return true;
    // Per glyph: UTF-8 code points, 0xFE-prefixed sequences (ignored), 0xFF.
    std::size_t i = header + std::size_t{count} * size;
    for (std::uint32_t g = 0; g < count; ++g) {
        bool in_sequence = false;
        for (;;) {
            if (i >= b.size()) {
                error = "PSF2 Unicode table truncated at glyph " + std::to_string(g);
                return false;
            }
            if (b[i] == 0xff) {
                ++i;
                break;
            }
            if (b[i] == 0xfe) {
                in_sequence = true;
                ++i;
                continue;
            }
            char32_t c;
            if (!next_utf8(b, i, c)) {
                error = "PSF2 Unicode table has malformed UTF-8 at byte " + std::to_string(i);
                return false;
            }
            if (!in_sequence)
                unicode_.push_back({c, static_cast<std::uint16_t>(g)});
        }
    }
    return true;
}

bool font::parse_psf1(std::span<const unsigned char> b, std::string& error)
{
    if (b.size() < 4) {
        error = "PSF1 header truncated";
        return false;
    }
    const unsigned mode = b[2], height = b[3];
    const std::uint32_t count = (mode & 1) ? 512 : 256;
    if (height == 0 || height > max_glyph_side || 4 + std::size_t{count} * height > b.size()) {
        error = "PSF1 glyph table runs past the end of the file";
        return false;
    }
    width_ = 8;
    height_ = static_cast<int>(height);
    count_ = static_cast<int>(count);
    glyph_bytes_ = height;
    bitmaps_.assign(b.begin() + 4, b.begin() + 4 + static_cast<std::ptrdiff_t>(count * height));
    if (!(mode & 2))
        return true;
    // Per glyph: little-endian UCS-2 values, 0xFFFE starts a sequence, 0xFFFF ends.
    std::size_t i = 4 + std::size_t{count} * height;
    for (std::uint32_t g = 0; g < count; ++g) {
        bool in_sequence = false;
        for (;;) {
            if (i + 1 >= b.size()) {
                error = "PSF1 Unicode table truncated at glyph " + std::to_string(g);
                return false;
            }
            const unsigned v = b[i] | b[i + 1] << 8;
            i += 2;
            if (v == 0xffff)
                break;
            if (v == 0xfffe)
                in_sequence = true;
            else if (!in_sequence)
                unicode_.push_back({v, static_cast<std::uint16_t>(g)});
        }
    }
    return true;
}

void font::index_unicode()
{
    std::stable_sort(unicode_.begin(), unicode_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    latin_.assign(256, -1);
    for (char32_t c = 0; c < 256; ++c) {
        if (unicode_.empty()) {
            if (static_cast<int>(c) < count_)
                latin_[c] = static_cast<std::int32_t>(c);
            continue;
        }
        auto it = std::lower_bound(unicode_.begin(), unicode_.end(), c, [](const auto& e, char32_t v) { return e.first < v; });
        if (it != unicode_.end() && it->first == c)
            latin_[c] = it->second;
    }
}

// The glyph rows with the low bit leftmost (the bitmaps have the top bit of
// each byte leftmost) and the span of rows holding ink; padding bits past
// the width are no ink.
void font::index_rows()
{
    const int stride = row_bytes();
    rows_.assign(static_cast<std::size_t>(count_) * static_cast<std::size_t>(height_), 0);
    ink_.assign(static_cast<std::size_t>(count_), {0, 0});
    for (int g = 0; g < count_; ++g) {
        const std::uint8_t* bits = glyph(g);
        std::uint64_t* rows = rows_.data() + static_cast<std::size_t>(g) * static_cast<std::size_t>(height_);
        int first = height_, last = 0;
        for (int y = 0; y < height_; ++y) {
            for (int i = 0; i < stride; ++i)
                rows[y] |= std::uint64_t{reversed(bits[y * stride + i])} << (8 * i);
            if (width_ < 64)
                rows[y] &= (std::uint64_t{1} << width_) - 1;
            if (rows[y]) {
                first = std::min(first, y);
                last = y + 1;
            }
        }
        ink_[static_cast<std::size_t>(g)] = first < last ? std::pair{first, last} : std::pair{0, 0};
    }
}

int font::lookup_glyph(char32_t c) const
{
    std::int32_t g = -1;
    if (c < 256) {
        g = latin_[c];
    } else if (!unicode_.empty()) {
        auto it = std::lower_bound(unicode_.begin(), unicode_.end(), c, [](const auto& e, char32_t v) { return e.first < v; });
        if (it != unicode_.end() && it->first == c)
            g = it->second;
    } else if (c < static_cast<char32_t>(count_)) {
        g = static_cast<std::int32_t>(c);
    }
    if (g < 0)
        g = latin_['?'] >= 0 ? latin_['?'] : 0;
    return g;
}

const font& builtin_font()
{
    static const font f = [] {
        font parsed;
        std::string error;
        font::parse_psf(builtin_font_bytes(), parsed, error);
        return parsed;
    }();
    return f;
}

}  // namespace render
