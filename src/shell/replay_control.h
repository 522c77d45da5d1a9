// The time controls of a replay being watched, the same on every device:
//
//   pause (P, Start)              pause / play
//   rotate_left/right (Q/E, shoulders)
//                                 paused: one tick back / forward (repeats when held)
//                                 playing: slower / faster (1/4x, 1/2x, 1x, 2x, 4x, 8x)
//   fire (Space, A)               play backwards / forwards
//
// At speed s the timeline moves s ticks per tick of the watcher, fractions
// accumulated in quarter ticks, so 1/4x shows every tick for four.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "input/actions.h"
#include "shell/timeline.h"

namespace shell {

class replay_control {
public:
    // Step repeat timing in watcher ticks (as the menus').
    explicit replay_control(int repeat_delay = 40, int repeat_interval = 6)
        : delay_(repeat_delay), interval_(repeat_interval)
    {
    }

    // One tick of the watcher: the command's presses, then the timeline's motion.
    void tick(const input::tick_command& c, timeline& t);

    bool paused() const { return paused_; }
    bool reverse() const { return reverse_; }
    // "1/4x" .. "8x".
    std::string speed_text() const;
    // The speed in quarter ticks per watcher tick (1 .. 32).
    int speed_quarters() const { return speeds[speed_]; }
    void pause() { paused_ = true; }

    static constexpr std::array<int, 6> speeds = {1, 2, 4, 8, 16, 32};

private:
    bool pressed(const input::tick_command& c, input::action a) const;
    bool repeating(const input::tick_command& c, input::action a, int& held) const;

    int delay_, interval_;
    bool paused_ = false, reverse_ = false;
    std::size_t speed_ = 2;  // 1x
    int quarters_ = 0;       // accumulated fraction of a tick
    int held_back_ = 0, held_forward_ = 0;
    std::uint32_t previous_ = 0;
};

}  // namespace shell
