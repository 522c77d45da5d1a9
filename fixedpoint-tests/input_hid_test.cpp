// HID report descriptors of real pads parsed into fields, and recorded
// report streams of each supported pad decoded all the way to actions.
#include <gtest/gtest.h>

#include "input/action_map.h"
#include "input/gamecontrollerdb.h"
#include "input/hid_descriptor.h"
#include "input/hid_pads.h"
#include "input_vectors.h"

using namespace input;
namespace iv = input_vectors;

namespace {

const hid_field* field(const hid_layout& l, std::uint8_t id, std::uint16_t page, std::uint16_t usage)
{
    for (const hid_field& f : l.inputs)
        if (f.report_id == id && f.usage_page == page && f.usage == usage) return &f;
    return nullptr;
}

hid_layout parsed(const iv::bytes& d)
{
    hid_layout l;
    std::string error;
    EXPECT_TRUE(parse_hid_descriptor(d, l, error)) << error;
    return l;
}

using decoder = bool (*)(std::span<const std::uint8_t>, joystick_state&, std::string&);

// Decodes each frame with the pad's decoder, maps it with the built-in
// GameControllerDB line for (vendor, product) and the default action map.
void expect_frames(decoder decode, std::uint16_t vendor, std::uint16_t product, const std::vector<iv::pad_frame>& frames)
{
    controller_db db;
    db.add_builtin();
    const pad_mapping* m = db.find(make_guid(3, vendor, product, 0x8111));
    ASSERT_NE(m, nullptr);
    action_map map = default_action_map();
    for (std::size_t i = 0; i < frames.size(); ++i) {
        joystick_state j;
        std::string error;
        ASSERT_TRUE(decode(frames[i].report, j, error)) << "frame " << i << ": " << error;
        tick_command c = command_from_pad(apply_mapping(*m, j), map);
        EXPECT_EQ(c.buttons, frames[i].actions) << "frame " << i;
        EXPECT_EQ(c.stick_x, frames[i].stick_x) << "frame " << i;
        EXPECT_EQ(c.stick_y, frames[i].stick_y) << "frame " << i;
    }
}

constexpr std::uint32_t fire = bit(action::fire), menu_ok = bit(action::menu_ok);
constexpr std::uint32_t up = bit(action::thrust_up) | bit(action::menu_up);
constexpr std::uint32_t left = bit(action::thrust_left) | bit(action::menu_left);
constexpr std::uint32_t pause_start = bit(action::pause) | bit(action::start);
constexpr std::uint32_t view_back = bit(action::view) | bit(action::menu_back);

}  // namespace

TEST(InputHidDescriptor, DualShock4InputReportLayout)
{
    hid_layout l = parsed(iv::ds4_descriptor);
    EXPECT_TRUE(l.uses_report_ids);
    EXPECT_TRUE(l.gamepad);
    EXPECT_EQ(l.input_bits[1], 63u * 8);  // 64-byte report with its ID
    const hid_field* x = field(l, 1, 1, 0x30);
    const hid_field* rz = field(l, 1, 1, 0x35);
    const hid_field* hat = field(l, 1, 1, 0x39);
    const hid_field* b1 = field(l, 1, 9, 1);
    const hid_field* b14 = field(l, 1, 9, 14);
    const hid_field* rx = field(l, 1, 1, 0x33);
    ASSERT_TRUE(x && rz && hat && b1 && b14 && rx);
    EXPECT_EQ(x->bit_offset, 0u);
    EXPECT_EQ(rz->bit_offset, 24u);
    EXPECT_EQ(x->logical_max, 255);
    EXPECT_EQ(hat->bit_offset, 32u);
    EXPECT_EQ(hat->bit_size, 4);
    EXPECT_TRUE(hat->null_state);
    EXPECT_EQ(b1->bit_offset, 36u);
    EXPECT_EQ(b14->bit_offset, 49u);
    EXPECT_EQ(rx->bit_offset, 56u);  // report byte 8: L2
}

TEST(InputHidDescriptor, DualSenseInputReportLayout)
{
    hid_layout l = parsed(iv::dualsense_descriptor);
    EXPECT_EQ(l.input_bits[1], 63u * 8);
    EXPECT_EQ(field(l, 1, 1, 0x33)->bit_offset, 32u);  // Rx = L2 at byte 5
    EXPECT_EQ(field(l, 1, 1, 0x39)->bit_offset, 56u);  // hat at byte 8
    EXPECT_EQ(field(l, 1, 9, 15)->bit_offset, 74u);
    EXPECT_EQ(field(l, 1, 9, 16), nullptr);
}

TEST(InputHidDescriptor, SwitchProFourByteUsagesAndWideRange)
{
    hid_layout l = parsed(iv::switch_pro_descriptor);
    EXPECT_TRUE(l.gamepad);  // a Joystick application collection
    EXPECT_EQ(l.input_bits[0x30], 63u * 8);
    EXPECT_EQ(l.input_bits[0x21], 63u * 8);
    EXPECT_EQ(l.input_bits[0x81], 63u * 8);
    const hid_field* x = field(l, 0x30, 1, 0x30);
    ASSERT_NE(x, nullptr);
    EXPECT_EQ(x->bit_offset, 16u);
    EXPECT_EQ(x->bit_size, 16);
    EXPECT_EQ(x->logical_max, 65535);
    EXPECT_EQ(field(l, 0x30, 1, 0x35)->bit_offset, 64u);
    EXPECT_EQ(field(l, 0x30, 9, 15)->bit_offset, 84u);
    EXPECT_EQ(field(l, 0x30, 9, 18)->bit_offset, 87u);
    EXPECT_FALSE(field(l, 0x30, 1, 0x39)->null_state);
}

TEST(InputHidDescriptor, RejectsMalformedDescriptorsWithTheirOffset)
{
    const std::pair<iv::bytes, std::string> bad[] = {
        {{0x05, 0x01, 0xA1, 0x01, 0x75}, "item runs past the end at byte 4"},
        {{0xC0}, "End Collection without Collection at byte 0"},
        {{0x05, 0x01, 0xA1, 0x01, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02}, "collection left open"},
        {{0xB4}, "Pop without Push at byte 0"},
        {{0x85, 0x00}, "report ID outside 1..255 at byte 0"},
        {{0x75, 0x21, 0x95, 0x01, 0x81, 0x02}, "report size above 32 bits at byte 4"},
        {{0x75, 0x20, 0x96, 0x00, 0x01, 0x81, 0x02, 0x81, 0x02, 0x81, 0x02}, "longer than 8192 bits at byte 7"},
        {{0xFE, 0x00}, "long item"},
        {{0x05, 0x01}, "no input fields"},
    };
    for (const auto& [d, why] : bad) {
        hid_layout l;
        std::string error;
        EXPECT_FALSE(parse_hid_descriptor(d, l, error));
        EXPECT_NE(error.find(why), std::string::npos) << error;
    }
}

TEST(InputHidReports, DualShock4StreamToActions)
{
    expect_frames(decode_dualshock4, 0x054c, 0x09cc, {
        {iv::ds4({}), 0, 0, 0},
        {iv::ds4({{5, 0x28}, {1, 0xff}}), fire | menu_ok, 32767, -128},  // cross, stick right (y at 0x80)
        {iv::ds4({{5, 0x00}}), up, 0, 0},                              // d-pad up
        {iv::ds4({{5, 0x06}, {2, 0x00}}), left, 128, 32767},           // d-pad left, stick up
        {iv::ds4({{6, 0x20}}), pause_start, 0, 0},                     // options
        {iv::ds4({{5, 0x48}, {9, 0xff}}), view_back | fire, 0, 0},     // circle, R2 full
        {iv::ds4({{6, 0x01}, {7, 0x01}}), bit(action::rotate_left), 0, 0},  // L1 (PS: unbound)
    });
}

TEST(InputHidReports, DualSenseStreamToActions)
{
    expect_frames(decode_dualsense, 0x054c, 0x0ce6, {
        {iv::dualsense({}), 0, 0, 0},
        {iv::dualsense({{8, 0x28}}), fire | menu_ok, 0, 0},
        {iv::dualsense({{8, 0x07}}), up | left, 0, 0},  // d-pad up-left
        {iv::dualsense({{9, 0x02}, {1, 0x00}}), bit(action::rotate_right), -32767, -128},
        {iv::dualsense({{9, 0x10}}), bit(action::coin), 0, 0},  // create
        {iv::dualsense({{6, 0xff}}), fire, 0, 0},               // R2 at byte 6
    });
}

TEST(InputHidReports, SwitchProStreamToActions)
{
    // Left stick x = 0xE40 (2048 + 1600: full right): bytes 40 0E ..
    expect_frames(decode_switch_pro, 0x057e, 0x2009, {
        {iv::switch_pro({}), 0, 0, 0},
        {iv::switch_pro({{3, 0x04}}), fire | menu_ok, 0, 0},     // B, bottom position = SDL a
        {iv::switch_pro({{3, 0x08}}), view_back, 0, 0},          // A, right position = SDL b
        {iv::switch_pro({{5, 0x02}}), up, 0, 0},                 // d-pad up
        {iv::switch_pro({{4, 0x02}}), pause_start, 0, 0},        // plus
        {iv::switch_pro({{6, 0x40}, {7, 0x0e}}), 0, 32767, 0},   // stick right
        {iv::switch_pro({{7, 0x08}, {8, 0xe4}}), 0, 0, 32767},   // stick up (y = 0xE40)
        {iv::switch_pro({{3, 0x80}}), fire, 0, 0},               // ZR as right trigger
    });
    joystick_state j;
    std::string error;
    EXPECT_FALSE(decode_switch_pro(iv::report(64, 0, {{0, 0x81}}), j, error));
    EXPECT_EQ(error, "ignored");
    EXPECT_FALSE(decode_switch_pro(iv::report(11, 0, {{0, 0x30}}), j, error));
    EXPECT_EQ(error, "Switch Pro: report of 11 bytes, need 12");
}

TEST(InputHidReports, Xbox360StreamToActions)
{
    expect_frames(decode_xbox360, 0x045e, 0x028e, {
        {iv::xbox360({}), 0, 0, 0},
        {iv::xbox360({{3, 0x10}}), fire | menu_ok, 0, 0},                 // A
        {iv::xbox360({{2, 0x01}}), up, 0, 0},                             // d-pad up
        {iv::xbox360({{2, 0x10}}), pause_start, 0, 0},                    // start
        {iv::xbox360({{6, 0xff}, {7, 0x7f}}), 0, 32767, 0},               // LX = 32767
        {iv::xbox360({{8, 0x00}, {9, 0x80}}), 0, 0, -32767},              // LY = -32768: down
        {iv::xbox360({{5, 0xff}, {3, 0x02}}), fire | bit(action::rotate_right), 0, 0},  // RT, RB
    });
    joystick_state j;
    std::string error;
    EXPECT_FALSE(decode_xbox360(iv::report(3, 0, {{0, 0x01}, {1, 0x03}}), j, error));
    EXPECT_EQ(error, "ignored");
}

TEST(InputHidReports, GenericPadThroughItsDescriptor)
{
    hid_layout l = parsed(iv::generic_descriptor);
    EXPECT_FALSE(l.uses_report_ids);
    EXPECT_EQ(l.input_bits[0], 56u);
    joystick_state j;
    std::string error;
    ASSERT_TRUE(decode_generic(iv::generic({{0, 0xff}, {1, 0x00}, {4, 0x02}, {5, 0x05}, {6, 0x08}}), l, j, error)) << error;
    EXPECT_EQ(j.naxes, 4);
    EXPECT_EQ(j.axes[0], 32767);
    EXPECT_EQ(j.axes[1], -32767);
    EXPECT_EQ(j.hats[0], hat_right);
    EXPECT_EQ(j.buttons, 0x805u);  // buttons 1, 3 and 12
    EXPECT_EQ(j.nbuttons, 12);
    ASSERT_TRUE(decode_generic(iv::generic({}), l, j, error));
    EXPECT_EQ(j.hats[0], 0);  // null state: centred
    EXPECT_FALSE(decode_generic(iv::bytes{0x80, 0x80, 0x80}, l, j, error));
    EXPECT_EQ(error, "HID gamepad: report too short for its descriptor");
}

TEST(InputHidReports, GenericDecodeOfDs4AgreesWithItsOwnDecoder)
{
    // Through its descriptor a DS4 shows the HID order (square cross circle
    // triangle ...); its own decoder gives the kernel order (cross circle
    // triangle square ...). Both must see the same presses.
    hid_layout l = parsed(iv::ds4_descriptor);
    iv::bytes r = iv::ds4({{5, 0x23}, {6, 0x11}, {1, 0x00}});  // hat 3, cross, L1, share
    joystick_state generic, own;
    std::string error;
    ASSERT_TRUE(decode_generic(r, l, generic, error)) << error;
    ASSERT_TRUE(decode_dualshock4(r, own, error)) << error;
    EXPECT_EQ(generic.hats[0], own.hats[0]);
    EXPECT_EQ(generic.hats[0], hat_right | hat_down);
    EXPECT_TRUE(generic.button(1) && own.button(0));  // cross
    EXPECT_TRUE(generic.button(4) && own.button(4));  // L1
    EXPECT_TRUE(generic.button(8) && own.button(8));  // share
    EXPECT_EQ(__builtin_popcount(generic.buttons), 3);
    EXPECT_EQ(__builtin_popcount(own.buttons), 3);
    EXPECT_EQ(generic.axes[0], own.axes[0]);
    EXPECT_EQ(own.axes[0], -32767);
}

TEST(InputHidReports, WrongIdsAndShortReportsAreNamed)
{
    joystick_state j;
    std::string error;
    EXPECT_FALSE(decode_dualshock4(iv::report(64, 0, {{0, 0x11}}), j, error));
    EXPECT_EQ(error, "DualShock 4: report ID 0x11 is not input report 0x01");
    EXPECT_FALSE(decode_dualsense(iv::report(10, 0, {{0, 0x01}}), j, error));
    EXPECT_EQ(error, "DualSense: report of 10 bytes, need 11");
    EXPECT_FALSE(decode_dualshock4({}, j, error));
    EXPECT_EQ(pad_kind_of(0x054c, 0x0ce6), pad_kind::dualsense);
    EXPECT_EQ(pad_kind_of(0x1234, 0x5678), pad_kind::generic_hid);
}
