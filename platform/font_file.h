// Loading console fonts from files (.psf or gzip-compressed .psf.gz).
#pragma once

#include <string>

#include "render/font.h"

namespace platform {

// Reads the PSF font at `path`. When it cannot be read or is malformed,
// returns the built-in font and sets `error` to one line naming the file
// and the fault; `error` is empty on success.
render::font load_font(const std::string& path, std::string& error);

}  // namespace platform
