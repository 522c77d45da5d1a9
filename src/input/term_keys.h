// Keys from a terminal in raw mode (the terminal display mode): the byte
// stream of plain characters and escape sequences decoded into the same
// evdev key codes the action map uses.
//
// Two encodings. The legacy one every terminal sends reports presses only,
// and repeats while a key is held, so there a key counts as held until its
// repeats stop. Terminals with the kitty keyboard protocol (asked for by the
// terminal sink: CSI > 11 u, then CSI ? u to learn whether it took) send
// CSI code ; modifiers : event u for every key, press, repeat and release:
// once the terminal has answered that it reports event types, a key is held
// from its press to its release, and a focus loss (CSI O, focus reporting
// CSI ? 1004 h) lets every key go.
#pragma once

#include <bitset>
#include <cstdint>
#include <span>
#include <vector>

#include "input/evdev_codes.h"

namespace input {

class term_decoder {
public:
    // Decodes bytes read at time now_ns. An ESC with nothing after it in
    // the same read is the Escape key; a sequence cut by the end of a read
    // continues with the next one. Ctrl-C sets interrupted().
    void feed(std::span<const std::uint8_t> bytes, std::int64_t now_ns);

    // Keys held at now_ns: down and not yet released (kitty protocol with
    // event types), or seen within the hold time (legacy: 600 ms after a
    // first press, to bridge the terminal's autorepeat delay; 120 ms once it
    // repeats).
    std::bitset<ev::key_count> held(std::int64_t now_ns) const;
    // Keys pressed since the last call.
    std::bitset<ev::key_count> take_pressed();
    bool interrupted() const { return interrupted_; }
    // The terminal answered that it sends key release events.
    bool reports_releases() const { return releases_; }
    // Kitty release events and focus losses so far (keys let go before
    // their hold time).
    std::uint64_t let_go() const { return let_go_; }
    // Bytes that were not a key this decoder knows (logged by the caller).
    std::uint64_t unknown() const { return unknown_; }

private:
    struct csi;
    void press(int code, std::int64_t now_ns);
    void key_event(int code, int event, std::int64_t now_ns);
    void apply(const csi& c, std::int64_t now_ns);
    std::size_t sequence(std::span<const std::uint8_t> b, std::int64_t now_ns);

    struct seen {
        std::int64_t last = INT64_MIN;
        bool repeating = false;
        bool down = false;  // pressed, release not seen yet (kitty protocol)
    };
    std::vector<seen> keys_ = std::vector<seen>(ev::key_count);
    std::bitset<ev::key_count> pressed_;
    std::vector<std::uint8_t> partial_;
    bool interrupted_ = false;
    bool releases_ = false;
    std::uint64_t let_go_ = 0;
    std::uint64_t unknown_ = 0;
};

}  // namespace input
