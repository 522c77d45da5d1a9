// Lazy, seeded generation of the map's contents: lands, walls, gates, rocks, turrets, resources.
//
// A tile's contents depend only on the map key (drawn once from the gameplay stream) and the
// tile's address, never on the order in which tiles are reached: every roll comes from a
// generator seeded by the map key, the address of the tile that rolls and what is rolled.
// Walls that spread (the Asteroid Field's clusters) are therefore evaluated from the tile's
// side, by looking at every seed tile within two steps.
#pragma once

#include "ads/world.h"

namespace ads {

// The land of a tile. Lands come in regions: the subtrees of the tile tree rooted every three
// rings. The start region is Space Roads (as in the reference); every other region draws
// uniformly one of the three lands that differ from its parent region's.
land land_of(world& w, tiling::tile_id t);

// The tile's wall kind:
//  - Great Wall where two different lands meet, neither of them Space Roads (the roads lead to
//    every land); it is built on one side of the border, the side of the region whose root is
//    deeper (then the greater address);
//  - Asteroid Field: 6% of its tiles seed a cluster (half solid, half destructible): the seed,
//    each neighbour of the same land with probability 1/2, and each of that one's neighbours of
//    the same land with probability 1/2; solid wins where clusters overlap; a cluster tile that
//    the body of any rock passes through (rocks of Asteroid Field tiles within 4 steps, over a
//    whole period of their geodesics) is left clear: rocks carve their tunnels, as in the
//    reference, so no rock ever meets a wall;
//  - Gate Zone: a gate on half of the tiles, except where the body of a rock passes (rocks of
//    an Asteroid Field can reach a gate through Space Roads): the reference clears the cells on
//    a rock's path whatever their wall, gates included;
//  - the start tile and its neighbours are always empty.
wall wall_of(world& w, tiling::tile_id t);

// Generates a tile's contents the first time it is asked (land, wall, gate, objects):
//  - Asteroid Field: Poisson(rock_density) rocks, placed again while they would meet a Great
//    Wall (made_rocks), each placed uniformly by area inside the heptagon, with a uniform
//    phase, orientation and rapidity below ads.rock_rapidity, holding none, hull, ammo, fuel,
//    oxygen or platinum (1/6 each);
//  - Gate Zone: one resource on 20% of the gates (rapidity below rock_rapidity / 100);
//  - War Zone: Poisson(0.02 rock_density) turrets on tiles whose whole 2-neighbourhood is War
//    Zone (the reference meant that and checked only 1 step), rapidity below rock_rapidity / 10,
//    each with six co-moving resources at ring_distance, 60 degrees apart;
//  - resources are drawn 1/6 each among none, hull, ammo, fuel, oxygen and the land's treasure;
//  - every rock, turret and resource gets the expiry threshold 20/U - 15 in its land's treasure.
void generate_tile(world& w, tiling::tile_id t);

// The rocks an Asteroid Field tile rolls (whatever its land: the caller checks), from its
// address, before the Great Wall test (made_rocks).
std::vector<object> rocks_of(const world& w, tiling::tile_id t);

// The rocks a tile holds: those it rolls (rocks_of), each placed again from the tile's own
// stream while its centre would meet a Great Wall (up to 8 times; dropped if it still would),
// none on a Great Wall tile (a land of its own in the reference, without rocks).
std::vector<object> made_rocks(world& w, tiling::tile_id t);

// Whether a rock's centre (over a whole period of its geodesic) ever enters a Great Wall tile
// within 4 steps of its home. Such a rock is never made (made_rocks places it again; the
// reference drops rocks whose worldline touches a barrier cell): a rock lives for all time and comes back every pi,
// so one that met a Great Wall once would have met it at every pass, from the infinite past on.
// Its body may still graze a Great Wall's edge by up to its radius (rocks do not collide with
// walls: nothing in the simulation changes, only the picture).
bool meets_great_wall(world& w, const object& rock);

// Whether a tile is a Great Wall by the land rule alone (the start tiles are kept clear apart).
bool is_great_wall(world& w, tiling::tile_id t);

// Whether a tile is the start tile or one of its neighbours, which are always open land.
bool near_start(const world& w, tiling::tile_id t);

}  // namespace ads
