// Replays: everything needed to re-run a game bit for bit (program version,
// game, settings, seed, tick rate, the per-tick input) plus a trace of state
// hashes every N ticks, so a playback stops at the first hash that differs.
//
// File format, version 1 (all integers little-endian; "varint" is LEB128,
// "zigzag" a signed varint; "str" a varint length then the bytes):
//   magic "RHREPLAY", u16 format version
//   str program version, str game id, u64 seed, varint tick rate,
//   varint hash interval N, varint setting count, then per setting str key,
//   str value (the settings' text form, see settings.h)
//   varint tick count, varint run count, then per run: varint length,
//   zigzag stick_x, zigzag stick_y, varint buttons (runs of identical
//   commands are stored once: an hour of idle play is a few bytes)
//   varint hash count (= tick count / N + 1), then u64 per hash: hash i is
//   of the state after i*N ticks (hash 0: the initial state)
//   u32 CRC-32 of every byte before it; nothing after it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "input/actions.h"

namespace shell {

inline constexpr std::uint16_t replay_format_version = 1;

struct replay_header {
    std::string program_version;
    std::string game;  // "ads" or "ds"
    std::uint64_t seed = 0;
    std::uint32_t tick_rate = 120;
    std::uint32_t hash_every = 60;
    std::vector<std::pair<std::string, std::string>> settings;
};

struct command_run {
    input::tick_command command;
    std::uint64_t length = 0;
};

struct replay {
    replay_header header;
    std::uint64_t ticks = 0;
    std::vector<command_run> runs;      // lengths sum to ticks
    std::vector<std::uint64_t> hashes;  // ticks / hash_every + 1 of them
};

// Records a game as it is played. Call start() with the initial state's
// hash, then per tick record() with the command the simulation consumed
// and, when hash_due(), record_hash() with the state's hash after it.
class replay_recorder {
public:
    explicit replay_recorder(replay_header header);
    void start(std::uint64_t initial_hash);
    void record(const input::tick_command& command);
    bool hash_due() const;
    void record_hash(std::uint64_t hash);
    const replay& recorded() const { return replay_; }

private:
    replay replay_;
};

// The file bytes of a complete replay (its hash count must be consistent).
std::string encode_replay(const replay& r);

struct decoded_replay {
    std::optional<replay> value;
    std::string error;  // "NAME: byte N: reason" when value is empty
};

// Parses and validates a whole file; `name` (usually the path) starts the
// error message. Never reads out of bounds, never allocates more than the
// input's size justifies.
decoded_replay decode_replay(std::string_view bytes, std::string_view name);

// Yields the recorded commands tick by tick.
class replay_player {
public:
    explicit replay_player(const replay& r) : replay_(r) {}
    bool done() const { return tick_ >= replay_.ticks; }
    std::uint64_t tick() const { return tick_; }
    // The next tick's command (a neutral command once done()).
    input::tick_command next();

private:
    const replay& replay_;
    std::uint64_t tick_ = 0;
    std::size_t run_ = 0;
    std::uint64_t used_in_run_ = 0;
};

struct replay_mismatch {
    std::uint64_t tick = 0;  // state after this many ticks differs
    std::uint64_t expected = 0;
    std::uint64_t actual = 0;
    std::string message() const;
};

// Compares the live state's hashes with the recorded ones: call check()
// after every tick with the number of ticks done and a function returning
// the current state hash (only called at hash points).
class replay_checker {
public:
    explicit replay_checker(const replay& r) : replay_(r) {}
    template <class Hash>
    std::optional<replay_mismatch> check(std::uint64_t ticks_done, Hash&& hash)
    {
        if (ticks_done % replay_.header.hash_every != 0) return std::nullopt;
        std::uint64_t index = ticks_done / replay_.header.hash_every;
        if (index >= replay_.hashes.size()) return std::nullopt;
        std::uint64_t actual = hash();
        if (actual == replay_.hashes[index]) return std::nullopt;
        return replay_mismatch{ticks_done, replay_.hashes[index], actual};
    }

private:
    const replay& replay_;
};

// Re-runs a whole replay: step(command) advances the simulation one tick,
// hash() returns its state hash. Returns the first mismatch, if any.
template <class Step, class Hash>
std::optional<replay_mismatch> first_divergence(const replay& r, Step&& step, Hash&& hash)
{
    replay_checker checker(r);
    if (auto m = checker.check(0, hash)) return m;
    replay_player player(r);
    while (!player.done()) {
        step(player.next());
        if (auto m = checker.check(player.tick(), hash)) return m;
    }
    return std::nullopt;
}

}  // namespace shell
