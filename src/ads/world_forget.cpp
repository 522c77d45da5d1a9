// The working set: forgetting tiles far from the ship, and giving them back when reached.
//
// What the simulation reads of a tile is either a pure function of its key (land, walls, rocks:
// generate.h) or kept here: whether it was filled, what changed on it (a destructible wall's
// destruction time) and the objects homed in it (never deleted). The simulation reaches tiles
// only within near_radius steps of the ship (collisions, turrets, generation budget); the
// generator looks a few steps beyond but only at pure functions of the keys, so any tile it
// needs is simply made again. The ship's history, the missiles in flight and the particles keep
// their tiles (their ids are read later). So forgetting every other tile beyond keep_radius
// (>= near_radius) steps changes no state, only which ids name the tiles made again; the state
// hash names tiles by key.
#include <algorithm>

#include "ads/world.h"
#include "shell/state_hash.h"

namespace ads {

void record_event(world& w, const event& e)
{
    w.events.push_back(e);
    shell::state_hash h;
    h.add(w.events_digest);
    h.add(static_cast<std::uint32_t>(e.what));
    h.add(e.a);
    bool tile = e.what == event::type::wall_hit || e.what == event::type::wall_crash;
    if (tile) h.add(w.tiles.key(e.b));
    else h.add(e.b);
    h.add(e.time_a), h.add(e.time_b);
    w.events_digest = h.value();
}

namespace {

constexpr int filter_bits = 20;

void mark_parked(world& w, std::uint64_t key)
{
    if (w.parked_filter.empty()) w.parked_filter.assign(std::size_t{1} << (filter_bits - 6), 0);
    std::uint64_t b = key >> (64 - filter_bits);
    w.parked_filter[b >> 6] |= std::uint64_t{1} << (b & 63);
}

bool maybe_parked(const world& w, std::uint64_t key)
{
    if (w.parked_filter.empty()) return false;
    std::uint64_t b = key >> (64 - filter_bits);
    return (w.parked_filter[b >> 6] >> (b & 63)) & 1;
}

std::vector<tiling::tile_id> roots(world& w)
{
    std::vector<tiling::tile_id> keep;
    tiling::tiles_nearby around(w.tiles, w.ship.tile, std::max(w.r.keep_radius, near_radius));  // no frames needed
    for (std::size_t i = 0; i < around.size(); ++i) keep.push_back(around.tile(i));
    for (const ship_record& r : w.history) keep.push_back(r.state.tile);
    for (std::int32_t k : w.flying) keep.push_back(w.objects[k].where.tile);
    for (const particle& q : w.particles) keep.push_back(q.where.tile);
    return keep;
}

}  // namespace

void forget_far_tiles(world& w)
{
    if (static_cast<std::int64_t>(w.tiles.size()) <= std::max(w.r.forget_above, w.forget_at)) return;
    std::vector<tiling::tessellation::forgotten> gone = w.tiles.retain(roots(w));
    w.forget_at = 2 * static_cast<std::int64_t>(w.tiles.size());
    if (gone.empty()) return;
    w.forgotten += static_cast<std::int64_t>(gone.size());
    tiling::tile_id top = 0;
    for (const auto& g : gone) top = std::max(top, g.id);
    // The key of each forgotten id (0: not forgotten), to park its objects below.
    std::vector<std::uint64_t> key_of(static_cast<std::size_t>(top) + 1, 0);
    std::vector<bool> is_gone(static_cast<std::size_t>(top) + 1, false);
    for (const auto& g : gone) {
        key_of[g.id] = g.key, is_gone[g.id] = true;
        if (static_cast<std::size_t>(g.id) < w.land_memo.size()) w.land_memo[g.id] = -1;
        w.at_tile.erase(g.id);
        auto info = w.tile_info.find(g.id);
        if (info == w.tile_info.end()) continue;
        w.parked[g.key].state = info->second;
        mark_parked(w, g.key);
        w.tile_info.erase(info);
    }
    // Objects in index order, so a tile given back lists them as it did.
    for (std::size_t i = 0; i < w.objects.size(); ++i) {
        tiling::tile_id& home = w.objects[i].where.tile;
        if (home < 0 || home > top || !is_gone[home]) continue;
        w.parked[key_of[home]].objects.push_back(static_cast<std::int32_t>(i));
        mark_parked(w, key_of[home]);
        home = -1;
    }
}

void restore_tile(world& w, tiling::tile_id t)
{
    if (w.parked.empty() || !maybe_parked(w, w.tiles.key(t)) || w.tile_info.count(t)) return;
    auto found = w.parked.find(w.tiles.key(t));
    if (found == w.parked.end()) return;
    if (found->second.state.generated) w.tile_info[t] = found->second.state;
    for (std::int32_t k : found->second.objects) {
        object& o = w.objects[k];
        o.where.tile = t;
        if (o.what == kind::rock || o.what == kind::turret || o.what == kind::resource) w.at_tile[t].push_back(k);
    }
    w.parked.erase(found);
}

}  // namespace ads
