// GameControllerDB lines, the configuration file (action map and GPIO pin
// map) and the analogue dead zone.
#include <gtest/gtest.h>

#include "input/action_map.h"
#include "input/gamecontrollerdb.h"
#include "input/ini.h"
#include "input_vectors.h"

using namespace input;
namespace iv = input_vectors;

namespace {

input_config configured(std::string_view text, std::vector<std::string>& errors)
{
    input_config c = default_config();
    apply_config(parse_ini(text, "relhell.ini", errors), "relhell.ini", c, errors);
    return c;
}

}  // namespace

TEST(InputGameControllerDb, SampleLinesParseAndOtherPlatformsAreSkipped)
{
    controller_db db;
    std::vector<std::string> errors;
    EXPECT_EQ(db.add_text(iv::db_sample, "gamecontrollerdb.txt", errors), 4);
    EXPECT_TRUE(errors.empty());
    const pad_mapping* dragonrise = db.find(make_guid(3, 0x0079, 0x0006, 0x0110));
    ASSERT_NE(dragonrise, nullptr);
    EXPECT_EQ(dragonrise->name, "DragonRise Inc. Generic USB Joystick");
    EXPECT_EQ(guid_text(dragonrise->guid), "03000000790000000600000010010000");
    // The Mac line for a DS4 is not used on Linux.
    EXPECT_EQ(db.find(make_guid(3, 0x054c, 0x09cc, 0x0100)), nullptr);
}

TEST(InputGameControllerDb, MappingReadsButtonsHatsAxesAndHalves)
{
    controller_db db;
    std::vector<std::string> errors;
    db.add_text(iv::db_sample, "gamecontrollerdb.txt", errors);
    const pad_mapping* dragonrise = db.find(make_guid(3, 0x0079, 0x0006, 0x0110));
    ASSERT_NE(dragonrise, nullptr);
    joystick_state j;
    j.set_button(2, true);  // a:b2
    j.set_button(6, true);  // lefttrigger:b6
    j.hats[0] = hat_down;
    j.axes[4] = -20000;     // lefty:a4
    gamepad_state g = apply_mapping(*dragonrise, j);
    EXPECT_TRUE(g.held(pad_button::a));
    EXPECT_FALSE(g.held(pad_button::b));
    EXPECT_TRUE(g.held(pad_button::dpdown));
    EXPECT_FALSE(g.held(pad_button::dpup));
    EXPECT_EQ(g.axis(pad_axis::lefty), -20000);
    EXPECT_EQ(g.axis(pad_axis::lefttrigger), 32767);

    const pad_mapping* hori = db.find(make_guid(3, 0x0f0d, 0x0088, 0x0111));
    ASSERT_NE(hori, nullptr);
    joystick_state stick;
    stick.hats[0] = hat_left | hat_down;
    stick.axes[2] = 1000;  // righty:a2~
    g = apply_mapping(*hori, stick);
    EXPECT_EQ(g.axis(pad_axis::leftx), -32767);
    EXPECT_EQ(g.axis(pad_axis::lefty), 32767);
    EXPECT_EQ(g.axis(pad_axis::righty), -1000);
}

TEST(InputGameControllerDb, MalformedLinesAreNamedWithTheirLine)
{
    controller_db db;
    std::vector<std::string> errors;
    int added = db.add_text("xinput,XInput Controller,a:b0,\n"
                            "030000005e0400008e02000014010000,X360,a:b0,x:q7,\n"
                            "030000005e0400008e02000014010000,X360,a:b99,\n"
                            "030000005e0400008e0200001401000g,X360,a:b0,\n"
                            "030000005e0400008e02000014010000,X360,dpup:h0.0,\n"
                            "030000005e0400008e02000014010000,X360,leftx\n"
                            "030000005e0400008e02000014010000\n"
                            "\n# comment\n"
                            "030000005e0400008e02000014010000,X360,a:b0,paddle1:b12,hint:!SDL_X:=1,\n",
                            "SDL_GAMECONTROLLERCONFIG", errors);
    EXPECT_EQ(added, 1);
    ASSERT_EQ(errors.size(), 7u);
    EXPECT_EQ(errors[0], "SDL_GAMECONTROLLERCONFIG:1: GUID is not 32 hex digits");
    EXPECT_EQ(errors[1], "SDL_GAMECONTROLLERCONFIG:2: target 'x' has a bad source 'q7'");
    EXPECT_EQ(errors[2], "SDL_GAMECONTROLLERCONFIG:3: target 'a' has a bad source 'b99'");
    EXPECT_EQ(errors[3], "SDL_GAMECONTROLLERCONFIG:4: GUID is not 32 hex digits");
    EXPECT_EQ(errors[4], "SDL_GAMECONTROLLERCONFIG:5: target 'dpup' has a bad source 'h0.0'");
    EXPECT_EQ(errors[5], "SDL_GAMECONTROLLERCONFIG:6: field 'leftx' has no ':'");
    EXPECT_EQ(errors[6], "SDL_GAMECONTROLLERCONFIG:7: GUID is not 32 hex digits");
}

TEST(InputGameControllerDb, LaterLinesReplaceEarlierOnesAndVersionsFallBack)
{
    controller_db db;
    db.add_builtin();
    std::size_t builtin = db.size();
    EXPECT_EQ(builtin, 5u);
    std::vector<std::string> errors;
    db.add_text("030000005e0400008e02000000000000,My X360,a:b1,b:b0,platform:Linux,", "env", errors);
    EXPECT_EQ(db.size(), builtin);
    const pad_mapping* m = db.find(make_guid(3, 0x045e, 0x028e, 0x0114));
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->name, "My X360");
    EXPECT_EQ(db.find(make_guid(5, 0x045e, 0x028e, 0x0114)), nullptr);  // Bluetooth bus differs
}

TEST(InputGameControllerDb, KernelCodesGiveAMappingWhenNoLineMatches)
{
    std::int16_t buttons[0x300];
    std::int16_t axes[0x40];
    for (auto& b : buttons) b = -1;
    for (auto& a : axes) a = -1;
    buttons[0x130] = 0;  // BTN_SOUTH
    buttons[0x131] = 1;
    buttons[0x13b] = 2;  // BTN_START
    axes[0] = 0;
    axes[1] = 1;
    pad_mapping m = mapping_from_kernel_codes(buttons, 0x300, axes, 0x40, 1);
    joystick_state j;
    j.set_button(2, true);
    j.hats[0] = hat_up;
    j.axes[1] = 12345;
    gamepad_state g = apply_mapping(m, j);
    EXPECT_TRUE(g.held(pad_button::start));
    EXPECT_TRUE(g.held(pad_button::dpup));
    EXPECT_FALSE(g.held(pad_button::a));
    EXPECT_EQ(g.axis(pad_axis::lefty), 12345);
}

TEST(InputConfig, SampleConfigOverridesDefaults)
{
    std::vector<std::string> errors;
    input_config c = configured(iv::config_sample, errors);
    EXPECT_TRUE(errors.empty()) << errors.front();
    EXPECT_EQ(c.map.dead_zone_permille, 200);
    EXPECT_EQ(c.map.keys[key_of_name("j")], bit(action::fire));
    EXPECT_EQ(c.map.keys[key_of_name("left_ctrl")], bit(action::fire));
    // Binding view to tab replaces view's default key v; tab keeps projection.
    EXPECT_EQ(c.map.keys[key_of_name("v")], 0u);
    EXPECT_EQ(c.map.keys[key_of_name("tab")], bit(action::view) | bit(action::projection));
    EXPECT_EQ(c.map.pad[static_cast<int>(pad_button::y)], bit(action::view));
    EXPECT_EQ(c.map.pad[static_cast<int>(pad_button::b)], bit(action::menu_back));
    ASSERT_EQ(c.gpio.pins.size(), 7u);
    EXPECT_EQ(c.gpio.pins[0].line, 17);
    EXPECT_EQ(c.gpio.pins[0].actions, bit(action::thrust_up));
    EXPECT_EQ(c.gpio.pins[5].label, "P1_B2");
    EXPECT_EQ(c.gpio.pins[6].label, "COIN1");
    EXPECT_EQ(c.gpio.pins[6].actions, bit(action::coin));
    EXPECT_EQ(c.gpio.debounce_ns, 5'000'000);
    EXPECT_TRUE(c.gpio.active_low);
}

TEST(InputConfig, BadEntriesAreNamedAndSkipped)
{
    std::vector<std::string> errors;
    input_config c = configured("[input]\n"
                                "dead_zone = 2\n"
                                "speed = 3\n"
                                "[keys]\n"
                                "fire = space, hyperspace\n"
                                "warp = w\n"
                                "[pad]\n"
                                "fire = z\n"
                                "[gpio]\n"
                                "debounce_ms = 500\n"
                                "fire = 4096\n"
                                "bias = sideways\n"
                                "[broken\n"
                                "no equals sign\n",
                                errors);
    ASSERT_EQ(errors.size(), 10u);
    EXPECT_EQ(errors[0], "relhell.ini:13: malformed section header");
    EXPECT_EQ(errors[1], "relhell.ini:14: expected key = value");
    EXPECT_EQ(errors[2], "relhell.ini:2: input.dead_zone: expected 0..0.9 or 0%..90%");
    EXPECT_EQ(errors[3], "relhell.ini:3: unknown key 'input.speed'");
    EXPECT_EQ(errors[4], "relhell.ini:5: keys.fire: no key named 'hyperspace'");
    EXPECT_EQ(errors[5], "relhell.ini:6: unknown key 'keys.warp'");
    EXPECT_EQ(errors[6], "relhell.ini:8: pad.fire: unknown pad button 'z'");
    EXPECT_EQ(errors[7], "relhell.ini:10: gpio.debounce_ms: expected 0..100");
    EXPECT_EQ(errors[8], "relhell.ini:11: gpio.fire: bad GPIO line '4096' (a number 0..1023 or a label)");
    EXPECT_EQ(errors[9], "relhell.ini:12: gpio.bias: expected pull-up, pull-down, disabled or as-is");
    // A rejected entry leaves the defaults.
    EXPECT_EQ(c.map.keys[key_of_name("space")], bit(action::fire));
    EXPECT_EQ(c.map.dead_zone_permille, 150);
    EXPECT_EQ(c.gpio.debounce_ns, 5'000'000);
}

TEST(InputConfig, KeyNamesRoundTrip)
{
    for (const char* name : {"a", "z", "space", "enter", "esc", "up", "f1", "f10", "f12", "left_ctrl", "1", "0"}) {
        int code = key_of_name(name);
        ASSERT_GT(code, 0) << name;
        EXPECT_EQ(key_name(code), name);
    }
    EXPECT_EQ(key_of_name("f1"), 59);
    EXPECT_EQ(key_of_name("f10"), 68);
    EXPECT_EQ(key_of_name("code:30"), key_of_name("a"));
    EXPECT_EQ(key_of_name("code:0"), -1);
    EXPECT_EQ(key_of_name("code:768"), -1);
    EXPECT_EQ(key_of_name("F1"), -1);
    EXPECT_EQ(key_name(240), "code:240");
}

TEST(InputConfig, RadialDeadZoneRescalesTheStick)
{
    action_map map = default_action_map();
    gamepad_state pad;
    pad.axes[0] = 3000;  // length 3606: 11% of full, inside the 15% dead zone
    pad.axes[1] = -2000;
    tick_command c = command_from_pad(pad, map);
    EXPECT_EQ(c.stick_x, 0);
    EXPECT_EQ(c.stick_y, 0);
    pad.axes[0] = 0;
    pad.axes[1] = static_cast<std::int16_t>(-32767 * 0.575);  // half way between dead zone and full
    c = command_from_pad(pad, map);
    EXPECT_EQ(c.stick_x, 0);
    EXPECT_NEAR(c.stick_y, 16384, 2);
    pad.axes[0] = 32767;
    pad.axes[1] = 32767;  // diagonal corner: clamped to unit length
    c = command_from_pad(pad, map);
    EXPECT_NEAR(c.stick_x, 23170, 1);
    EXPECT_NEAR(c.stick_y, -23170, 1);
    map.right_stick = true;
    EXPECT_EQ(command_from_pad(pad, map).stick_x, 0);
}
