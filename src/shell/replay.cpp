// Replay recording, encoding and validated decoding (format in replay.h).
#include "shell/replay.h"

#include <algorithm>
#include <cassert>
#include <cstdio>

#include "shell/bytes.h"

namespace shell {
namespace {

constexpr std::string_view magic = "RHREPLAY";
constexpr std::size_t max_version_size = 64;
constexpr std::size_t max_game_size = 16;
constexpr std::size_t max_settings = 1024;
constexpr std::size_t max_key_size = 128;
constexpr std::size_t max_value_size = 1024;
constexpr std::uint64_t max_hash_every = 1u << 20;

// Each run takes at least 4 bytes and each hash 8, so counts larger than
// the bytes left are rejected before anything is allocated for them.
constexpr std::size_t min_run_bytes = 4;

bool same(const input::tick_command& a, const input::tick_command& b)
{
    return a.stick_x == b.stick_x && a.stick_y == b.stick_y && a.buttons == b.buttons;
}

bool read_header(byte_reader& in, replay_header& h)
{
    std::string_view m;
    std::uint16_t version = 0;
    if (!in.raw(m, magic.size(), "magic")) return false;
    if (m != magic) return in.fail_at(0, "not a replay file (bad magic)");
    std::size_t version_pos = in.pos();
    if (!in.u16(version, "format version")) return false;
    if (version != replay_format_version)
        return in.fail_at(version_pos, "format version " + std::to_string(version) + " is not supported (this is " +
                                           std::to_string(replay_format_version) + ")");
    std::uint64_t rate = 0, every = 0, count = 0;
    in.string(h.program_version, max_version_size, "program version");
    std::size_t game_pos = in.pos();
    in.string(h.game, max_game_size, "game id");
    if (in.ok() && h.game.empty()) return in.fail_at(game_pos, "the game id is empty");
    in.u64(h.seed, "seed");
    in.varint(rate, 1, 100000, "tick rate");
    in.varint(every, 1, max_hash_every, "hash interval");
    // A setting takes at least 3 bytes (a key of one byte, an empty value).
    in.varint(count, 0, std::min<std::uint64_t>(max_settings, in.remaining() / 3), "setting count");
    if (!in.ok()) return false;
    h.tick_rate = static_cast<std::uint32_t>(rate);
    h.hash_every = static_cast<std::uint32_t>(every);
    h.settings.resize(static_cast<std::size_t>(count));
    for (auto& [key, value] : h.settings) {
        std::size_t key_pos = in.pos();
        in.string(key, max_key_size, "setting key");
        if (in.ok() && key.empty()) return in.fail_at(key_pos, "a setting key is empty");
        in.string(value, max_value_size, "setting value");
    }
    return in.ok();
}

bool read_runs(byte_reader& in, replay& r)
{
    std::uint64_t count = 0;
    in.varint(r.ticks, 0, UINT64_MAX / 2, "tick count");
    if (!in.varint(count, 0, in.remaining() / min_run_bytes, "run count")) return false;
    r.runs.resize(static_cast<std::size_t>(count));
    std::uint64_t total = 0;
    for (auto& run : r.runs) {
        std::int64_t x = 0, y = 0;
        std::uint64_t buttons = 0;
        in.varint(run.length, 1, r.ticks - total, "run length");
        in.zigzag(x, INT16_MIN, INT16_MAX, "stick x");
        in.zigzag(y, INT16_MIN, INT16_MAX, "stick y");
        if (!in.varint(buttons, 0, UINT32_MAX, "buttons")) return false;
        run.command.stick_x = static_cast<std::int16_t>(x);
        run.command.stick_y = static_cast<std::int16_t>(y);
        run.command.buttons = static_cast<std::uint32_t>(buttons);
        total += run.length;
    }
    if (total != r.ticks)
        return in.fail("the runs cover " + std::to_string(total) + " ticks, not " + std::to_string(r.ticks));
    return true;
}

bool read_hashes(byte_reader& in, replay& r)
{
    std::uint64_t expected = r.ticks / r.header.hash_every + 1, count = 0;
    if (!in.varint(count, expected, expected, "hash count")) return false;
    if (count > in.remaining() / 8) return in.fail("file ends inside the hash trace");
    r.hashes.resize(static_cast<std::size_t>(count));
    for (auto& h : r.hashes) in.u64(h, "hash");
    return in.ok();
}

bool read_checksum(byte_reader& in, std::string_view bytes)
{
    std::size_t crc_pos = in.pos();
    std::uint32_t stored = 0;
    if (!in.u32(stored, "checksum")) return false;
    if (stored != crc32(bytes.substr(0, crc_pos))) return in.fail_at(crc_pos, "checksum mismatch (the file is damaged)");
    if (in.remaining() != 0) return in.fail("unexpected bytes after the checksum");
    return true;
}

}  // namespace

replay_recorder::replay_recorder(replay_header header) { replay_.header = std::move(header); }

void replay_recorder::start(std::uint64_t initial_hash)
{
    replay_.ticks = 0;
    replay_.runs.clear();
    replay_.hashes.assign(1, initial_hash);
}

void replay_recorder::record(const input::tick_command& command)
{
    if (replay_.runs.empty() || !same(replay_.runs.back().command, command))
        replay_.runs.push_back({command, 0});
    ++replay_.runs.back().length;
    ++replay_.ticks;
}

bool replay_recorder::hash_due() const
{
    return replay_.ticks % replay_.header.hash_every == 0 &&
           replay_.hashes.size() == replay_.ticks / replay_.header.hash_every;
}

void replay_recorder::record_hash(std::uint64_t hash)
{
    assert(hash_due());
    replay_.hashes.push_back(hash);
}

std::string encode_replay(const replay& r)
{
    assert(r.hashes.size() == r.ticks / r.header.hash_every + 1);
    byte_writer out;
    out.raw(magic);
    out.u16(replay_format_version);
    out.string(r.header.program_version);
    out.string(r.header.game);
    out.u64(r.header.seed);
    out.varint(r.header.tick_rate);
    out.varint(r.header.hash_every);
    out.varint(r.header.settings.size());
    for (const auto& [key, value] : r.header.settings) {
        out.string(key);
        out.string(value);
    }
    out.varint(r.ticks);
    out.varint(r.runs.size());
    for (const auto& run : r.runs) {
        out.varint(run.length);
        out.zigzag(run.command.stick_x);
        out.zigzag(run.command.stick_y);
        out.varint(run.command.buttons);
    }
    out.varint(r.hashes.size());
    for (auto h : r.hashes) out.u64(h);
    out.u32(crc32(out.bytes()));
    return out.bytes();
}

decoded_replay decode_replay(std::string_view bytes, std::string_view name)
{
    byte_reader in(bytes);
    replay r;
    if (read_header(in, r.header) && read_runs(in, r) && read_hashes(in, r) && read_checksum(in, bytes))
        return {std::move(r), {}};
    return {std::nullopt, std::string(name) + ": byte " + std::to_string(in.error_pos()) + ": " + in.error()};
}

input::tick_command replay_player::next()
{
    if (done()) return {};
    while (used_in_run_ == replay_.runs[run_].length) {
        ++run_;
        used_in_run_ = 0;
    }
    ++used_in_run_;
    ++tick_;
    return replay_.runs[run_].command;
}

std::string replay_mismatch::message() const
{
    char text[160];
    std::snprintf(text, sizeof text, "replay diverges at tick %llu: state hash %016llx, recorded %016llx",
                  static_cast<unsigned long long>(tick), static_cast<unsigned long long>(actual),
                  static_cast<unsigned long long>(expected));
    return text;
}

}  // namespace shell
