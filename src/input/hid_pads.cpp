// Report decoders for DualShock 4, DualSense, Switch Pro, Xbox 360 and
// descriptor-driven generic HID gamepads (see src/input/README.md).
#include "input/hid_pads.h"

#include <algorithm>
#include <cstdio>

namespace input {

namespace {

constexpr axis_range byte_axis{0, 255, 0, 0};

bool too_short(std::span<const std::uint8_t> r, std::size_t need, const char* pad, std::string& error)
{
    if (r.size() >= need) return false;
    char line[96];
    std::snprintf(line, sizeof line, "%s: report of %zu bytes, need %zu", pad, r.size(), need);
    error = line;
    return true;
}

bool wrong_id(std::span<const std::uint8_t> r, std::uint8_t id, const char* pad, std::string& error)
{
    if (!r.empty() && r[0] == id) return false;
    char line[96];
    std::snprintf(line, sizeof line, "%s: report ID 0x%02x is not input report 0x%02x", pad, r.empty() ? 0 : r[0], id);
    error = line;
    return true;
}

// The kernel's Sony layout (hid-sony, hid-playstation): cross circle
// triangle square L1 R1 L2 R2 share/create options PS L3 R3, axes LX LY L2
// RX RY R2, hat 0. `face` is the byte whose low nibble is the hat and high
// nibble square/cross/circle/triangle; `shoulders` the byte after it.
void sony_buttons(std::uint8_t face, std::uint8_t shoulders, std::uint8_t system, joystick_state& out)
{
    out.nbuttons = 13;
    out.buttons = 0;
    out.set_button(0, face & 0x20);  // cross
    out.set_button(1, face & 0x40);  // circle
    out.set_button(2, face & 0x80);  // triangle
    out.set_button(3, face & 0x10);  // square
    for (int i = 0; i < 8; ++i) out.set_button(4 + (i < 6 ? i : i + 1), shoulders >> i & 1u);
    out.set_button(10, system & 0x01);  // PS
    out.nhats = 1;
    out.hats[0] = hat_from_direction(face & 0x0f);
}

void sony_axes(std::uint8_t lx, std::uint8_t ly, std::uint8_t rx, std::uint8_t ry, std::uint8_t l2,
               std::uint8_t r2, joystick_state& out)
{
    out.naxes = 6;
    const std::uint8_t raw[6] = {lx, ly, l2, rx, ry, r2};
    for (int i = 0; i < 6; ++i) out.axes[i] = normalise_axis(raw[i], byte_axis);
}

// Switch sticks are 12-bit, packed two to three bytes. Without the pad's
// factory calibration a nominal centre 2048 and reach 1600 are used; values
// past it clamp. Up is positive on the pad, downward positive out.
std::int16_t switch_axis(int raw, bool flip)
{
    std::int16_t v = normalise_axis(raw, axis_range{2048 - 1600, 2048 + 1600, 0, 0});
    if (raw < 2048 - 1600) v = -32767;
    if (raw > 2048 + 1600) v = 32767;
    return flip ? static_cast<std::int16_t>(-v) : v;
}

std::int16_t flipped(std::int16_t v) { return static_cast<std::int16_t>(v == -32768 ? 32767 : -v); }

std::int16_t clamp16(int v) { return static_cast<std::int16_t>(std::max(v, -32767)); }

int le16(std::span<const std::uint8_t> r, std::size_t at) { return static_cast<std::int16_t>(r[at] | r[at + 1] << 8); }

// Kernel axis index of a Generic Desktop usage, or -1: X Y Z Rx Ry Rz map to
// ABS_X..ABS_RZ (0..5), Slider Dial Wheel to ABS_THROTTLE.. (6..8).
int desktop_axis_code(std::uint16_t usage)
{
    if (usage >= 0x30 && usage <= 0x38) return usage - 0x30;
    return -1;
}

}  // namespace

const char* pad_kind_name(pad_kind k)
{
    switch (k) {
    case pad_kind::dualshock4: return "DualShock 4";
    case pad_kind::dualsense: return "DualSense";
    case pad_kind::switch_pro: return "Switch Pro Controller";
    case pad_kind::xbox360: return "Xbox 360 Controller";
    case pad_kind::generic_hid: return "generic HID gamepad";
    }
    return "?";
}

pad_kind pad_kind_of(std::uint16_t vendor, std::uint16_t product)
{
    if (vendor == 0x054c && (product == 0x05c4 || product == 0x09cc || product == 0x0ba0)) return pad_kind::dualshock4;
    if (vendor == 0x054c && (product == 0x0ce6 || product == 0x0df2)) return pad_kind::dualsense;
    if (vendor == 0x057e && product == 0x2009) return pad_kind::switch_pro;
    if (vendor == 0x045e && (product == 0x028e || product == 0x028f)) return pad_kind::xbox360;
    return pad_kind::generic_hid;
}

// DS4 report 0x01: [1..4] LX LY RX RY, [5] hat | face, [6] shoulders,
// [7] PS | touchpad | counter, [8] L2, [9] R2, then motion and touch.
bool decode_dualshock4(std::span<const std::uint8_t> r, joystick_state& out, std::string& error)
{
    if (wrong_id(r, 0x01, "DualShock 4", error) || too_short(r, 10, "DualShock 4", error)) return false;
    out = joystick_state{};
    sony_buttons(r[5], r[6], r[7], out);
    sony_axes(r[1], r[2], r[3], r[4], r[8], r[9], out);
    return true;
}

// DualSense report 0x01: [1..4] LX LY RX RY, [5] L2, [6] R2, [7] counter,
// [8] hat | face, [9] shoulders, [10] PS | touchpad | mute.
bool decode_dualsense(std::span<const std::uint8_t> r, joystick_state& out, std::string& error)
{
    if (wrong_id(r, 0x01, "DualSense", error) || too_short(r, 11, "DualSense", error)) return false;
    out = joystick_state{};
    sony_buttons(r[8], r[9], r[10], out);
    sony_axes(r[1], r[2], r[3], r[4], r[5], r[6], out);
    return true;
}

// Switch Pro report 0x30: [3] Y X B A SR SL R ZR, [4] - + RS LS Home Capture,
// [5] down up right left SR SL L ZL, [6..8] left stick, [9..11] right stick.
// Out, as hid-nintendo: B A X Y Capture L R ZL ZR - + Home LS RS; axes
// LX LY RX RY; d-pad as hat 0.
bool decode_switch_pro(std::span<const std::uint8_t> r, joystick_state& out, std::string& error)
{
    if (!r.empty() && (r[0] == 0x81 || r[0] == 0x21 || r[0] == 0x3f)) {
        error = "ignored";
        return false;
    }
    if (wrong_id(r, 0x30, "Switch Pro", error) || too_short(r, 12, "Switch Pro", error)) return false;
    out = joystick_state{};
    std::uint8_t right = r[3], shared = r[4], left = r[5];
    out.nbuttons = 14;
    const bool held[14] = {
        (right & 0x04) != 0, (right & 0x08) != 0, (right & 0x02) != 0, (right & 0x01) != 0,
        (shared & 0x20) != 0, (left & 0x40) != 0, (right & 0x40) != 0, (left & 0x80) != 0,
        (right & 0x80) != 0, (shared & 0x01) != 0, (shared & 0x02) != 0, (shared & 0x10) != 0,
        (shared & 0x08) != 0, (shared & 0x04) != 0,
    };
    for (int i = 0; i < 14; ++i) out.set_button(i, held[i]);
    out.nhats = 1;
    out.hats[0] = hat_from_axes((left & 0x04 ? 1 : 0) - (left & 0x08 ? 1 : 0), (left & 0x01 ? 1 : 0) - (left & 0x02 ? 1 : 0));
    out.naxes = 4;
    out.axes[0] = switch_axis(r[6] | (r[7] & 0x0f) << 8, false);
    out.axes[1] = switch_axis(r[7] >> 4 | r[8] << 4, true);
    out.axes[2] = switch_axis(r[9] | (r[10] & 0x0f) << 8, false);
    out.axes[3] = switch_axis(r[10] >> 4 | r[11] << 4, true);
    return true;
}

// Xbox 360 message: [0] type 0x00, [1] length 0x14, [2] up down left right
// start back LS RS, [3] LB RB guide - A B X Y, [4] LT, [5] RT, [6..13] LX LY
// RX RY little-endian signed, y up. Out, as xpad: A B X Y LB RB back start
// guide LS RS; axes LX LY LT RX RY RT (y down); d-pad as hat 0.
bool decode_xbox360(std::span<const std::uint8_t> r, joystick_state& out, std::string& error)
{
    if (!r.empty() && r[0] != 0x00) {
        error = "ignored";  // LED and rumble status messages
        return false;
    }
    if (too_short(r, 14, "Xbox 360", error)) return false;
    if (r[1] < 14) {
        error = "Xbox 360: input message length byte below 14";
        return false;
    }
    out = joystick_state{};
    std::uint8_t a = r[2], b = r[3];
    out.nbuttons = 11;
    const bool held[11] = {
        (b & 0x10) != 0, (b & 0x20) != 0, (b & 0x40) != 0, (b & 0x80) != 0, (b & 0x01) != 0, (b & 0x02) != 0,
        (a & 0x20) != 0, (a & 0x10) != 0, (b & 0x04) != 0, (a & 0x40) != 0, (a & 0x80) != 0,
    };
    for (int i = 0; i < 11; ++i) out.set_button(i, held[i]);
    out.nhats = 1;
    out.hats[0] = hat_from_axes((a & 0x08 ? 1 : 0) - (a & 0x04 ? 1 : 0), (a & 0x02 ? 1 : 0) - (a & 0x01 ? 1 : 0));
    out.naxes = 6;
    out.axes[0] = clamp16(le16(r, 6));
    out.axes[1] = flipped(static_cast<std::int16_t>(le16(r, 8)));
    out.axes[2] = normalise_axis(r[4], byte_axis);
    out.axes[3] = clamp16(le16(r, 10));
    out.axes[4] = flipped(static_cast<std::int16_t>(le16(r, 12)));
    out.axes[5] = normalise_axis(r[5], byte_axis);
    return true;
}

bool decode_generic(std::span<const std::uint8_t> r, const hid_layout& layout, joystick_state& out,
                    std::string& error)
{
    if (r.empty()) {
        error = "HID gamepad: empty report";
        return false;
    }
    std::uint8_t id = layout.uses_report_ids ? r[0] : 0;
    out = joystick_state{};
    // Axis index = rank of its kernel code among the codes this report has.
    bool present[9] = {};
    for (const hid_field& f : layout.inputs)
        if (f.report_id == id && f.usage_page == usage_page_desktop && desktop_axis_code(f.usage) >= 0)
            present[desktop_axis_code(f.usage)] = true;
    int rank[9];
    int n = 0;
    for (int c = 0; c < 9; ++c) rank[c] = present[c] ? n++ : -1;
    out.naxes = static_cast<std::uint8_t>(n);
    bool any = false;
    for (const hid_field& f : layout.inputs) {
        if (f.report_id != id) continue;
        std::int32_t v = 0;
        if (!read_hid_field(r, layout, f, v)) {
            error = "HID gamepad: report too short for its descriptor";
            return false;
        }
        any = true;
        if (f.usage_page == usage_page_button && f.usage >= 1 && f.usage <= max_buttons) {
            out.set_button(f.usage - 1, v != 0);
            out.nbuttons = std::max<std::uint8_t>(out.nbuttons, static_cast<std::uint8_t>(f.usage));
        } else if (f.usage_page == usage_page_desktop && f.usage == usage_hat && out.nhats < max_hats) {
            bool in_range = v >= f.logical_min && v <= f.logical_max;
            out.hats[out.nhats++] = in_range ? hat_from_direction(v - f.logical_min) : 0;
        } else if (f.usage_page == usage_page_desktop && desktop_axis_code(f.usage) >= 0) {
            out.axes[rank[desktop_axis_code(f.usage)]] = normalise_axis(v, axis_range{f.logical_min, f.logical_max, 0, 0});
        }
    }
    if (!any) {
        error = "HID gamepad: report ID not in its descriptor";
        return false;
    }
    return true;
}

}  // namespace input
