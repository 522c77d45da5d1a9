// HID report descriptors of the gamepads the hidraw tests impersonate through uhid.
#pragma once

#include <cstdint>
#include <vector>

namespace guest {

// Sony DualShock 4, second revision (USB 054c:09cc): input report 0x01 of 64 bytes = id, LX, LY, RX, RY, hat (low nibble) +
// 14 buttons + 6-bit counter, L2, R2, 54 vendor bytes; output report 0x05; feature reports.
// 507 bytes, as the device sends it.
std::vector<std::uint8_t> dualshock4_descriptor();

// A plain gamepad without report IDs: 8 buttons in one byte, then X and Y as signed bytes.
std::vector<std::uint8_t> generic_gamepad_descriptor();

}  // namespace guest
