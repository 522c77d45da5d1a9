// The state hash recorded every N ticks in a replay: FNV-1a (64-bit) over
// the plain bytes of the simulated state, doubles by their bit patterns, so
// the first tick whose state differs by a single bit is found.
//
// Values are fed in a fixed byte order (little-endian), so the hash of a
// state is the same on every machine. A game feeds its state field by field
// (never a struct's raw memory, whose padding is undefined).
#pragma once

#include <bit>
#include <cstdint>
#include <string_view>

namespace shell {

class state_hash {
public:
    void add_bytes(const void* data, std::size_t size)
    {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) {
            h_ ^= p[i];
            h_ *= 0x100000001b3ull;
        }
    }
    void add(std::uint64_t v)
    {
        unsigned char bytes[8];
        for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(v >> (8 * i));
        add_bytes(bytes, 8);
    }
    void add(std::int64_t v) { add(static_cast<std::uint64_t>(v)); }
    void add(std::uint32_t v) { add(static_cast<std::uint64_t>(v)); }
    void add(std::int32_t v) { add(static_cast<std::int64_t>(v)); }
    void add(bool v) { add(static_cast<std::uint64_t>(v)); }
    // By bit pattern: -0.0 and 0.0 differ, as they may in later arithmetic.
    void add(double v) { add(std::bit_cast<std::uint64_t>(v)); }
    void add(std::string_view s)
    {
        add(static_cast<std::uint64_t>(s.size()));
        add_bytes(s.data(), s.size());
    }

    // FNV-1a's low bits mix poorly for short inputs; the splitmix64
    // finaliser spreads every input bit over the whole result.
    std::uint64_t value() const
    {
        std::uint64_t z = h_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }

private:
    std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace shell
