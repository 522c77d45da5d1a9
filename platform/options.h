// The command line of build/relhell (the output part of it).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "render/convert.h"
#include "term/screen.h"

namespace platform {

enum class output_kind { automatic, fb, drm, term, png, raw, null };

struct options {
    output_kind output = output_kind::automatic;
    std::string fb_device = "/dev/fb0";
    std::string drm_device = "/dev/dri/card0";
    render::rotation rotate = render::rotation::r0;
    bool rotate_given = false;       // --rotate on the command line (else display.rotate)
    bool dither = true;
    bool vsync = true;
    bool console = true;             // take over the VT (graphics mode, keyboard off)
    bool kitty_keys = true;          // terminal: ask for the kitty keyboard protocol (--legacy-keys: no)
    long long frames = -1;           // stop after this many frames; -1: run until quit
    std::uint32_t seed = 1;
    int width = 640;                 // picture size of png/raw/null
    int height = 480;
    std::string dump_dir = "relhell-frames";
    bool dump_given = false;         // --dump-dir given: fb/drm also dump what the screen holds
    int dump_every = 1;
    render::pixel_format raw_format = render::pixel_format::xrgb8888;
    int fps = 0;                     // frame rate of unpaced sinks; 0: 30 in a terminal, else 60
    bool colors_given = false;
    term::color_mode colors = term::color_mode::truecolor;
    bool print_hashes = false;       // "frame N hash H" on stdout for every frame
    bool help = false;
    bool version = false;
};

// Fills `o` from argv. On a bad option returns false with `error` set to
// one line naming the option and what was wrong.
bool parse_options(int argc, const char* const* argv, options& o, std::string& error);
// "0", "90", "180" or "270" (degrees clockwise); false for anything else.
bool parse_rotation(std::string_view degrees, render::rotation& out);

// The --help text.
const char* usage_text();

}  // namespace platform
