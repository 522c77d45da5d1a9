// The de Sitter game's background picture from a file: an equirectangular PNG (longitude
// across, polar angle from the home star down) named by the setting view.ds_texture_file or,
// overriding it, the environment variable RELHELL_DS_TEXTURE; decoded with libpng (png.cpp)
// and handed to every dS game the factory builds.
#pragma once

#include <string>

#include "shell/settings.h"
#include "shell/startup.h"

namespace platform {

// With RELHELL_DS_TEXTURE set and not empty, or else view.ds_texture_file not empty, reads that
// file once and wraps `games` so that each dS game it builds draws that picture; with neither,
// `games` is left alone (the built-in picture). Called by main before the first game. A file
// that cannot be read or decoded gives false and a one-line error naming the variable or the
// setting and the file.
bool with_ds_texture(shell::game_factory& games, const shell::settings& s, std::string& error);

}  // namespace platform
