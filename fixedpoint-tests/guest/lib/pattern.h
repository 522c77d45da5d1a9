// The known picture the device tests write to a screen, and what the screen must then show.
//
// Shared by the guest programs (which write it) and the host checker (which compares QEMU's
// screendump with it), so both sides derive the same pixels from (x, y, seed) alone.
#pragma once

#include <cstdint>
#include <string>

namespace guest {

struct rgb {
    std::uint8_t r, g, b;
    bool operator==(const rgb&) const = default;
};

// A packed true-colour pixel format as fbdev describes it (bitfield offset and length per
// channel); DRM's XRGB8888 is {32, 16/8, 8/8, 0/8}.
struct pixel_layout {
    int bits_per_pixel;
    int red_offset, red_length;
    int green_offset, green_length;
    int blue_offset, blue_length;
};

inline constexpr pixel_layout xrgb8888{32, 16, 8, 8, 8, 0, 8};
inline constexpr pixel_layout rgb565{16, 11, 5, 5, 6, 0, 5};

// Name used on the host/guest line protocol: "xrgb8888", "rgb565"; empty when neither.
std::string layout_name(const pixel_layout& layout);
// Inverse of layout_name; false when the name is unknown.
bool layout_from_name(const std::string& name, pixel_layout& out);

// The test picture: smooth ramps that make every channel bit toggle across the screen, an
// XOR texture that differs between neighbours, and a white 32x32 square at the top left
// so a shifted or mirrored picture cannot pass.
rgb pattern(int x, int y, std::uint32_t seed);

// The pixel value of c in layout (each channel truncated to its length).
std::uint32_t pack(rgb c, const pixel_layout& layout);

// What a display shows for pack(c, layout): each truncated channel widened back to 8 bits by
// repeating its top bits (v5 -> v5<<3 | v5>>2), which is how QEMU's pixman converts.
rgb shown(rgb c, const pixel_layout& layout);

}  // namespace guest
