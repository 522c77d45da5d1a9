// The games built into this program, by id ("ads", "ds").
#pragma once

#include <string>
#include <vector>

#include "shell/startup.h"

namespace app {

// Builds a game by id, or null for an id that is not built in.
shell::game_factory built_in_games();
// The ids built_in_games() can build, in the order of the game-choice menu.
std::vector<std::string> built_in_game_ids();

}  // namespace app
