// PNG files of frames (libpng): writing a frame, reading one back into a canvas.
#pragma once

#include <string>

#include "render/canvas.h"

namespace platform {

// Writes `image` (working format 0x00RRGGBB) as an 8-bit RGB PNG at `path`.
// On failure returns false and sets `error` to one line naming the file.
bool write_png(const std::string& path, const render::image_view& image, std::string& error);

// Reads any PNG (grey, palette, 16-bit and alpha are converted; alpha is
// dropped) into `out`, replacing its contents. On failure returns false,
// leaves `out` untouched and sets `error` to one line naming the file.
bool read_png(const std::string& path, render::canvas& out, std::string& error);

}  // namespace platform
