// The de Sitter game's background picture from a file: RELHELL_DS_TEXTURE=FILE names an
// equirectangular PNG (longitude across, polar angle from the home star down), decoded with
// libpng (png.cpp) and handed to every dS game the factory builds.
#pragma once

#include <string>

#include "shell/startup.h"

namespace platform {

// With RELHELL_DS_TEXTURE set and not empty, reads the file once and wraps `games` so that each
// dS game it builds draws that picture; unset, `games` is left alone (the built-in picture).
// Called by main before the first game. A file that cannot be read or decoded gives false and
// a one-line error naming it.
bool with_ds_texture(shell::game_factory& games, std::string& error);

}  // namespace platform
