// Objects anchored to tiles, and re-anchoring them to the tile that contains them.
//
// Every AdS thing (ship, rock, missile, view centre) is kept as (tile, shift matrix relative to
// the tile's lifted frame), so its numbers stay small however far from the origin tile it is.
// The point at.T O (canonical, in S) is in tile t when the H^2 point it stands for (same
// direction, twice the distance) is nearer to the centre of t's heptagon than to any
// neighbour's centre: the heptagons of a regular tessellation are the Voronoi cells of their
// centres. The tile of the cover point M^h y is the tile of y (tiles are tubes along M^t).
#pragma once

#include "math/ads.h"
#include "tiling/tessellation.h"

namespace tiling {

struct anchored {
    tile_id tile = origin_tile;
    math::shift_matrix at;
};

// The edge across which a point y of S (y[2] = 0) leaves the tile centred at O, or -1 when the
// heptagon contains it: the edge whose neighbour centre is nearest, if nearer than O.
int exit_edge(const math::vec4& y);

// Moves the object across exit edges, one tile at a time, until its point is inside its tile;
// the cover element it stands for does not change. Returns the number of crossings. A state
// that is no point of AdS (NaN, or a null vector far beyond double precision) stops after a
// bounded walk instead of walking for ever.
int reanchor(tessellation& tiles, anchored& a);

// The tile containing the cover point f O, with f relative to that tile's frame.
anchored locate(tessellation& tiles, const math::shift_matrix& f);

}  // namespace tiling
