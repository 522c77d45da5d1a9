// The games built into this program: the anti-de Sitter game (src/ads) and
// the de Sitter game (src/ds), both drawable (shell::drawable).
#include "app/games.h"

#include "ads/game.h"
#include "ds/game.h"

namespace app {

shell::game_factory built_in_games()
{
    return [](std::string_view id) -> std::unique_ptr<shell::game> {
        if (id == "ads") return ads::make_game();
        if (id == "ds") return ds::make_game();
        return nullptr;
    };
}

std::vector<std::string> built_in_game_ids() { return {"ads", "ds"}; }

}  // namespace app
