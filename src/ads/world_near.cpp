// The tiles near the ship: their frames, their generation a few per tick, and the bodies and
// walls the collisions test.
//
// Generation is budgeted: each tick fills at most ads.gen_per_tick of the near tiles not yet
// filled, nearest first. What a tile holds depends only on its address (generate.h), so the
// budget changes only when a tile appears, and that is a function of the ticks, never of the
// frames drawn. Until a tile is filled it is skipped entirely (no walls, no objects), as in the
// reference.
#include "ads/generate.h"
#include "ads/world_parts.h"

namespace ads {
namespace {

void add_tile_contents(world& w, std::int32_t near_index)
{
    const tiling::placed_tile& p = w.near[near_index];
    const tile_state& s = tile_at(w, p.tile);
    if (!s.generated) return;
    if (s.kind != wall::none)
        w.walls_near.push_back({near_index, math::wrapped(math::inverse(p.frame))});
    auto found = w.at_tile.find(p.tile);
    if (found == w.at_tile.end()) return;
    for (std::int32_t r : found->second) {
        math::shift_matrix f = p.frame * w.objects[r].where.at;
        w.bodies_near.push_back({r, f, math::isometry_inverse(math::ads_signature, math::wrapped(f))});
    }
}

}  // namespace

void refresh_near(world& w)
{
    w.near = tiling::tiles_around(w.tiles, w.ship.tile, near_radius);
    w.near_index.clear();
    w.bodies_near.clear();
    w.walls_near.clear();
    for (std::size_t i = 0; i < w.near.size(); ++i) {
        w.near_index[w.near[i].tile] = static_cast<std::int32_t>(i);
        restore_tile(w, w.near[i].tile);  // a forgotten tile made again: its state and objects back
        add_tile_contents(w, static_cast<std::int32_t>(i));
    }
}

void generate_some(world& w)
{
    std::int64_t budget = w.r.gen_per_tick;
    for (std::size_t i = 0; i < w.near.size() && budget > 0; ++i) {
        tiling::tile_id t = w.near[i].tile;
        if (tile_at(w, t).generated) continue;
        generate_tile(w, t);
        --budget;
        // The new tile's bodies and walls join the near lists with the tile's frame.
        add_tile_contents(w, static_cast<std::int32_t>(i));
    }
}

}  // namespace ads
