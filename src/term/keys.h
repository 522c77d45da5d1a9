// Terminal keyboard: raw-mode bytes into key events, key events into held
// keys (terminals send no key-up), held keys into a tick_command.
//
// Pure: no tty here, so the decoder can be tested and fuzzed on byte strings.
// Where the terminal speaks the kitty keyboard protocol with event types
// (CSI > 3 u was sent), real presses, repeats and releases arrive and no
// guessing is needed; elsewhere a key counts as held until its auto-repeat
// stops, see key_hold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "input/actions.h"

namespace term {

// Key codes: printable ASCII for characters (letters lowercased), control
// bytes for Enter ('\r'), Tab, Escape (0x1b), Backspace (0x7f), Ctrl-C (0x03),
// and the four arrows above ASCII.
enum : std::uint8_t {
    key_ctrl_c = 0x03,
    key_tab = '\t',
    key_enter = '\r',
    key_escape = 0x1b,
    key_space = ' ',
    key_backspace = 0x7f,
    key_up = 0x80,
    key_down,
    key_left,
    key_right,
};

enum class key_phase : std::uint8_t { press, repeat, release };

struct key_event {
    std::uint8_t code = 0;
    key_phase phase = key_phase::press;
    bool operator==(const key_event&) const = default;
};

// Incremental decoder: sequences may be split across reads.
class key_decoder {
public:
    // Decodes `n` bytes and appends the events to `out`. An incomplete escape
    // sequence at the end is kept for the next call.
    void feed(const char* bytes, std::size_t n, std::vector<key_event>& out);

    // No byte followed for a while: a lone pending ESC was the Escape key.
    void flush(std::vector<key_event>& out);

    bool pending() const { return !pending_.empty(); }

private:
    // Decodes one sequence at the start of pending_; returns the bytes used,
    // 0 when more bytes are needed.
    std::size_t decode_one(std::vector<key_event>& out, bool at_end);

    std::string pending_;
};

// Which keys are down, guessed from presses and auto-repeats.
//
// A first press holds the key for the auto-repeat delay (learned: the gap
// between a press and its first repeat, initially 550 ms), so a key held down
// stays held through the silence before the repeats start. Once repeats flow,
// the key stays held for 3 repeat intervals (at least 60 ms) after the last
// one. A release event (kitty protocol) ends the hold at once, and once the
// terminal has sent any release the guessing is switched off.
class key_hold {
public:
    void apply(const key_event& e, std::int64_t now_ns);
    bool held(std::uint8_t code, std::int64_t now_ns) const;
    std::int64_t learned_delay_ns() const { return delay_ns_; }

private:
    struct key_state {
        std::int64_t first_ns = -1;  // press that started this hold
        std::int64_t last_ns = -1;   // latest press or repeat
        std::int64_t until_ns = -1;  // held while now < until_ns
        int repeats = 0;
        bool down = false;           // exact state, when releases are reported
    };
    key_state keys_[256];
    std::int64_t delay_ns_ = 550'000'000;
    bool exact_ = false;
};

// The game actions of the held keys: arrows/WASD thrust (and move in menus),
// z/x rotate, space fires, Enter is OK and start, Esc/Backspace back, p pause,
// v view, Tab projection, c coin, q or Ctrl-C quit.
input::tick_command to_command(const key_hold& keys, std::int64_t now_ns);

}  // namespace term
