// The shell's command-line options. Options of other parts (the frame
// sinks' --size, --format, --dump, --dump-every, input devices ...) are
// left, in order, in `rest` for their own parsers. Both "--opt VALUE" and
// "--opt=VALUE" are accepted.
//
//   --headless            run without any device (needs --game and --ticks)
//   --game ads|ds         which game (headless, or skip the game choice)
//   --seed N              the game's seed (0..2^64-1; default 0)
//   --ticks N             stop a headless run after N ticks
//   --input FILE          headless input script
//   --trace FILE          write one JSON line per tick
//   --record FILE         write the replay of the game to FILE
//   --replay FILE         play a replay back, checking its hashes
//   --set KEY=VALUE       override a setting (repeatable)
//   --data-dir DIR        high scores here instead of the XDG data directory
//   --config FILE         read FILE instead of the user's configuration file
//   --kiosk               cabinet mode: attract mode, never exits on its own
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shell {

struct shell_options {
    bool headless = false;
    bool kiosk = false;
    std::string game;  // "", "ads" or "ds"
    std::uint64_t seed = 0;
    std::int64_t ticks = -1;  // -1: not given
    std::string input_file, trace_file, record_file, replay_file, data_dir, config_file;
    std::vector<std::string> sets;  // "KEY=VALUE", in order
    std::vector<std::string> rest;  // arguments this parser does not know
};

// Parses argv[1..argc-1]. Returns "" or a one-line error naming the option.
std::string parse_shell_options(int argc, const char* const* argv, shell_options& out);

}  // namespace shell
