// Decoders for the raw HID input reports of the pads read through hidapi
// (and the Xbox 360 protocol read through libusb), each producing the raw
// joystick layout the Linux kernel driver for that pad would give, so the
// same GameControllerDB line maps both paths.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "input/hid_descriptor.h"
#include "input/pad.h"

namespace input {

enum class pad_kind : std::uint8_t { dualshock4, dualsense, switch_pro, xbox360, generic_hid };

const char* pad_kind_name(pad_kind k);

// The pad a USB vendor/product pair names, or generic_hid.
pad_kind pad_kind_of(std::uint16_t vendor, std::uint16_t product);

// Each decoder returns false (with a one-line `error`) for a report it cannot
// read: wrong ID, too short. A report of another kind that the pad also sends
// (Switch Pro replies, for example) returns false with error "ignored".

// DualShock 4 over USB: report 0x01, 64 bytes.
bool decode_dualshock4(std::span<const std::uint8_t> report, joystick_state& out, std::string& error);

// DualSense over USB: report 0x01, 64 bytes.
bool decode_dualsense(std::span<const std::uint8_t> report, joystick_state& out, std::string& error);

// Switch Pro Controller standard full report 0x30 (12-bit sticks).
bool decode_switch_pro(std::span<const std::uint8_t> report, joystick_state& out, std::string& error);

// Wired Xbox 360 controller input message (type 0x00, 20 bytes).
bool decode_xbox360(std::span<const std::uint8_t> report, joystick_state& out, std::string& error);

// Any gamepad, through the layout read from its report descriptor: axes
// X, Y, Z, Rx, Ry, Rz, Slider, Dial, Wheel in that order (the kernel's
// ABS_X..ABS_WHEEL), buttons by usage number, hat switches as hats.
bool decode_generic(std::span<const std::uint8_t> report, const hid_layout& layout, joystick_state& out,
                    std::string& error);

}  // namespace input
