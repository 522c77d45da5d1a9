// The renderer's one fixed-point type: 26.6 sub-pixel coordinates.
//
// Format: a signed 32-bit raw value holding value * 64 (6 fraction bits, a
// sub-pixel step of 1/64 px).
//
// Overflow rule: every fixed value lies in [-limit, +limit] raw with
// limit = 2^30 - 1 (about +-16.7 million pixels, beyond the 10^7 px the
// Poincare projection produces near the rim). All constructors and the
// arithmetic below saturate to that range, so
//   * the difference of two values always fits in int32 (|a - b| < 2^31),
//   * the product of two differences fits in int64 (< 2^62),
// which is what the clipper relies on: every intermediate product is
// computed in 64 bits and never overflows. Conversions are explicit only.
#pragma once

#include <cmath>
#include <cstdint>

namespace render {

struct fixed {
    static constexpr int frac_bits = 6;
    static constexpr std::int32_t one = 1 << frac_bits;
    static constexpr std::int32_t limit = (1 << 30) - 1;

    std::int32_t raw = 0;

    static constexpr fixed saturate(std::int64_t v)
    {
        return fixed{static_cast<std::int32_t>(v > limit ? limit : v < -limit ? -limit : v)};
    }
    static constexpr fixed from_raw(std::int64_t v) { return saturate(v); }
    static constexpr fixed from_int(std::int64_t v) { return saturate(v * one); }
    // Rounds to the nearest 1/64; NaN becomes 0, infinities saturate.
    static fixed from_double(double v)
    {
        if (std::isnan(v))
            return fixed{0};
        const double scaled = std::nearbyint(v * one);
        if (scaled >= limit)
            return fixed{limit};
        if (scaled <= -limit)
            return fixed{-limit};
        return fixed{static_cast<std::int32_t>(scaled)};
    }

    constexpr double to_double() const { return static_cast<double>(raw) / one; }
    // Floor to whole pixels (arithmetic shift floors for negatives).
    constexpr std::int32_t floor_int() const { return raw >> frac_bits; }

    friend constexpr fixed operator+(fixed a, fixed b) { return saturate(std::int64_t{a.raw} + b.raw); }
    friend constexpr fixed operator-(fixed a, fixed b) { return saturate(std::int64_t{a.raw} - b.raw); }
    friend constexpr fixed operator-(fixed a) { return fixed{-a.raw}; }
    // Product rounded to nearest, in 64 bits.
    friend constexpr fixed operator*(fixed a, fixed b)
    {
        return saturate((std::int64_t{a.raw} * b.raw + (one / 2)) >> frac_bits);
    }
    friend constexpr bool operator==(fixed a, fixed b) = default;
    friend constexpr auto operator<=>(fixed a, fixed b) = default;
};

// A sub-pixel position on the canvas; pixel (i, j) covers [i, i+1) x [j, j+1).
struct point {
    fixed x, y;
};

inline point pt(double x, double y) { return {fixed::from_double(x), fixed::from_double(y)}; }

}  // namespace render
