// Exploring the tessellation: rings around the origin tile and walks given by relative turns.
#pragma once

#include <cstdint>
#include <vector>

#include "tiling/tessellation.h"

namespace tiling {

// How many tiles lie at each tile distance 0..radius from the origin tile (generating them).
std::vector<std::int64_t> ring_sizes(tessellation& tiles, int radius);

// Where a walk has got to: the tile and the edge it was entered by (-1 before the first step).
struct walker {
    tile_id tile = origin_tile;
    int entry = -1;
};

// One step: the first crosses edge 0 of the tile, each later one edge (entry + k) mod 7; k = 0
// goes back the way it came.
walker step(tessellation& tiles, walker w, int k);

}  // namespace tiling
