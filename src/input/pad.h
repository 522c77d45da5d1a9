// Joystick and gamepad states shared by every pad decoder: the raw joystick
// (numbered axes, buttons and hats, as SDL and the kernel number them) and
// the named gamepad it becomes through a GameControllerDB mapping.
#pragma once

#include <array>
#include <cstdint>

namespace input {

inline constexpr int max_axes = 16;
inline constexpr int max_buttons = 32;
inline constexpr int max_hats = 4;

// SDL hat bits: a hat value is the OR of the directions held.
inline constexpr std::uint8_t hat_up = 1, hat_right = 2, hat_down = 4, hat_left = 8;

// A raw joystick. Axes are normalised to -32767..32767 (SDL's range; a
// trigger at rest reads -32767). Index order follows SDL on Linux: axes and
// buttons in kernel code order, so one GameControllerDB line serves evdev and
// the HID decoders alike.
struct joystick_state {
    std::array<std::int16_t, max_axes> axes{};
    std::uint32_t buttons = 0;  // bit i = button i
    std::array<std::uint8_t, max_hats> hats{};
    std::uint8_t naxes = 0;
    std::uint8_t nbuttons = 0;
    std::uint8_t nhats = 0;

    bool button(int i) const { return i >= 0 && i < max_buttons && (buttons >> i & 1u) != 0; }
    void set_button(int i, bool down);
};

enum class pad_button : std::uint8_t {
    a, b, x, y, back, guide, start, leftstick, rightstick,
    leftshoulder, rightshoulder, dpup, dpdown, dpleft, dpright, misc1,
    count
};
enum class pad_axis : std::uint8_t { leftx, lefty, rightx, righty, lefttrigger, righttrigger, count };

inline constexpr int pad_button_count = static_cast<int>(pad_button::count);
inline constexpr int pad_axis_count = static_cast<int>(pad_axis::count);

// A named gamepad. Sticks -32767..32767 with y positive downwards (SDL's
// convention), triggers 0..32767.
struct gamepad_state {
    std::uint32_t buttons = 0;  // bit per pad_button
    std::array<std::int16_t, pad_axis_count> axes{};

    bool held(pad_button b) const { return (buttons >> static_cast<unsigned>(b) & 1u) != 0; }
    std::int16_t axis(pad_axis a) const { return axes[static_cast<unsigned>(a)]; }
};

// What an absolute axis reports about itself (EVIOCGABS, or a HID logical
// range): values within `flat` of the centre read as 0; changes smaller than
// `fuzz` are noise.
struct axis_range {
    std::int32_t min = 0;
    std::int32_t max = 0;
    std::int32_t flat = 0;
    std::int32_t fuzz = 0;
};

// Maps value in [min, max] linearly onto -32767..32767 around the centre
// (min+max)/2, with |value - centre| <= flat reading exactly 0 and the range
// beyond the flat zone rescaled so full deflection still reaches +-32767.
// A degenerate range (max <= min) reads 0.
std::int16_t normalise_axis(std::int32_t value, const axis_range& range);

// Hat from a direction 0..7 clockwise from up (HID hat switches); anything
// else is centred.
std::uint8_t hat_from_direction(int direction);

// Hat from two axes, each -1, 0 or +1 (ABS_HAT0X/Y; y positive down).
std::uint8_t hat_from_axes(int x, int y);

}  // namespace input
