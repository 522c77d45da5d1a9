// Numbers of the Linux input event ABI (linux/input-event-codes.h) that the
// decoders need, written out so src/ includes no kernel header. They are a
// stable ABI: the kernel never renumbers them.
#pragma once

#include <cstdint>

namespace input::ev {

inline constexpr std::uint16_t syn = 0x00, key = 0x01, rel = 0x02, abs = 0x03, msc = 0x04;
inline constexpr std::uint16_t syn_report = 0, syn_dropped = 3;

inline constexpr int key_max = 0x2ff;
inline constexpr int key_count = key_max + 1;
inline constexpr int abs_max = 0x3f;
inline constexpr int abs_count = abs_max + 1;

inline constexpr int btn_misc = 0x100;
inline constexpr int btn_mouse = 0x110;
inline constexpr int btn_joystick = 0x120;
inline constexpr int btn_gamepad = 0x130;  // BTN_SOUTH
inline constexpr int btn_digi = 0x140;
inline constexpr int btn_touch = 0x14a;
inline constexpr int btn_dpad_up = 0x220, btn_dpad_down = 0x221, btn_dpad_left = 0x222, btn_dpad_right = 0x223;

inline constexpr int abs_x = 0x00, abs_y = 0x01;
inline constexpr int abs_hat0x = 0x10, abs_hat3y = 0x17;
inline constexpr int abs_mt_slot = 0x2f;

inline constexpr int key_esc = 1, key_q = 16, key_p = 25, key_a = 30, key_z = 44, key_space = 57;
inline constexpr int key_enter = 28;
inline constexpr int key_up = 103, key_left = 105, key_right = 106, key_down = 108;

}  // namespace input::ev
