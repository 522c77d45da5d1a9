// Drawing one game's frame outside the application (headless dumps).
#pragma once

#include "render/painter.h"
#include "shell/game.h"

namespace app {

// The game's own picture when it is a shell::drawable, else its state as
// text (what its trace record says), on the menus' background. `cleared`:
// the canvas already holds that background (the application's frame, or
// the present's clear), so it is not written twice.
void draw_game_frame(render::painter& p, const shell::game& g, bool cleared = false);

}  // namespace app
