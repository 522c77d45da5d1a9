// The parameters of the two games and of the shell, with the reference
// game's defaults and ranges (Relative Hell 1.1; see README.md, settings).
#pragma once

#include "shell/settings.h"

namespace shell {

// Defines every setting in `s` (which must not hold any of them yet).
void define_game_settings(settings& s);

}  // namespace shell
