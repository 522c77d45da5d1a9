// The evdev event stream as bytes: struct input_event records decoded in an
// explicitly chosen layout, and a per-device state machine that applies them
// frame by frame (SYN_REPORT) with SYN_DROPPED resynchronisation.
#pragma once

#include <bitset>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "input/evdev_codes.h"
#include "input/pad.h"

namespace input {

// struct input_event is a struct timeval followed by type, code, value. Its
// size depends on the reader's ABI, not the kernel's: 24 bytes for a 64-bit
// process (x86_64, aarch64), 16 bytes for a 32-bit one (armhf Raspberry Pi
// OS, i386). The platform code passes sizeof(struct input_event); tests pin
// both layouts with recorded streams.
enum class event_layout : std::uint8_t { time64 = 24, time32 = 16 };

struct raw_event {
    std::int64_t sec = 0;
    std::int64_t usec = 0;
    std::uint16_t type = 0;
    std::uint16_t code = 0;
    std::int32_t value = 0;
};

// Appends every whole record in `bytes` to `out`; returns the number of bytes
// consumed (a partial tail stays for the next read).
std::size_t decode_events(std::span<const std::uint8_t> bytes, event_layout layout, std::vector<raw_event>& out);

// What a device says it can do (EVIOCGBIT for EV_KEY and EV_ABS, EVIOCGABS
// for each axis).
struct evdev_caps {
    std::bitset<ev::key_count> keys;
    std::bitset<ev::abs_count> abs;
    std::bitset<32> events;
    axis_range ranges[ev::abs_count] = {};
};

enum class device_class : std::uint8_t { ignored, keyboard, gamepad };
const char* device_class_name(device_class c);

// Keyboards have the letter row and space, or the arrows and enter (arcade
// encoders that present as keyboards); gamepads and joysticks have joystick
// or gamepad buttons and an X/Y axis pair or a d-pad. Touchpads, mice,
// motion sensors and multitouch surfaces are ignored.
device_class classify(const evdev_caps& caps);

// SDL's joystick numbering on Linux, which GameControllerDB lines refer to:
// buttons are the key codes from BTN_JOYSTICK up, then BTN_MISC..BTN_JOYSTICK-1;
// axes are the absolute codes except the hats, in code order; hats are
// ABS_HAT0..3 pairs.
struct joystick_numbering {
    std::int16_t button_of_key[ev::key_count];
    std::int16_t axis_of_abs[ev::abs_count];
    int buttons = 0;
    int axes = 0;
    int hats = 0;
    explicit joystick_numbering(const evdev_caps& caps);
};

// Applies events to a device's state. Events between two SYN_REPORTs form
// one frame; state() shows the last complete frame. After SYN_DROPPED the
// rest of the frame is discarded and needs_resync() is true until the caller
// reads the device's real state (EVIOCGKEY, EVIOCGABS) into resync().
class evdev_decoder {
public:
    explicit evdev_decoder(const evdev_caps& caps);

    // Returns false (with a one-line reason) for an event the device did not
    // announce; the event is dropped and the stream goes on.
    bool feed(const raw_event& e, std::string& error);
    void resync(const std::bitset<ev::key_count>& keys_down, std::span<const std::int32_t> abs_values);

    bool needs_resync() const { return resync_needed_; }
    const joystick_state& joystick() const { return committed_; }
    const std::bitset<ev::key_count>& keys() const { return keys_committed_; }
    // Keys that went down in a committed frame since the last call (a tap
    // shorter than a tick still counts once).
    std::bitset<ev::key_count> take_pressed();
    std::uint64_t frames() const { return frames_; }

private:
    void set_abs(int code, std::int32_t value);
    void rebuild_hats();

    evdev_caps caps_;
    joystick_numbering numbering_;
    std::int32_t abs_raw_[ev::abs_count] = {};
    std::bitset<ev::key_count> keys_pending_, keys_committed_, pressed_;
    joystick_state pending_, committed_;
    bool dropping_ = false;
    bool resync_needed_ = false;
    std::uint64_t frames_ = 0;
};

}  // namespace input
