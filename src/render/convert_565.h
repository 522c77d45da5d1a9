// The unrotated 16-bit output row (RGB565 or BGR565, dithered or not), the
// hot loop of every 16-bit screen: see convert_565.cpp.
#pragma once

#include <cstdint>

namespace render::detail {

// Converts `width` pixels of s into 16-bit pixels at d. threshold[k] is the
// quantisation threshold plus one of the pixels with x % 4 == k (the row of
// the Bayer matrix, or 128 for plain rounding): channel v becomes
// floor((v * max + threshold - 1) / 255). With `clear`, every pixel of s is
// set to *clear once read.
void row_565(std::uint32_t* s, int width, std::uint8_t* d, const std::uint16_t threshold[4], bool red_high,
             const std::uint32_t* clear);

}  // namespace render::detail
