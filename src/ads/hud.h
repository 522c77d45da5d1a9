// The AdS HUD: resource bars with ticks, the treasures, and messages, scaled to the screen.
#pragma once

#include <string>

#include "ads/view.h"
#include "render/painter.h"

namespace ads {

// The text scale of the HUD for a target (the built-in font is 10x20): one per 360 rows and
// 640 columns, at least 1: 1 at 320x240 and 640x480, 2 at 1280x720, 3 at 1920x1080, 6 at 4K.
int hud_scale(const render::image_view& t);

// Bars for hull, ammo, fuel and oxygen: ticks at every unit on the top half (1 for hull and
// ammo, tau for fuel and oxygen, when there are at most 76 of them) and at every tank's worth,
// counted from the full end, on the bottom half; then the three treasures and the messages.
// At the bottom: `status` (when there is room for its own line above the view's name, else
// after the name) and the view's name, which says who looks (`seer`, empty for the ship).
void draw_hud(render::painter& p, const world& w, const view_options& v, const std::string& status = {},
              const std::string& seer = {});

// The view's name at the bottom of the HUD, e.g. "Poincare, past light cone: what the ship
// sees"; `brief` for narrow screens ("Poincare, past").
std::string view_name(const view_options& v, const std::string& seer, bool brief);

}  // namespace ads
