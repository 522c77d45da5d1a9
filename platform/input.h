// The input interface the game loop calls: open every input source once,
// poll them once per simulation tick into an input::tick_input, close on
// exit; and the device listing behind `relhell --list-inputs`.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "input/hub.h"

namespace platform {

struct input_options {
    std::string config_dir;  // holds relhell.conf (after /etc/relhell.conf) and gamecontrollerdb.txt; empty: $XDG_CONFIG_HOME/relhell or ~/.config/relhell
    std::string config_file; // `--config FILE`: read instead of config_dir's relhell.conf, as the settings do
    bool use_hid = true;     // false: no hidapi/libusb at all
    bool hid_only = false;   // `--input hid`: pads through hidapi even where evdev sees them
};

// Called once by main() before the first tick. Reads the configuration and
// the GameControllerDB texts (errors go to `log` with file and line), opens
// every source it can; a source that cannot open is logged and skipped.
// Returns false only when the configuration file exists but is unreadable.
bool input_open(const input_options& options, std::FILE* log);

// For runs that open no device (headless, null and dump sinks): reads the
// same configuration and GameControllerDB texts as input_open and reports
// their errors the same way, so a bad binding is never silently ignored.
bool input_check(const input_options& options, std::FILE* log);

// Called by the game loop once per simulation tick, before stepping. Reads
// whatever the devices sent since the last call (never blocks), handles
// hotplug, and returns this tick's commands. now_ns: the loop's monotonic
// clock.
input::tick_input input_poll(std::int64_t now_ns);

// Called by the terminal display backend, which owns the terminal's raw
// mode, with the bytes it read from the terminal since the last tick (before
// input_poll). They become key presses mapped by [keys], for player 1;
// Ctrl-C becomes quit.
void input_terminal_bytes(const std::uint8_t* bytes, std::size_t size, std::int64_t now_ns);

// Called once on exit (also on the fatal path): releases grabs, GPIO lines
// and USB interfaces, closes devices.
void input_close();

// `relhell --list-inputs`: every input device visible (evdev nodes, HID
// devices, Xbox 360 pads on USB, GPIO chips and the pin map) and how each
// maps into actions. Opens devices only to query them. Returns 0.
int list_inputs(std::FILE* out, const input_options& options);

}  // namespace platform
