// Drawing the AdS world: the ship's present slice in the Poincare or the Klein disk, and the HUD.
//
// Every tile corner and every object vertex is a worldline (tile points stay put: they move by
// M^t; object vertices move rigidly with their body); what is drawn is where each worldline
// crosses the ship's present slice, so simultaneity is the ship's own.
#pragma once

#include <vector>

#include "ads/world.h"
#include "render/painter.h"

namespace ads {

enum class projection : std::uint8_t { poincare, klein };

struct view_options {
    projection model = projection::poincare;
    std::int64_t draw_per_frame = 200, draw_per_frame_equal = 200;
};

// Where the static point y (in S, relative to the tile frame `tile`) is on the ship's slice:
// the point of S in the ship's frame.
math::vec4 tile_point_on_slice(const math::shift_matrix& ship_inverse, const math::shift_matrix& tile,
                               const math::vec4& y);

// The disk coordinates (unit disk) of a point y of S.
std::pair<double, double> disk_point(const math::vec4& y, projection model);

// The corners of a tile's heptagon in its own frame (points of S).
const std::vector<math::vec4>& tile_corners();

// How many tiles a frame draws under the budgets (nearest first, ties at the last distance
// up to the extra budget).
std::size_t tiles_to_draw(const world& w, const view_options& v);

void draw_world(render::painter& p, const world& w, const view_options& v);

}  // namespace ads
