// The terminal sink and the terminal keyboard (see term.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "host/video.h"
#include "input/actions.h"
#include "term/screen.h"

namespace platform {

struct term_options {
    int out_fd = 1;              // the terminal drawn on
    int in_fd = 0;               // its keyboard; -1 for none
    term::color_mode colors = term::color_mode::truecolor;
    bool kitty_keys = true;      // ask for the kitty keyboard protocol (key releases); the legacy encoding still works
};

// The colours this terminal says it has: 24-bit when COLORTERM is
// "truecolor" or "24bit" (or TERM names a direct-colour entry), else 256.
term::color_mode detect_colors();

class term_sink : public host::frame_sink {
public:
    ~term_sink() override = default;
    // The keyboard's raw bytes waiting now (never blocks), for the input
    // layer's terminal decoder (platform::input_terminal_bytes, input/term_keys.h).
    virtual std::size_t read_keyboard(std::uint8_t* out, std::size_t size) = 0;
};

// Opens the terminal sink: raw mode, alternate screen, hidden cursor.
// Returns null and sets `error` (one line) when out_fd is no terminal.
std::unique_ptr<term_sink> open_term(const term_options& options, std::string& error);

}  // namespace platform
