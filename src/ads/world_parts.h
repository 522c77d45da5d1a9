// The pieces of one AdS tick, shared by the files that implement them (not for the views).
#pragma once

#include <optional>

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

// The first contact of the disk of radius `radius` about F M^s O (s in [lo, hi]) with the wall
// of a tile (frame and its wrapped inverse in F's coordinates), while the wall stands there (a
// gate: while closed; `missile`: only walls that stop missiles). Returns s and the tile time
// (world_walls.cpp).
struct wall_contact {
    double s, tile_time;
};
std::optional<wall_contact> tile_wall_contact(const world& w, tiling::tile_id tile, const math::shift_matrix& frame,
                                              const math::mat4& inverse, const math::shift_matrix& f,
                                              const math::mat4& mover, double radius, double lo, double hi,
                                              bool missile);

// The ship's body in a tick whose frame starts at f0: its hull at the heading, moving by M^u
// (world_walls.cpp). Under R^u_34 = M^u spin_to(u) the heading turns by -u with the map, so
// the hull's points move by M^u too.
math::shift_matrix ship_body(const world& w, const math::shift_matrix& f0);

// The first contact of the ship's hull (frame `ship` at u = 0, moving by M^u) with the wall of
// a near tile while it stands (world_walls.cpp), for u in [lo, hi]: the ship's proper time
// and the tile time of the touching corner's event. mover_lo: the ship's frame at u = lo,
// wrapped (the broad phase starts there).
std::optional<wall_contact> hull_against_wall(const world& w, const world::near_wall& wall,
                                              const math::shift_matrix& ship, const math::mat4& mover_lo, double lo,
                                              double hi);

// The first s in [lo, hi] at which a player's missile on the path G M^s O (mover = G wrapped)
// enters the tube of a rock or a turret (body_inverse: the inverse of the body's frame, wrapped,
// a matrix of R^4): the disk of the outline's radius first (it holds the outline, and costs a
// few dozen operations), then, from where the path enters that disk, the drawn outline's pieces
// (collide_shape.h), as the reference tests the missile's centre against the polygon
// (world_contacts.cpp).
std::optional<double> missile_into_body(const world& w, kind k, const math::mat4& body_inverse,
                                        const math::mat4& mover, double lo, double hi);

// Missiles beyond the near tiles (world_far.cpp). list_passage files a new rock or turret under
// every tile its body ever touches (world::passing). far_flight follows a missile's path
// F M^s O (F relative to the tile `start`), s in [from, to], tile by tile, and returns the first
// wall of a filled tile that is not near, or body not homed near, that it meets.
void list_passage(world& w, std::int32_t index);
struct far_hit {
    std::int32_t index;           // the body, or -1 for the tile's wall
    tiling::tile_id tile;         // the tile the missile was in
    math::shift_matrix body;      // the body's frame relative to that tile
    double s, other_time;         // the missile's proper time; the body's or the tile's
};
std::optional<far_hit> far_flight(world& w, tiling::tile_id start, const math::shift_matrix& f, double from, double to,
                                  bool with_bodies);
// After the ship moved from its tile to a new one whose frame relative to the old is `moved`,
// and before the near tiles are made again: the frames of the missiles' homes relative to the
// new tile (world::missile_homes), for every missile in flight.
void carry_missile_homes(world& w, const math::shift_matrix& moved);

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
