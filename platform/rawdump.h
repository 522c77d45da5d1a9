// Raw framebuffer dumps: the bytes of a screen as they sit in /dev/fb0, with
// a one-line sidecar file "<dump>.geometry" describing them:
//     fbdump width=1280 height=720 stride=5120 format=rgb565
// (stride in bytes; format as render::format_name).
#pragma once

#include <cstddef>
#include <string>

#include "render/canvas.h"
#include "render/convert.h"

namespace platform {

struct dump_geometry {
    int width = 0;
    int height = 0;
    std::size_t stride = 0;  // bytes from one row to the next
    render::pixel_format format = render::pixel_format::xrgb8888;
};

// Converts `image` to `format` (rows packed, dithered if asked) and writes
// it to `path`, and its geometry to `path`.geometry.
bool write_raw_dump(const std::string& path, const render::image_view& image, render::pixel_format format, bool dither,
                    std::string& error);

// Reads the sidecar written by write_raw_dump.
bool read_geometry(const std::string& sidecar, dump_geometry& out, std::string& error);

// Decodes the screen at byte `offset` of the file at `path` (e.g. a later
// page of a double-buffered /dev/fb0 copy). The file must hold every row.
bool read_raw_dump(const std::string& path, const dump_geometry& geometry, std::size_t offset, render::canvas& out,
                   std::string& error);

}  // namespace platform
