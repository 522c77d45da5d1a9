// Input scripts for headless runs (--input FILE): lines "TICK ACTION=VALUE
// ..." that set actions from tick TICK on; a value holds until a later line
// changes it. Digital actions take 0 or 1, stick_x and stick_y a number in
// -1..1 (quantised to the tick_command's -32767..32767). '#' starts a
// comment. Ticks must not decrease; several lines may share a tick.
//
//   # thrust up for one second, firing once at tick 60
//   0   thrust_up=1
//   60  fire=1
//   61  fire=0
//   120 thrust_up=0 stick_x=-0.5
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "input/actions.h"

namespace shell {

// Digital actions are named as the input mapping names them
// (input::action_name / input::action_of_name: "thrust_up", "fire", ...).

struct input_script {
    struct change {
        std::int64_t tick = 0;
        input::tick_command command;  // in force from `tick` on
    };
    std::vector<change> changes;  // increasing ticks

    // The command of a tick: that of the last change at or before it.
    input::tick_command at(std::int64_t tick) const;
};

// Parses a whole script. Returns the diagnostics ("FILE:LINE: reason", at
// most 20); the script is complete only when there are none.
std::vector<std::string> parse_input_script(std::string_view text, std::string_view file, input_script& out);

}  // namespace shell
