// What the shell needs to show a game: it draws what the player sees now.
//
// Kept apart from shell::game, which is the pure simulation: drawing reads
// the state (and the game's view options) but never changes what a replay
// or a state hash sees.
#pragma once

#include "render/painter.h"

namespace shell {

class drawable {
public:
    virtual ~drawable() = default;
    // Draws the whole frame (view, HUD, messages) into the painter's target,
    // whatever its size (320x240 to 3840x2160).
    virtual void draw(render::painter& p) const = 0;
};

}  // namespace shell
