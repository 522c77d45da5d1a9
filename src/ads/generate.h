// Lazy, seeded generation of the map's contents: each tile's land and its rocks.
//
// A tile's contents depend only on the map key (drawn once from the gameplay stream) and the
// tile's address, never on the order in which tiles are reached.
#pragma once

#include "ads/world.h"

namespace ads {

// The land of a tile. Lands come in regions: the subtrees of the tile tree rooted every three
// rings. The start region is Space Roads (as in the reference); every other region draws
// uniformly one of the three lands that differ from its parent region's.
land land_of(const world& w, tiling::tile_id t);

// Generates a tile's rocks the first time it is asked: Poisson(rock_density) in the Asteroid
// Field, each placed uniformly by area inside the heptagon, with a uniform phase, orientation
// and rapidity below the maximum, and a content drawn 1/6 each as in the reference.
void generate_tile(world& w, tiling::tile_id t);

}  // namespace ads
