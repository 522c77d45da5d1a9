// Headless sinks: frames into PNG or raw files (see headless.cpp).
#pragma once

#include <memory>
#include <string>

#include "host/video.h"
#include "render/convert.h"

namespace platform {

struct dump_options {
    std::string dir = "relhell-frames";
    int every = 1;                     // keep frames 0, every, 2*every, ...
    int width = 640, height = 480;     // the picture the game draws
    render::rotation rotate = render::rotation::r0;
    bool png = true;                   // else raw bytes in raw_format
    render::pixel_format raw_format = render::pixel_format::xrgb8888;
    bool dither = true;
};

// Creates `dir` (and its parents) and writes DIR/banner.txt, the sink's
// one-line description. Frames go to DIR/frame-NNNNNN.png or .raw (NNNNNN
// the frame number). Returns null with a one-line `error` when the folder
// cannot be made.
std::unique_ptr<host::frame_sink> open_dump(const dump_options& o, std::string& error);

// Screen read-back for the fb and DRM sinks: creates `dir` and writes
// `banner` into DIR/banner.txt. False with a one-line `error` on failure.
bool start_readback(const std::string& dir, const std::string& banner, std::string& error);

// Writes DIR/frame-NNNNNN.raw: `height` rows of `width` pixels in `format`
// taken `stride` bytes apart from `first` (the visible area of a screen),
// packed, with the .geometry sidecar of rawdump.h, so it compares byte for
// byte with a raw dump of the same format and fbdump2png reads it.
bool write_readback(const std::string& dir, long long frame, const unsigned char* first, std::size_t stride, int width,
                    int height, render::pixel_format format, std::string& error);

}  // namespace platform
