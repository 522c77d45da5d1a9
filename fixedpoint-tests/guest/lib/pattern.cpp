// The known picture of the device tests.
#include "pattern.h"

namespace guest {

namespace {

unsigned truncate(std::uint8_t v, int length) { return static_cast<unsigned>(v) >> (8 - length); }

// Widens a length-bit value to 8 bits by repeating it from the top down (v5 -> v5<<3 | v5>>2),
// so full scale stays full scale.
std::uint8_t widen(unsigned v, int length) {
    unsigned out = 0;
    for (int shift = 8 - length; shift > -length; shift -= length) out |= shift >= 0 ? v << shift : v >> -shift;
    return static_cast<std::uint8_t>(out & 0xff);
}

}  // namespace

std::string layout_name(const pixel_layout& layout) {
    auto same = [&](const pixel_layout& o) {
        return layout.bits_per_pixel == o.bits_per_pixel && layout.red_offset == o.red_offset &&
               layout.red_length == o.red_length && layout.green_offset == o.green_offset &&
               layout.green_length == o.green_length && layout.blue_offset == o.blue_offset &&
               layout.blue_length == o.blue_length;
    };
    if (same(xrgb8888)) return "xrgb8888";
    if (same(rgb565)) return "rgb565";
    return "";
}

bool layout_from_name(const std::string& name, pixel_layout& out) {
    if (name == "xrgb8888") {
        out = xrgb8888;
        return true;
    }
    if (name == "rgb565") {
        out = rgb565;
        return true;
    }
    return false;
}

rgb pattern(int x, int y, std::uint32_t seed) {
    if (x < 32 && y < 32) return {255, 255, 255};
    const auto r = static_cast<std::uint8_t>((x * 3 + seed * 17) & 0xff);
    const auto g = static_cast<std::uint8_t>((y * 5 + seed * 29) & 0xff);
    const auto b = static_cast<std::uint8_t>(((x ^ y) * 7 + seed * 41) & 0xff);
    return {r, g, b};
}

std::uint32_t pack(rgb c, const pixel_layout& l) {
    return truncate(c.r, l.red_length) << l.red_offset | truncate(c.g, l.green_length) << l.green_offset |
           truncate(c.b, l.blue_length) << l.blue_offset;
}

rgb shown(rgb c, const pixel_layout& l) {
    return {widen(truncate(c.r, l.red_length), l.red_length), widen(truncate(c.g, l.green_length), l.green_length),
            widen(truncate(c.b, l.blue_length), l.blue_length)};
}

}  // namespace guest
