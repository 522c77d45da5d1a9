// The games built into this program. The AdS and dS games are added here
// (ads::make_game, ds::make_game) once they exist; until then no game is
// built in, the game choice offers none and --game names none.
#include "app/games.h"

namespace app {

shell::game_factory built_in_games()
{
    return [](std::string_view) -> std::unique_ptr<shell::game> { return nullptr; };
}

std::vector<std::string> built_in_game_ids() { return {}; }

}  // namespace app
