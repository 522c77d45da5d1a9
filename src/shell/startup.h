// What main() does with the shell's pieces: the settings in their search
// order, and the whole of a headless run or replay check (reading the
// script or replay, running, writing the trace and the recording). The
// devices stay in main: the trace goes to a caller's line sink, frames are
// dumped from after_tick.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "host/files.h"
#include "shell/config.h"
#include "shell/game.h"
#include "shell/options.h"
#include "shell/settings.h"

namespace shell {

// Defaults, then /etc/relhell.conf, then the user's file (--config FILE
// instead, when given), then each --set. Returns every diagnostic; none of
// them stops the game.
std::vector<std::string> configure(host::file_store& files, const environment& env, const shell_options& o,
                                   settings& s);

using game_factory = std::function<std::unique_ptr<game>(std::string_view id)>;

struct headless_io {
    std::function<void(std::string_view line)> trace;         // one JSON line; unset: no trace
    std::function<void(std::string_view message)> log;        // one-line messages for stderr
    std::function<void(std::int64_t ticks_done)> after_tick;  // e.g. dump a frame
};

// Exit statuses of a headless run.
inline constexpr int exit_ok = 0;
inline constexpr int exit_diverged = 1;  // a replay's hash differed
inline constexpr int exit_bad_input = 2; // unreadable script or replay, unknown game

// --headless: with --replay, plays the file back and checks every hash;
// otherwise runs o.game for o.ticks ticks from o.seed with the --input
// script, writing the --trace lines and the --record file.
int run_headless_command(const shell_options& o, const settings& s, host::file_store& files,
                         const game_factory& make_game, const headless_io& io);

}  // namespace shell
