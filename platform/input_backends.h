// What the input backends (evdev.cpp, hidapi.cpp, libusb.cpp, gpiod.cpp)
// share with inputs.cpp, which drives them. Not for the game.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "input/action_map.h"
#include "input/evdev_stream.h"
#include "input/gamecontrollerdb.h"
#include "input/hub.h"

namespace platform {

struct input_context {
    input::input_config config;
    input::controller_db db;
    input::hub* hub = nullptr;
    std::FILE* log = stderr;
    bool use_hid = true;
    bool hid_only = false;
    // Pads (vendor << 16 | product) that evdev reads, so hidapi and libusb
    // leave them alone unless asked.
    std::set<std::uint32_t> evdev_pads;
};

// Hub source numbers for digital_actions().
inline constexpr int keyboard_source = 0;
inline constexpr int gpio_source = 1;
inline constexpr int terminal_source = 2;

// Hub pad ids: backend in the top byte, a counter below.
std::uint32_t next_pad_id(std::uint8_t backend);

// Mapping for a pad: its GameControllerDB line, else `fallback`.
input::pad_mapping mapping_for(const input_context& c, const input::pad_guid& guid, const input::pad_mapping& fallback);

// The layout SDL uses for a generic HID pad nothing else describes: buttons
// 0-3 a b x y, 4-5 shoulders, 8 back, 9 start, axes 0-1 the left stick,
// 2-3 the right, hat 0 the d-pad.
input::pad_mapping generic_hid_mapping();

bool evdev_open(input_context& c);
void evdev_poll(input_context& c);
void evdev_close();
void evdev_list(std::FILE* out, input_context& c);
// Reads everything fd has into the decoder (records of sizeof(input_event));
// returns false when the device is gone. Shared with the tests, which feed
// it a pipe carrying a recorded stream.
bool evdev_drain(int fd, input::evdev_decoder& d, std::vector<std::uint8_t>& pending, std::FILE* log);
// The same, calling on_frame() after every complete frame (SYN_REPORT), so a
// reader can see each state the device went through, not only the last.
bool evdev_drain(int fd, input::evdev_decoder& d, std::vector<std::uint8_t>& pending, std::FILE* log,
                 const std::function<void()>& on_frame);

// A gamepad node's events since the last tick into the hub (pad_id's state,
// mapped by `m`), frame by frame, so that a press and its release between two
// ticks still count as a press (the hub latches it for one tick); returns
// false when the device is gone. Shared with the
// tests, which feed it a pipe.
bool evdev_read_pad(int fd, input::evdev_decoder& d, std::vector<std::uint8_t>& pending, const input::pad_mapping& m,
                    std::uint32_t pad_id, input::hub& hub, std::FILE* log);

bool hid_open(input_context& c);
void hid_poll(input_context& c, std::int64_t now_ns);
void hid_close();
void hid_list(std::FILE* out, const input_context& c);
// A hidraw node's report descriptor from sysfs
// (/sys/class/hidraw/hidrawN/device/report_descriptor); `root` is "/" but
// for tests.
bool read_hidraw_descriptor(const std::string& root, const std::string& hidraw_path, std::vector<std::uint8_t>& out);

bool usb_open(input_context& c);
void usb_poll(input_context& c, std::int64_t now_ns);
void usb_close();
void usb_list(std::FILE* out, const input_context& c);

bool gpio_open(input_context& c);
void gpio_poll(input_context& c);
void gpio_close();
void gpio_list(std::FILE* out, const input_context& c);

}  // namespace platform
