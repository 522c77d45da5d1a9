// The --trace output of headless runs: one JSON object per line per tick,
// from a plain record the game fills. Keys, in this order:
//   tick (integer), game ("ads" or "ds"), ship_pt (ship proper time), hp,
//   ammo, fuel, oxygen (numbers), score (array: the three treasures in AdS,
//   the main star's time in dS), tile (string: opaque id of the ship's
//   tile in AdS, null in dS), tile_dist (integer tile distance from the
//   start in AdS, null in dS), objects (integer: live objects near the
//   ship), game_over (boolean), reason (string, "" while playing), then
//   any extra numbers the game adds.
// Numbers are written in the shortest form that reads back to the same
// double; NaN and infinities (which JSON lacks) are written as null.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shell {

struct trace_record {
    std::int64_t tick = 0;
    std::string game;
    double ship_pt = 0;
    double hp = 0, ammo = 0, fuel = 0, oxygen = 0;
    std::vector<double> score;
    std::optional<std::string> tile;
    std::optional<std::int64_t> tile_dist;
    std::int64_t objects = 0;
    bool game_over = false;
    std::string reason;
    std::vector<std::pair<std::string, double>> extra;
};

// The record as one line of JSON, ending in '\n'.
std::string trace_line(const trace_record& r);

// `s` as a JSON string literal (quotes included): '"' '\\' and control
// characters escaped, invalid UTF-8 replaced by U+FFFD.
std::string json_string(std::string_view s);

// `v` as a JSON number (shortest round trip), or null when not finite.
std::string json_number(double v);

}  // namespace shell
