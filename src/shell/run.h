// Running a game without a display: a headless run from a seed and an input
// script (recording its replay and writing its trace), and the playback of
// a replay that stops at the first tick whose state hash differs.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "shell/game.h"
#include "shell/input_script.h"
#include "shell/replay.h"
#include "shell/settings.h"
#include "shell/trace.h"

namespace shell {

// The settings a replay stores: every gameplay setting of `game` (its own
// and the game.* ones) with its value, so the replay does not depend on
// the defaults of the version that plays it back.
std::vector<std::pair<std::string, std::string>> replay_settings(const settings& s, std::string_view game);

// The header of a new recording of `game` with these settings and seed.
replay_header make_replay_header(const settings& s, std::string_view game, std::uint64_t seed);

struct run_options {
    std::uint64_t seed = 0;
    std::int64_t ticks = 0;                // stop after this many ticks ...
    bool stop_at_game_over = true;         // ... or when the game ends
    const input_script* script = nullptr;  // no script: neutral input
    std::function<void(const trace_record&)> on_trace;  // per tick, when set
    std::function<void(std::int64_t ticks_done)> after_tick;  // e.g. dump a frame
};

struct run_result {
    replay recorded;
    std::int64_t ticks = 0;
    bool game_over = false;
};

run_result run_headless(game& g, const settings& s, const run_options& options);

// Plays `r` back on `g`: applies its settings to a copy of `s`, re-runs
// every tick, compares the hashes. Returns "" when every hash matches,
// else "NAME: reason" (another game, a setting this version lacks, or the
// first tick whose hash differs). after_tick, when set, runs per tick.
std::string play_back(game& g, const settings& s, const replay& r, std::string_view name,
                      const std::function<void(std::int64_t)>& after_tick = {});

}  // namespace shell
