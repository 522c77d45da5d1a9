// The tiles an observer away from the ship sees beyond the ship's neighbourhood.
//
// The simulation holds the tiles within near_radius steps of the ship (world::near); a paused
// camera (or a replay's free camera) moved farther looks at tiles the map made earlier (the
// ship passed by them, or the generator looked at them) but that are no longer simulated. They
// are found by walking the links the tessellation already knows (known_neighbour, which never
// makes a tile): from the ship's tile towards the observer, to the tile whose centre is nearest
// on the observer's slice, and then every known tile within near_radius steps of that one. Their
// frames are composed along the walk (the levels make every path agree), relative to the ship's
// tile as world::near's are. Nothing here changes the world.
#pragma once

#include <unordered_map>
#include <vector>

#include "ads/world.h"

namespace ads {

struct beyond_tiles {
    std::vector<tiling::placed_tile> tiles;  // not in world::near; frames relative to the ship's tile
    std::unordered_map<tiling::tile_id, std::size_t> index;  // into tiles
    // The rocks, turrets and resources homed in those tiles (filled tiles only).
    std::vector<world::near_body> bodies;

    void clear() { tiles.clear(), index.clear(), bodies.clear(); }
    // The frame of a tile relative to the ship's tile: near, or one of these; null otherwise.
    const math::shift_matrix* frame_of(const world& w, tiling::tile_id t) const;
};

// The tiles beyond world::near that an observer at `eye` (its frame relative to the ship's tile)
// sees, into `out` (emptied first). Empty when the tile nearest the observer is the ship's.
void find_tiles_beyond(const world& w, const math::shift_matrix& eye, beyond_tiles& out);

}  // namespace ads
