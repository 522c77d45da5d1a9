// Pixels set where a row of bits says so: the hot loop of bitmap text
// (painter::fill_bits), see fill_bits.cpp.
#pragma once

#include <cstdint>

namespace render::detail {

// A bit row: bit k is bit k % 8 of byte k / 8, the pixel k columns right of
// the row's first pixel (the low bit leftmost).
//
// Sets p[k] = rgb for every k < length whose bit is one. Reads the
// (length + 7) / 8 bytes of `bits` only, ignores bits past `length` and
// writes no other pixel.
void fill_bit_row(std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb);

// The loops fill_bit_row chooses from, once per process: AVX-512 or AVX2
// masked stores on x86-64 when the processor has them, else the portable
// loop (the only one elsewhere). Named so that the tests can run each of
// those has_bit_loop reports (another would be an illegal instruction).
enum class bit_loop { portable, avx2, avx512 };
bool has_bit_loop(bit_loop loop);
void fill_bit_row(bit_loop loop, std::uint32_t* p, const std::uint8_t* bits, int length, std::uint32_t rgb);

}  // namespace render::detail
