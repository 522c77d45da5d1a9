// Opening the frame sink the options ask for, or choosing one.
#pragma once

#include <memory>
#include <string>

#include "host/video.h"
#include "options.h"
#include "term.h"

namespace platform {

struct opened_output {
    std::unique_ptr<host::frame_sink> sink;
    term_sink* keyboard = nullptr;  // the same object, when the sink is the terminal
    output_kind kind = output_kind::null;
};

// Opens o.output, or for output_kind::automatic the first that works of:
// the framebuffer (when standard input is a Linux VT and o.fb_device opens),
// the terminal (when standard output is a terminal), png dumps.
// Returns false with a one-line `error` when a forced sink cannot start.
bool open_output(const options& o, opened_output& out, std::string& error);

// Whether the sink only writes files or nothing (it runs in lockstep, as
// fast as it can, and stops by itself).
bool is_headless(output_kind kind);

}  // namespace platform
