// evdev: records in both struct layouts, device classification, SDL
// numbering, frames, SYN_DROPPED resynchronisation and key latching,
// checked against the recorded streams in input_vectors.h.
#include <gtest/gtest.h>

#include "input/action_map.h"
#include "input/evdev_stream.h"
#include "input/gamecontrollerdb.h"
#include "input_vectors.h"

using namespace input;
namespace iv = input_vectors;

namespace {

// What hid-sony announces for a DualShock 4.
evdev_caps ds4_caps()
{
    evdev_caps c;
    for (int k : {0x130, 0x131, 0x133, 0x134, 0x136, 0x137, 0x138, 0x139, 0x13a, 0x13b, 0x13c, 0x13d, 0x13e})
        c.keys[k] = true;
    for (int a : {0, 1, 2, 3, 4, 5}) {
        c.abs[a] = true;
        c.ranges[a] = axis_range{0, 255, 0, 0};
    }
    for (int a : {0x10, 0x11}) {
        c.abs[a] = true;
        c.ranges[a] = axis_range{-1, 1, 0, 0};
    }
    c.events[ev::key] = c.events[ev::abs] = c.events[ev::msc] = true;
    return c;
}

evdev_caps keyboard_caps()
{
    evdev_caps c;
    for (int k = 1; k <= 111; ++k) c.keys[k] = true;
    c.events[ev::key] = true;
    return c;
}

std::vector<raw_event> decoded(const iv::bytes& b, event_layout layout)
{
    std::vector<raw_event> out;
    EXPECT_EQ(decode_events(b, layout, out), b.size());
    return out;
}

}  // namespace

TEST(InputEvdev, BothRecordLayoutsDecodeToTheRecordedEvents)
{
    for (int record : {24, 16}) {
        iv::bytes b = iv::encode_events(iv::ds4_evdev_stream, record);
        ASSERT_EQ(b.size(), iv::ds4_evdev_stream.size() * record);
        std::vector<raw_event> e = decoded(b, record == 24 ? event_layout::time64 : event_layout::time32);
        ASSERT_EQ(e.size(), iv::ds4_evdev_stream.size());
        for (std::size_t i = 0; i < e.size(); ++i) {
            EXPECT_EQ(e[i].sec, iv::ds4_evdev_stream[i].sec);
            EXPECT_EQ(e[i].usec, iv::ds4_evdev_stream[i].usec);
            EXPECT_EQ(e[i].type, iv::ds4_evdev_stream[i].type);
            EXPECT_EQ(e[i].code, iv::ds4_evdev_stream[i].code);
            EXPECT_EQ(e[i].value, iv::ds4_evdev_stream[i].value);
        }
    }
}

TEST(InputEvdev, PartialRecordWaitsForTheNextRead)
{
    iv::bytes b = iv::encode_events(iv::keyboard_stream, 24);
    std::vector<raw_event> out;
    EXPECT_EQ(decode_events(std::span(b).first(24 * 2 + 11), event_layout::time64, out), 48u);
    EXPECT_EQ(out.size(), 2u);
    // Read with the wrong layout, 24-byte records give garbage but never
    // more records than the bytes hold.
    out.clear();
    EXPECT_EQ(decode_events(b, event_layout::time32, out), b.size());
    EXPECT_EQ(out.size(), b.size() / 16);
}

TEST(InputEvdev, ClassifiesPadsKeyboardsAndTheRest)
{
    EXPECT_EQ(classify(ds4_caps()), device_class::gamepad);
    EXPECT_EQ(classify(keyboard_caps()), device_class::keyboard);
    evdev_caps motion;  // the DS4's motion sensor node: axes, no buttons
    for (int a : {0, 1, 2, 3, 4, 5}) motion.abs[a] = true;
    EXPECT_EQ(classify(motion), device_class::ignored);
    evdev_caps touchpad = ds4_caps();
    touchpad.keys[ev::btn_touch] = true;
    EXPECT_EQ(classify(touchpad), device_class::ignored);
    evdev_caps power_button;
    power_button.keys[116] = true;
    EXPECT_EQ(classify(power_button), device_class::ignored);
    evdev_caps encoder;  // arcade encoder presenting as a keyboard
    for (int k : {ev::key_up, ev::key_down, ev::key_left, ev::key_right, ev::key_enter}) encoder.keys[k] = true;
    EXPECT_EQ(classify(encoder), device_class::keyboard);
}

TEST(InputEvdev, NumberingFollowsSdl)
{
    evdev_caps c = ds4_caps();
    c.keys[0x100] = true;  // BTN_0 (BTN_MISC) comes after BTN_JOYSTICK..
    joystick_numbering n(c);
    EXPECT_EQ(n.buttons, 14);
    EXPECT_EQ(n.button_of_key[0x130], 0);
    EXPECT_EQ(n.button_of_key[0x133], 2);  // BTN_NORTH: triangle
    EXPECT_EQ(n.button_of_key[0x13e], 12);
    EXPECT_EQ(n.button_of_key[0x100], 13);
    EXPECT_EQ(n.axes, 6);
    EXPECT_EQ(n.axis_of_abs[0x10], -1);
    EXPECT_EQ(n.hats, 1);
}

TEST(InputEvdev, Ds4StreamFramesDropAndResync)
{
    controller_db db;
    db.add_builtin();
    const pad_mapping* m = db.find(make_guid(3, 0x054c, 0x09cc, 0x8111));
    ASSERT_NE(m, nullptr);
    action_map map = default_action_map();
    for (auto layout : {event_layout::time64, event_layout::time32}) {
        evdev_decoder d(ds4_caps());
        std::vector<raw_event> events = decoded(iv::encode_events(iv::ds4_evdev_stream, static_cast<int>(layout)), layout);
        std::vector<tick_command> frames;
        std::string error;
        for (const raw_event& e : events) {
            std::uint64_t before = d.frames();
            EXPECT_TRUE(d.feed(e, error)) << error;
            if (d.needs_resync()) {
                // The device, read again, has Options held and everything else at rest.
                std::bitset<ev::key_count> keys;
                keys[0x13b] = true;
                std::int32_t abs[ev::abs_count] = {128, 128, 0, 128, 128, 0};
                abs[0x11] = -1;
                d.resync(keys, abs);
                frames.push_back(command_from_pad(apply_mapping(*m, d.joystick()), map));
            } else if (d.frames() != before) {
                frames.push_back(command_from_pad(apply_mapping(*m, d.joystick()), map));
            }
        }
        ASSERT_EQ(frames.size(), 5u);
        EXPECT_EQ(frames[0].buttons, 0u);
        EXPECT_EQ(frames[0].stick_x, 0);
        EXPECT_EQ(frames[1].buttons, bit(action::fire) | bit(action::menu_ok));
        EXPECT_EQ(frames[1].stick_x, 32767);
        EXPECT_EQ(frames[2].buttons, bit(action::thrust_up) | bit(action::menu_up));
        EXPECT_EQ(frames[3].buttons, bit(action::thrust_up) | bit(action::menu_up) | bit(action::pause) | bit(action::start));
        EXPECT_EQ(frames[4].buttons, 0u);
    }
}

TEST(InputEvdev, FrameIsInvisibleUntilSynReport)
{
    evdev_decoder d(ds4_caps());
    std::string error;
    EXPECT_TRUE(d.feed(raw_event{0, 0, ev::key, 0x130, 1}, error));
    EXPECT_FALSE(d.joystick().button(0));
    EXPECT_TRUE(d.feed(raw_event{0, 0, ev::syn, ev::syn_report, 0}, error));
    EXPECT_TRUE(d.joystick().button(0));
}

TEST(InputEvdev, UnannouncedCodesAreRejectedAndNamed)
{
    evdev_decoder d(ds4_caps());
    std::string error;
    EXPECT_FALSE(d.feed(raw_event{0, 0, ev::key, 57, 1}, error));
    EXPECT_EQ(error, "evdev: key code 57 not announced by the device");
    EXPECT_FALSE(d.feed(raw_event{0, 0, ev::abs, 0xffff, 1}, error));
    EXPECT_EQ(error, "evdev: axis code 65535 not announced by the device");
    EXPECT_FALSE(d.feed(raw_event{0, 0, ev::key, 0x1000, 1}, error));
}

TEST(InputEvdev, KeyboardTapBetweenTicksIsLatched)
{
    evdev_decoder d(keyboard_caps());
    action_map map = default_action_map();
    std::string error;
    for (const raw_event& e : decoded(iv::encode_events(iv::keyboard_stream, 16), event_layout::time32))
        EXPECT_TRUE(d.feed(e, error)) << error;
    // One tick taken at the end: space went down and up, left is held.
    std::uint32_t held = actions_from_keys(d.keys(), map);
    std::uint32_t pressed = actions_from_keys(d.take_pressed(), map);
    EXPECT_EQ(held, bit(action::thrust_left) | bit(action::menu_left));
    EXPECT_EQ(pressed, bit(action::fire) | bit(action::thrust_left) | bit(action::menu_left));
    EXPECT_EQ(actions_from_keys(d.take_pressed(), map), 0u);
}

TEST(InputEvdev, AbsoluteAxesNormaliseWithFlat)
{
    axis_range stick{0, 255, 15, 4};
    EXPECT_EQ(normalise_axis(0, stick), -32767);
    EXPECT_EQ(normalise_axis(255, stick), 32767);
    EXPECT_EQ(normalise_axis(127, stick), 0);
    EXPECT_EQ(normalise_axis(128 + 7, stick), 0);    // |2v - 255| = 15 <= 30
    EXPECT_GT(normalise_axis(128 + 16, stick), 0);
    EXPECT_EQ(normalise_axis(-5000, stick), -32767);
    axis_range wide{-32768, 32767, 0, 0};
    EXPECT_EQ(normalise_axis(32767, wide), 32767);
    EXPECT_EQ(normalise_axis(-32768, wide), -32767);
    EXPECT_EQ(normalise_axis(0, axis_range{5, 5, 0, 0}), 0);
    EXPECT_EQ(normalise_axis(0, axis_range{-1, 1, 0, 0}), 0);
    EXPECT_EQ(normalise_axis(1, axis_range{-1, 1, 0, 0}), 32767);
}
