// Menu keys from the per-tick commands: every menu is driven by the same
// six keys, whichever device the player has (gamepad, arcade buttons,
// keyboard, terminal), because the input layer maps them all onto the
// menu_* actions of the tick_command. A key fires when pressed and, while
// held, repeats after a delay, as a keyboard does.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "input/actions.h"

namespace shell {

enum class menu_key { up, down, left, right, ok, back };

class menu_input {
public:
    // Repeat timing in ticks (at 120 ticks per second: 0.33 s, then 12.5 per second).
    explicit menu_input(int repeat_delay = 40, int repeat_interval = 10)
        : delay_(repeat_delay), interval_(repeat_interval)
    {
    }

    // The keys that fire on this tick, in the order of menu_key.
    std::vector<menu_key> keys(const input::tick_command& command);

private:
    int delay_, interval_;
    std::array<int, 6> held_{};  // ticks each key has been held
};

}  // namespace shell
