// Axis normalisation and hat conversion for the pad decoders.
#include "input/pad.h"

#include <algorithm>
#include <cstdlib>

namespace input {

void joystick_state::set_button(int i, bool down)
{
    if (i < 0 || i >= max_buttons) return;
    if (down)
        buttons |= 1u << i;
    else
        buttons &= ~(1u << i);
}

std::int16_t normalise_axis(std::int32_t value, const axis_range& range)
{
    if (range.max <= range.min) return 0;
    // Twice the offset from the centre, in 64 bits, so odd spans stay exact.
    std::int64_t span = std::int64_t{range.max} - range.min;
    std::int64_t twice = 2 * (std::int64_t{value} - range.min) - span;
    std::int64_t flat = 2 * std::int64_t{std::max(range.flat, 0)};
    std::int64_t magnitude = twice < 0 ? -twice : twice;
    if (magnitude <= flat) return 0;
    if (flat >= span) return 0;
    std::int64_t scaled = (magnitude - flat) * 32767 / (span - flat);
    scaled = std::min<std::int64_t>(scaled, 32767);
    return static_cast<std::int16_t>(twice < 0 ? -scaled : scaled);
}

std::uint8_t hat_from_direction(int direction)
{
    static constexpr std::uint8_t table[8] = {
        hat_up, hat_up | hat_right, hat_right, hat_right | hat_down,
        hat_down, hat_down | hat_left, hat_left, hat_left | hat_up,
    };
    return direction >= 0 && direction < 8 ? table[direction] : 0;
}

std::uint8_t hat_from_axes(int x, int y)
{
    std::uint8_t hat = 0;
    if (x < 0) hat |= hat_left;
    if (x > 0) hat |= hat_right;
    if (y < 0) hat |= hat_up;
    if (y > 0) hat |= hat_down;
    return hat;
}

}  // namespace input
