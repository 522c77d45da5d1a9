// HID report descriptor parser: turns the item stream a device sends about
// itself into the list of input fields (where each usage sits in a report).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace input {

inline constexpr std::uint16_t usage_page_desktop = 0x01;
inline constexpr std::uint16_t usage_page_button = 0x09;
inline constexpr std::uint16_t usage_gamepad = 0x05;
inline constexpr std::uint16_t usage_joystick = 0x04;
inline constexpr std::uint16_t usage_x = 0x30;  // X, Y, Z, Rx, Ry, Rz follow
inline constexpr std::uint16_t usage_hat = 0x39;

// One variable input field. Bit offsets count from the first byte after the
// report ID (or from byte 0 when the device uses no report IDs).
struct hid_field {
    std::uint8_t report_id = 0;
    std::uint16_t usage_page = 0;
    std::uint16_t usage = 0;
    std::uint32_t bit_offset = 0;
    std::uint8_t bit_size = 0;
    std::int32_t logical_min = 0;
    std::int32_t logical_max = 0;
    bool null_state = false;  // a value outside the logical range means "none" (hats)
};

struct hid_layout {
    std::vector<hid_field> inputs;
    bool uses_report_ids = false;
    bool gamepad = false;                    // an application collection Game Pad or Joystick
    std::uint32_t input_bits[256] = {};      // input report length in bits, per report ID
};

// Parses a report descriptor. On malformed input returns false and sets
// `error` to one line naming the item and its byte offset. Limits (stated,
// so a hostile descriptor cannot grow without bound): 4096 bytes of
// descriptor, 1024 fields, 8 push levels, 16 collection levels, reports of
// at most 8192 bits.
bool parse_hid_descriptor(std::span<const std::uint8_t> bytes, hid_layout& out, std::string& error);

// Reads field f from a report (report[0] is the report ID when the layout
// uses IDs). Returns false when the report is too short for the field.
bool read_hid_field(std::span<const std::uint8_t> report, const hid_layout& layout, const hid_field& f,
                    std::int32_t& value);

}  // namespace input
