// Little-endian byte encoding for the binary files (replays): fixed-width
// integers, LEB128 varints, zigzag for signed values, length-prefixed
// strings, and CRC-32. The reader never reads past its input; its first
// failure is kept with the byte position where it happened.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace shell {

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as in zip and PNG.
std::uint32_t crc32(std::string_view bytes);

class byte_writer {
public:
    void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
    void u16(std::uint16_t v) { fixed(v, 2); }
    void u32(std::uint32_t v) { fixed(v, 4); }
    void u64(std::uint64_t v) { fixed(v, 8); }
    void varint(std::uint64_t v);
    void zigzag(std::int64_t v) { varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63)); }
    void string(std::string_view s);
    void raw(std::string_view s) { out_.append(s); }
    const std::string& bytes() const { return out_; }

private:
    void fixed(std::uint64_t v, int size);
    std::string out_;
};

class byte_reader {
public:
    explicit byte_reader(std::string_view data) : data_(data) {}

    // Each getter returns false (and leaves `v` alone) once anything has
    // failed; `what` names the field in the error message.
    bool u16(std::uint16_t& v, const char* what);
    bool u32(std::uint32_t& v, const char* what);
    bool u64(std::uint64_t& v, const char* what);
    // A varint that must lie in min..max.
    bool varint(std::uint64_t& v, std::uint64_t min, std::uint64_t max, const char* what);
    bool zigzag(std::int64_t& v, std::int64_t min, std::int64_t max, const char* what);
    bool string(std::string& s, std::size_t max_size, const char* what);
    bool raw(std::string_view& s, std::size_t size, const char* what);
    // Records a failure at the current position (or at `pos`).
    bool fail(const std::string& reason) { return fail_at(pos_, reason); }
    bool fail_at(std::size_t pos, const std::string& reason);

    bool ok() const { return error_.empty(); }
    std::size_t pos() const { return pos_; }
    std::size_t remaining() const { return data_.size() - pos_; }
    std::size_t error_pos() const { return error_pos_; }
    const std::string& error() const { return error_; }

private:
    bool fixed(std::uint64_t& v, int size, const char* what);

    std::string_view data_;
    std::size_t pos_ = 0;
    std::size_t error_pos_ = 0;
    std::string error_;
};

}  // namespace shell
