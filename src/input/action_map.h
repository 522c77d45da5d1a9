// The one action map: which key, pad button or GPIO line drives which game
// action, with defaults for every source and overrides from the
// configuration file ([input], [keys], [pad], [gpio]; see README.md, "Input devices").
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "input/actions.h"
#include "input/evdev_codes.h"
#include "input/ini.h"
#include "input/pad.h"

namespace input {

// Pad targets an action can bind to: the pad buttons, then the two
// triggers read as buttons (held past half way).
inline constexpr int pad_target_count = pad_button_count + 2;

struct action_map {
    std::array<std::uint32_t, ev::key_count> keys{};  // evdev key code -> action bits
    std::array<std::uint32_t, pad_target_count> pad{};
    bool right_stick = false;  // the analogue stick is the left one unless set
    int dead_zone_permille = 150;  // radial, of full deflection
};

struct gpio_pin {
    std::string label;  // a line name, when not given by number
    int line = -1;
    std::uint32_t actions = 0;
};

struct pin_map {
    enum class bias_kind : std::uint8_t { as_is, disabled, pull_up, pull_down };
    std::string chip = "gpiochip0";  // name, path or number
    std::int64_t debounce_ns = 5'000'000;
    bool active_low = true;
    bias_kind bias = bias_kind::pull_up;
    std::vector<gpio_pin> pins;
};

struct input_config {
    action_map map;
    pin_map gpio;
    bool grab = true;             // EVIOCGRAB while playing
    enum class hid_mode : std::uint8_t { off, fallback, only } hid = hid_mode::fallback;
};

action_map default_action_map();
input_config default_config();

// Applies [input], [keys], [pad] and [gpio] entries. Binding an action in a
// section replaces that action's defaults for that source. Every bad entry
// adds "origin:line: reason" to errors and is skipped.
void apply_config(const std::vector<ini_entry>& entries, std::string_view origin, input_config& config,
                  std::vector<std::string>& errors);

const char* action_name(action a);
int action_of_name(std::string_view name);  // -1 when unknown
int key_of_name(std::string_view name);     // evdev code, -1 when unknown
std::string key_name(int code);             // "space", "a", ... or "code:N"
const char* pad_target_name(int target);

// Pad to command: mapped buttons, and the chosen stick with the radial dead
// zone removed and the rest rescaled to full range (y up positive).
tick_command command_from_pad(const gamepad_state& pad, const action_map& map);

// Held keys to action bits.
template <class Keys>
std::uint32_t actions_from_keys(const Keys& keys, const action_map& map)
{
    std::uint32_t bits = 0;
    for (int k = 0; k < ev::key_count; ++k)
        if (keys[k]) bits |= map.keys[k];
    return bits;
}

}  // namespace input
