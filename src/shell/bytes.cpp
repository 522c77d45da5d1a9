// Byte encoding and bounded decoding (see bytes.h).
#include "shell/bytes.h"

#include <array>

namespace shell {
namespace {

constexpr std::array<std::uint32_t, 256> crc_table()
{
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        table[i] = c;
    }
    return table;
}

constexpr auto crc_lookup = crc_table();

}  // namespace

std::uint32_t crc32(std::string_view bytes)
{
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) c = crc_lookup[(c ^ b) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

void byte_writer::fixed(std::uint64_t v, int size)
{
    for (int i = 0; i < size; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
}

void byte_writer::varint(std::uint64_t v)
{
    while (v >= 0x80) {
        u8(static_cast<std::uint8_t>(v | 0x80));
        v >>= 7;
    }
    u8(static_cast<std::uint8_t>(v));
}

void byte_writer::string(std::string_view s)
{
    varint(s.size());
    raw(s);
}

bool byte_reader::fail_at(std::size_t pos, const std::string& reason)
{
    if (ok()) {
        error_pos_ = pos;
        error_ = reason;
    }
    return false;
}

bool byte_reader::fixed(std::uint64_t& v, int size, const char* what)
{
    if (!ok()) return false;
    if (remaining() < static_cast<std::size_t>(size)) return fail(std::string("file ends inside the ") + what);
    std::uint64_t x = 0;
    for (int i = 0; i < size; ++i) x |= static_cast<std::uint64_t>(static_cast<unsigned char>(data_[pos_ + i])) << (8 * i);
    pos_ += static_cast<std::size_t>(size);
    v = x;
    return true;
}

bool byte_reader::u16(std::uint16_t& v, const char* what)
{
    std::uint64_t x = 0;
    if (!fixed(x, 2, what)) return false;
    v = static_cast<std::uint16_t>(x);
    return true;
}

bool byte_reader::u32(std::uint32_t& v, const char* what)
{
    std::uint64_t x = 0;
    if (!fixed(x, 4, what)) return false;
    v = static_cast<std::uint32_t>(x);
    return true;
}

bool byte_reader::u64(std::uint64_t& v, const char* what) { return fixed(v, 8, what); }

// A varint is at most 10 bytes; an over-long or non-minimal encoding is an
// error so that each value has exactly one encoding.
bool byte_reader::varint(std::uint64_t& v, std::uint64_t min, std::uint64_t max, const char* what)
{
    if (!ok()) return false;
    std::size_t start = pos_;
    std::uint64_t x = 0;
    for (int shift = 0;; shift += 7) {
        if (remaining() == 0) return fail(std::string("file ends inside the ") + what);
        auto b = static_cast<unsigned char>(data_[pos_++]);
        if (shift == 63 && b > 1) return fail_at(start, std::string("the ") + what + " overflows 64 bits");
        x |= static_cast<std::uint64_t>(b & 0x7f) << shift;
        if (!(b & 0x80)) {
            if (b == 0 && shift > 0) return fail_at(start, std::string("the ") + what + " is not minimally encoded");
            break;
        }
    }
    if (x < min || x > max)
        return fail_at(start, std::string("the ") + what + " " + std::to_string(x) + " is outside " +
                                  std::to_string(min) + ".." + std::to_string(max));
    v = x;
    return true;
}

bool byte_reader::zigzag(std::int64_t& v, std::int64_t min, std::int64_t max, const char* what)
{
    std::size_t start = pos_;
    std::uint64_t u = 0;
    if (!varint(u, 0, UINT64_MAX, what)) return false;
    auto x = static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1);
    if (x < min || x > max)
        return fail_at(start, std::string("the ") + what + " " + std::to_string(x) + " is outside " +
                                  std::to_string(min) + ".." + std::to_string(max));
    v = x;
    return true;
}

bool byte_reader::string(std::string& s, std::size_t max_size, const char* what)
{
    std::uint64_t size = 0;
    std::string_view bytes;
    if (!varint(size, 0, max_size, what) || !raw(bytes, static_cast<std::size_t>(size), what)) return false;
    s.assign(bytes);
    return true;
}

bool byte_reader::raw(std::string_view& s, std::size_t size, const char* what)
{
    if (!ok()) return false;
    if (remaining() < size) return fail(std::string("file ends inside the ") + what);
    s = data_.substr(pos_, size);
    pos_ += size;
    return true;
}

}  // namespace shell
