// The AdS game's simulated world: ship, rocks and missiles in the universal cover, as plain state.
//
// Everything is kept relative to a tile of the {7,3} map (tiling/anchor.h). An object's frame
// `at` is its frame at its proper time 0, so its worldline is at M^s O: objects move by M^t
// (every point of a rigid body on a geodesic), the ship by its clock R^t_34. Objects stay with
// the tile they were made in: every timelike geodesic of AdS oscillates about a point and
// comes back after 2 pi, so a rock (rapidity <= 5) never strays farther than its rapidity in
// slice distance. The ship is re-anchored to its nearest tile every tick. Nothing is ever
// removed: an object that ends keeps its frame and records the proper time of its end.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "input/actions.h"
#include "math/ads.h"
#include "shell/random.h"
#include "shell/settings.h"
#include "tiling/anchor.h"
#include "tiling/frames.h"

namespace ads {

inline constexpr double forever = std::numeric_limits<double>::infinity();

// The gameplay settings the simulation reads (the ads.* and game.* keys).
struct rules {
    double simspeed = 0, accel = 0, invincibility = 0, missile_rapidity = 0;
    double rock_rapidity = 0, rock_density = 0, scale = 1;
    double max_hp = 0, max_ammo = 0, max_fuel = 0, max_oxygen = 0;
    std::int64_t tick_rate = 120;

    static rules from(const shell::settings& s);
    double tick_time() const { return simspeed / static_cast<double>(tick_rate); }
    double rock_radius() const { return 0.11 * scale; }
    double ship_radius() const { return 0.07 * scale; }
};

enum class land : std::uint8_t { space_roads, asteroid_field, war_zone, gate_zone };
enum class content : std::uint8_t { none, hull, ammo, fuel, oxygen, treasure };
enum class kind : std::uint8_t { rock, missile };

struct object {
    kind what = kind::rock;
    content holds = content::none;
    tiling::anchored where;  // the home tile and the frame at proper time 0
    double s_at = 0;         // missiles: proper time up to which they have flown
    double life_end = forever;
};

// A collision found in the simulation: which objects, and the exact proper times of the event
// on each worldline (the ship's proper time for crashes).
struct event {
    enum class type : std::uint8_t { missile_hit, ship_crash } what;
    std::int32_t a = -1, b = -1;  // missile (or -1 for the ship) and rock
    double time_a = 0, time_b = 0;
};

struct world {
    rules r;
    shell::random_streams random{0};
    std::uint64_t map_key = 0;  // drawn from the gameplay stream; seeds every tile's contents
    tiling::tessellation tiles;
    tiling::anchored ship;
    double heading = 0;  // in the ship's frame, from +y1 towards +y2
    double ship_pt = 0, hp = 0, ammo = 0, fuel = 0, oxygen = 0;
    double invincible_until = 0;
    double treasure[3] = {0, 0, 0};
    std::int64_t ticks = 0;
    bool fire_held = false;  // the fire button's state last tick: one missile per press
    bool game_over = false;
    std::string reason;

    std::vector<object> objects;
    // A running hash of every object as it was made: with the events (the only way an object's
    // life changes) and the missiles' progress it stands for the whole object list in the
    // state hash, which therefore costs the same after an hour as after a minute.
    std::uint64_t made_digest = 0;
    std::vector<event> events;
    // Per tile id: generated yet, land, and the objects that live there (by index).
    std::vector<std::uint8_t> generated;
    std::vector<land> lands;
    std::unordered_map<tiling::tile_id, std::vector<std::int32_t>> at_tile;

    // The tiles near the ship with their frames relative to the ship's tile (recomputed when
    // the ship changes tile; tile frames relative to each other never change).
    std::vector<tiling::placed_tile> near;
    std::unordered_map<tiling::tile_id, std::int32_t> near_index;
    // The rocks of those tiles, with their frames relative to the ship's tile (and the inverse
    // as a matrix of R^4, for the contact tests).
    struct near_rock {
        std::int32_t index;
        math::shift_matrix frame;
        math::mat4 inverse;
    };
    std::vector<near_rock> rocks_near;
    std::vector<std::int32_t> flying;  // missiles still in flight
    std::int64_t live_near = 0;
};

// Tiles within this many steps of the ship are generated, simulated and drawable.
inline constexpr int near_radius = 5;

void reset(world& w, const rules& r, std::uint64_t seed);
// Recomputes the tiles near the ship and their rocks (done when the ship changes tile; call it
// after placing objects by hand).
void refresh_near(world& w);
void step(world& w, const input::tick_command& c);

// Adds an object (rocks are also listed under their tile) and folds it into made_digest.
std::int32_t add_object(world& w, const object& o);

// Fires a missile from the ship's present event along its heading (if there is ammo).
void fire(world& w);

// The thrust direction and strength (0..1) of a command: keys as in the reference (1 for one or
// two keys, 0.3 for three or four, opposite keys cancel), else the analogue stick.
struct thrust {
    double angle = 0, strength = 0;
};
thrust thrust_of(const input::tick_command& c);

// The frame of an object's home tile relative to the ship's tile, if it is near.
const math::shift_matrix* near_frame(const world& w, tiling::tile_id t);

// The matrix of R^4 that takes +y1 to the direction phi (from +y1 towards +y2) and fixes O.
math::mat4 spin_to(double phi);

}  // namespace ads
