// SDL GameControllerDB lines ("GUID,name,target:source,...,platform:Linux,"):
// parsing, lookup by device identity, and applying a mapping to a raw
// joystick to get a named gamepad.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "input/pad.h"

namespace input {

using pad_guid = std::array<std::uint8_t, 16>;

// SDL 2's joystick GUID on Linux: bus, 0, vendor, 0, product, 0, version, 0
// as little-endian 16-bit words (the CRC word left 0).
pad_guid make_guid(std::uint16_t bus, std::uint16_t vendor, std::uint16_t product, std::uint16_t version);
std::string guid_text(const pad_guid& g);

// Where a gamepad target reads from: button bN, hat hN.M, axis aN (with +/-
// for one half of the axis and ~ to invert it).
struct db_source {
    enum class kind : std::uint8_t { none, button, hat, axis } type = kind::none;
    std::uint8_t index = 0;
    std::uint8_t hat_mask = 0;
    std::int8_t half = 0;  // -1 negative half, +1 positive half, 0 whole
    bool invert = false;
};

struct pad_mapping {
    pad_guid guid{};
    std::string name;
    std::string platform;  // empty when the line names none
    std::array<db_source, pad_button_count> buttons{};
    std::array<db_source, pad_axis_count> axes{};
    std::array<std::int8_t, pad_axis_count> axis_half{};  // "+leftx:b3": a target half
    std::array<db_source, pad_axis_count> axes_negative{};  // "-leftx:b1" beside "+leftx:b3"
};

// Parses one line. Returns false for a comment or blank line with `error`
// empty, or for a malformed line with `error` set to one line naming the
// field. Unknown targets (paddles, touchpad, hints) are skipped, as SDL does.
bool parse_db_line(std::string_view line, pad_mapping& out, std::string& error);

// Reads a raw joystick through a mapping.
gamepad_state apply_mapping(const pad_mapping& m, const joystick_state& j);

class controller_db {
public:
    // Adds the built-in lines for the pads the HID and USB decoders read.
    void add_builtin();
    // Adds every Linux (or platform-less) line of a gamecontrollerdb.txt or
    // SDL_GAMECONTROLLERCONFIG text; later lines replace earlier ones with
    // the same GUID. Returns the number added; appends "origin:line: reason"
    // for each rejected line.
    int add_text(std::string_view text, std::string_view origin, std::vector<std::string>& errors);

    // The exact GUID, else the same bus, vendor and product with any version.
    const pad_mapping* find(const pad_guid& g) const;
    std::size_t size() const { return mappings_.size(); }
    const std::vector<pad_mapping>& mappings() const { return mappings_; }

private:
    std::vector<pad_mapping> mappings_;
};

// When no line matches an evdev gamepad: the kernel's gamepad codes say what
// each button is (BTN_SOUTH is a, ...); `button_of_key` is the SDL numbering.
pad_mapping mapping_from_kernel_codes(const std::int16_t* button_of_key, int key_count, const std::int16_t* axis_of_abs,
                                      int abs_count, int hats);

}  // namespace input
