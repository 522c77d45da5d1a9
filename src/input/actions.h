// The game actions every input source maps into, and the fixed-size command
// that carries one simulation tick's worth of them into the simulation.
//
// Sources (evdev, hidapi, libusb, GPIO, terminal keys, scripts) set these;
// the simulation reads only a tick_command, so live play and replay cannot
// differ (the command is recorded and the re-read copy is what is consumed).
#pragma once

#include <cstdint>

namespace input {

// Digital actions: one bit each in tick_command::buttons.
enum class action : std::uint8_t {
    thrust_up,
    thrust_down,
    thrust_left,
    thrust_right,
    rotate_left,
    rotate_right,
    fire,
    pause,
    view,        // next view (present slice, past cone, future cone, ...)
    projection,  // next projection (Poincare, Klein, ...)
    menu_up,
    menu_down,
    menu_left,
    menu_right,
    menu_ok,
    menu_back,
    start,
    coin,
    quit,
    count
};

inline constexpr std::uint32_t bit(action a) { return 1u << static_cast<unsigned>(a); }

// One tick of input. The analogue stick is quantised to -32767..32767 so a
// recorded command replays bit for bit.
struct tick_command {
    std::int16_t stick_x = 0;  // right positive
    std::int16_t stick_y = 0;  // up positive
    std::uint32_t buttons = 0;

    bool held(action a) const { return (buttons & bit(a)) != 0; }
};

}  // namespace input
