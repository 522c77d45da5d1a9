// Rings and relative walks on the lazily generated tessellation.
#include "tiling/explore.h"

namespace tiling {

std::vector<std::int64_t> ring_sizes(tessellation& tiles, int radius)
{
    // Ring n + 1 is the set of neighbours at distance n + 1 of ring n. A tile of ring n + 1 has
    // one or two neighbours in ring n; it is counted from its tree parent only (edge 0).
    std::vector<std::int64_t> sizes;
    std::vector<tile_id> ring{origin_tile}, next;
    for (int n = 0; n <= radius; ++n) {
        sizes.push_back(static_cast<std::int64_t>(ring.size()));
        if (n == radius) break;
        next.clear();
        for (tile_id t : ring)
            for (int e = 0; e < sides; ++e) {
                tile_id u = tiles.neighbour(t, e);
                if (tiles.distance(u) == n + 1 && tiles.back_edge(t, e) == 0) next.push_back(u);
            }
        ring.swap(next);
    }
    return sizes;
}

walker step(tessellation& tiles, walker w, int k)
{
    int e = w.entry < 0 ? 0 : edge_add(w.entry, k);
    return {tiles.neighbour(w.tile, e), tiles.back_edge(w.tile, e)};
}

}  // namespace tiling
