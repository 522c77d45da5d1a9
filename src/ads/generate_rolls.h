// The seeded generators of map generation: one per (map key, tile address, purpose).
#pragma once

#include <string_view>

#include "ads/world.h"
#include "shell/state_hash.h"

namespace ads {

// What a generator rolls; each purpose has its own stream so adding one never shifts another.
enum class roll : std::uint64_t { land = 1, objects = 2, cluster = 3, gate = 4, gate_resource = 5, turrets = 6, rock_again = 7 };

inline shell::rng address_generator(const world& w, std::string_view address, roll purpose)
{
    shell::state_hash h;
    h.add(w.map_key);
    h.add(static_cast<std::uint64_t>(purpose));
    h.add(address);
    return shell::rng(h.value(), 7);
}

inline shell::rng tile_generator(const world& w, tiling::tile_id t, roll purpose)
{
    return address_generator(w, w.tiles.address(t), purpose);
}

}  // namespace ads
