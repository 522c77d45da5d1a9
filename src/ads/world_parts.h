// The pieces of one AdS tick, shared by the files that implement them (not for the views).
#pragma once

#include "ads/world.h"

namespace ads {

// Near tiles and their contents (world_near.cpp).
void generate_some(world& w);  // at most gen_per_tick ungenerated near tiles, nearest first

// Collisions (world_contacts.cpp). The ship's worldline in this tick is f0 M^u O, u in [0, dt];
// f1 = its frame at the end of the tick, whose present slice the missiles fly up to.
void ship_contacts(world& w, const math::shift_matrix& f0, const math::shift_matrix& f1, double dt);
void advance_missiles(world& w, const math::shift_matrix& f1);
// The turrets' missiles against solid, destructible and Great Wall tiles up to the slice f1
// (before the ship's contacts, so that a missile stopped by a wall never reaches the ship); a
// destructible wall is destroyed from the hit on, as by the player's missiles.
void turret_missiles_at_walls(world& w, const math::shift_matrix& f1);

// Turrets (turret.cpp): each near turret fires at its own integer proper times that fall
// between the ship's present slices f0 and f1.
void run_turrets(world& w, const math::shift_matrix& f0, const math::shift_matrix& f1);

// Cosmetic particles (particles.cpp), from the cosmetic stream only.
void emit_debris(world& w, tiling::tile_id tile, const math::shift_matrix& from, std::uint32_t colour, double mean);
void emit_exhaust(world& w, double dv);
void prune_particles(world& w);

// Resources (world_contacts.cpp): a tank of the content, capped at the maximum; a treasure +1.
void gain(world& w, content c);

}  // namespace ads
