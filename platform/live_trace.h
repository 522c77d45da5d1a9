// --trace FILE outside headless runs: one JSON line per simulation tick of
// the game on a real screen, so device tests (and a cabinet owner chasing a
// flaky button) can see what the input layer made of the devices.
//
//   {"tick":N,"view":"menu|playing|demo|service","hold":false,
//    "actions":["fire",...],"stick":[x,y],"game":{...}}
//
// tick counts the loop's ticks from 1; actions are player 1's held digital
// actions (input::action_name), stick its quantised stick; hold is true
// while a vanished pad holds the game. "game" is present while a game runs:
// its record in the headless --trace form, tick there being this line's.
#pragma once

#include <cstdint>
#include <string>

#include "app/application.h"
#include "input/actions.h"

namespace platform {

std::string live_trace_line(std::int64_t tick, const input::tick_command& command, bool hold,
                            const app::application& a);

}  // namespace platform
