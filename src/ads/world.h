// The AdS game's simulated world: tiles, ship, rocks, turrets, missiles and resources in the
// universal cover, as plain state.
//
// Everything is kept relative to a tile of the {7,3} map (tiling/anchor.h). An object's frame
// `at` is its frame at its proper time 0, so its worldline is at M^s O: objects move by M^t
// (every point of a rigid body on a geodesic), the ship by its clock R^t_34 (or by M^t with
// auto-rotate). Objects stay with the tile they were made in: every timelike geodesic of AdS
// oscillates about a point and comes back after 2 pi, so a rock (rapidity <= 5) never strays
// farther than its rapidity in slice distance. The ship is re-anchored to its nearest tile
// every tick. No object is ever removed: an object that ends keeps its frame and records the
// proper time of its end, so the whole history stays for replays. Tiles far from the ship are
// forgotten and made again when reached (world_forget.cpp); nothing the simulation reads depends
// on tile ids, only on tiles (their keys), so forgetting never changes the game.
//
// Tile time. A tile's frame is its clock: the static worldline of a point y of the tile is
// frame * M^t y, and t is the tile time of its events. The tile time of any event is the angle
// (shift) of the event expressed in the tile's frame; for the crossing of a static vertex
// worldline with a slice it is that crossing's parameter t. Walls and gates live in tile time:
// a gate is closed by its tile's clock, a destructible wall is gone from the tile time of the
// hit that destroyed it onward, so observers in other frames see both happen at other times.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "ads/collide_shape.h"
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
    double tank_hp = 0, tank_ammo = 0, tank_fuel = 0, tank_oxygen = 0;
    std::int64_t tick_rate = 120;
    std::int64_t gen_per_tick = 3;  // tiles whose contents are generated per tick, nearest first
    bool auto_rotate = false;       // the ship's frame advances by M^t instead of R^t_34
    bool terrain = true;            // walls and gates (no setting: off only for physics tests)
    // The working set (no settings: they change memory, never the game). When the tessellation
    // holds more than `forget_above` tiles, every tile farther than `keep_radius` steps from the
    // ship is forgotten (world_forget.cpp); keep_radius >= near_radius.
    std::int64_t forget_above = 40000;
    int keep_radius = 6;
    // Cosmetic particles (the particles.* view settings; they never change the simulation).
    double crash_rapidity = 1, crash_count = 8, crash_life = 0.5;
    double fuel_rapidity = 1, fuel_count = 20, fuel_life = 0.15;

    static rules from(const shell::settings& s);
    double tick_time() const { return simspeed / static_cast<double>(tick_rate); }
    double rock_radius() const { return 0.11 * scale; }
    double ship_radius() const { return 0.07 * scale; }
    double turret_radius() const { return 0.15 * scale; }
    double resource_radius() const { return 0.10 * scale; }
    double missile_radius() const { return 0.02 * scale; }  // enemy missiles against the ship
    double ring_distance() const { return 0.3 * scale; }    // a turret's resources from its centre
};

enum class land : std::uint8_t { space_roads, asteroid_field, war_zone, gate_zone };

// What stands on a tile (its whole tube in spacetime, along M^t):
//  - solid and destructible walls stop the ship (a crash) and the player's missiles; a missile
//    that reaches a destructible wall destroys it from that event on (in the tile's time);
//  - a Great Wall separates two lands: it stops everything and is never destroyed;
//  - a gate stops the ship only while closed (by the tile's clock); missiles pass through.
enum class wall : std::uint8_t { none, solid, destructible, great_wall, gate };

// A gate is closed for `closed_for` out of every `period` units of its tile's time, starting at
// tile time `phase` (mod period). The reference: period 4, closed 1, the same phase for all.
struct gate_clock {
    double period = 4, closed_for = 1, phase = 0;

    bool closed_at(double tile_time) const;
    // The first tile time >= t at which the gate is closed (t itself when it is closed at t).
    double next_closed(double t) const;
    // The first tile time > t at which the gate is open, for a t at which it is closed.
    double next_open(double t) const;
};

struct tile_state {
    bool generated = false;  // contents made (tiles near the ship are made a few per tick)
    land where = land::space_roads;
    wall kind = wall::none;
    double destroyed_at = forever;  // destructible walls: tile time of the destroying hit
    gate_clock gate;                // meaningful for wall::gate
};

// Whether the tile's wall stands at tile time t (for the ship: a gate only while closed).
bool wall_present(const tile_state& s, double tile_time);
// Whether the wall kind stops the player's missiles (gates and empty tiles do not).
bool stops_missiles(wall k);

enum class content : std::uint8_t { none, hull, ammo, fuel, oxygen, platinum, plasteel, uranium };
enum class kind : std::uint8_t { rock, missile, turret, turret_missile, resource };

// The treasure slot of a land (0 platinum, 1 plasteel, 2 uranium), -1 for Space Roads.
int treasure_slot(land l);
content treasure_of(int slot);

struct object {
    kind what = kind::rock;
    content holds = content::none;
    tiling::anchored where;  // the home tile and the frame at proper time 0
    double life_start = -forever, life_end = forever;
    double s_at = 0;  // missiles: proper time up to which they have flown
    // Expiry: once the player holds more than `expires_above` of treasure `slot`, a rock or a
    // resource is empty (the reference's threshold 20/U - 15; slot -1: never).
    std::int8_t slot = -1;
    double expires_above = forever;
    // Turrets: the last of their own proper times at which they fired, and the direction they
    // would fire in at the ship's present (in the turret's body frame, updated every tick while
    // near; for drawing only, never read by the simulation).
    double last_shot = -forever;
    double aim = 0;
    std::uint32_t id = 0;  // its index in objects when it was made, kept for watchers to follow it
};

// What an object holds now, after expiry.
content current_content(const object& o, const double treasure[3]);

// A collision found in the simulation: which objects, and the exact proper times of the event
// on each worldline (the ship's proper time for the ship, tile time for a tile).
struct event {
    enum class type : std::uint8_t {
        missile_hit,   // a (missile) destroyed b (rock or turret)
        ship_crash,    // the ship (a = -1) crashed into b (rock or turret)
        ship_hit,      // the enemy missile b hit the ship (a = -1)
        wall_hit,      // missile a stopped in tile b (destroying it if destructible)
        wall_crash,    // the ship (a = -1) crashed into the wall or closed gate of tile b
        pickup,        // the ship (a = -1) collected resource b
    } what;
    std::int32_t a = -1, b = -1;
    double time_a = 0, time_b = 0;
};

// One recorded ship state: its frame (anchored) at ship proper time pt, after that tick's
// thrust. Between two records the ship coasts, so the records give its whole worldline
// exactly; a record is kept only when the worldline changes (thrust or a new game).
struct ship_record {
    double pt = 0;
    tiling::anchored state;
};

// Cosmetic debris and exhaust, from the cosmetic stream: never read by the simulation, never
// hashed. A particle lives on the geodesic `where` for its proper times [0, life_end].
struct particle {
    tiling::anchored where;
    double life_end = 0;
    double born_pt = 0;  // the ship's proper time when it was made (for pruning)
    std::uint32_t colour = 0;
};

// The outlines the ship, rocks, turrets and resources collide by (shapes.h), made at reset from
// the rules.
struct collision_shapes {
    outline_tube ship, rock, turret, resource;
    static collision_shapes of(const rules& r);
};

struct world {
    rules r;
    collision_shapes shapes;
    shell::random_streams random{0};
    std::uint64_t map_key = 0;  // drawn from the gameplay stream; seeds every tile's contents
    tiling::tessellation tiles;
    tiling::anchored ship;
    double heading = 0;  // in the ship's frame, from +y1 towards +y2
    double ship_pt = 0, hp = 0, ammo = 0, fuel = 0, oxygen = 0;
    double invincible_until = 0;
    double treasure[3] = {0, 0, 0};  // platinum, plasteel, uranium
    std::int64_t ticks = 0;
    bool fire_held = false;  // the fire button's state last tick: one missile per press
    bool game_over = false;
    std::string reason;
    std::string last_crash;  // what the last crash was into (the reason if it ended the game)

    std::vector<object> objects;
    // A running hash of every object as it was made: with the events (the only way an object's
    // life changes) and the missiles' progress it stands for the whole object list in the
    // state hash, which therefore costs the same after an hour as after a minute.
    std::uint64_t made_digest = 0;
    std::vector<event> events;
    // Per filled tile: land, wall, gate (a map: a fast ship grows the tessellation far beyond
    // the tiles it fills). Read it through tile_at().
    std::unordered_map<tiling::tile_id, tile_state> tile_info;
    std::int64_t tiles_filled = 0;  // tiles generated so far
    // Lands already worked out (a pure function of map key and address, kept to save work).
    std::vector<std::int8_t> land_memo;
    // The objects homed in each generated tile (rocks, turrets, resources), by index.
    std::unordered_map<tiling::tile_id, std::vector<std::int32_t>> at_tile;

    // The tiles near the ship with their frames relative to the ship's tile, nearest first
    // (tile frames relative to each other never change). Not every near tile is generated yet:
    // look at tile_at(w, tile).generated.
    std::vector<tiling::placed_tile> near;
    std::unordered_map<tiling::tile_id, std::int32_t> near_index;
    // The objects homed in generated near tiles, with their frames relative to the ship's tile
    // (and the inverse as a matrix of R^4, for the contact tests).
    struct near_body {
        std::int32_t index;
        math::shift_matrix frame;
        math::mat4 inverse;
    };
    std::vector<near_body> bodies_near;
    // The wall and gate tiles among the generated near tiles (indices into `near`).
    struct near_wall {
        std::int32_t near;   // index into `near`
        math::mat4 inverse;  // the tile frame's inverse, wrapped
    };
    std::vector<near_wall> walls_near;
    std::vector<std::int32_t> flying;  // missiles (the ship's and the turrets') still in flight
    // Every missile ever fired, by index: the views draw ended ones too, and must not walk the
    // whole object list (which only grows) every frame to find them.
    std::vector<std::int32_t> missiles;
    std::int64_t live_near = 0;

    // What a forgotten tile that was filled leaves behind, under its tile key: its state (walls
    // destroyed, gates) and the objects homed in it, in index order (their home tile is -1 while
    // the tile is forgotten). A tile made again is given them back at once, so it is the same tile.
    struct parked_tile {
        tile_state state;
        std::vector<std::int32_t> objects;
    };
    std::unordered_map<std::uint64_t, parked_tile> parked;
    // One bit per key hash (2^20 bits, set when a tile is parked, never cleared): a near tile
    // whose bit is clear was never parked, and is not looked up in `parked`.
    std::vector<std::uint64_t> parked_filter;
    std::int64_t forgotten = 0;  // tiles forgotten so far (for the figures)
    // The tessellation size at which tiles are forgotten next: forget_above, or twice what was
    // kept last time if more (what must be kept can exceed forget_above: then forgetting at
    // every tick would cost the whole tessellation each time).
    std::int64_t forget_at = 0;
    // A running hash of every event as it was recorded (tiles by their keys), for the state hash.
    std::uint64_t events_digest = 0;

    // Under each tile's key, the rocks and turrets whose body ever touches the tile's tube, with
    // the body's frame relative to that tile (world_far.cpp): what a missile beyond the near
    // tiles can meet there. Filed when the body is made; a tile forgotten and made again keeps
    // its key, so forgetting changes nothing here.
    struct passing_body {
        std::int32_t index;
        math::shift_matrix frame;
    };
    std::unordered_map<std::uint64_t, std::vector<passing_body>> passing;

    // The home tile's frame of each missile in flight, by missile index, relative to the ship's
    // tile (world_far.cpp). A missile is fired from a near tile; each time the ship changes tile
    // the frames are carried over by that change (carry_missile_homes), so a missile whose home
    // the ship has left far behind still flies, meets walls and hits the ship. Read for missiles
    // whose home is not near; nothing is made or kept in the tessellation for it.
    std::unordered_map<std::int32_t, math::shift_matrix> missile_homes;

    std::vector<ship_record> history;  // the ship's worldline, for the turrets' eyes
    std::vector<particle> particles;   // cosmetic only
};

// Tiles within this many steps of the ship are generated, simulated and drawable.
inline constexpr int near_radius = 4;

void reset(world& w, const rules& r, std::uint64_t seed);
// Recomputes the tiles near the ship, their objects and walls (done when the ship changes tile
// or a tile is generated; call it after placing objects or walls by hand).
void refresh_near(world& w);
void step(world& w, const input::tick_command& c);

// Adds an object (tile-homed kinds are also listed under their tile) and folds it into
// made_digest.
std::int32_t add_object(world& w, const object& o);

// Appends an event and folds it into events_digest.
void record_event(world& w, const event& e);

// Forgets the tiles far from the ship when the tessellation has grown past rules::forget_above
// (world_forget.cpp); gives a forgotten tile met again its state and objects back (restore_tile,
// done for every near tile).
void forget_far_tiles(world& w);
void restore_tile(world& w, tiling::tile_id t);

// Fires a missile from the ship's present event along its heading (if there is ammo).
void fire(world& w);

// The thrust direction and strength (0..1) of a command: keys as in the reference (1 for one or
// two keys, 0.3 for three or four, opposite keys cancel), else the analogue stick.
struct thrust {
    double angle = 0, strength = 0;
};
thrust thrust_of(const input::tick_command& c);

// The frame of a tile relative to the ship's tile, if it is near.
const math::shift_matrix* near_frame(const world& w, tiling::tile_id t);
// The frame of missile k's home tile relative to the ship's tile: the near frame, else the one
// carried along the ship's tile changes while it flew (null when neither: a missile that ended
// before the ship last changed tile, homed beyond the near tiles).
const math::shift_matrix* missile_home_frame(const world& w, std::int32_t k);
// The state of a tile (a default, ungenerated state for tiles not reached yet).
const tile_state& tile_at(const world& w, tiling::tile_id t);
// The tile time of an event, given the tile's frame and the event in the same coordinates.
double tile_time(const math::shift_matrix& tile_frame, const math::shift_point& event);
// Whether the gate or wall of tile t stands at tile time `when` (false for empty tiles).
bool wall_stands(const world& w, tiling::tile_id t, double when);

// The matrix of R^4 that takes +y1 to the direction phi (from +y1 towards +y2) and fixes O.
math::mat4 spin_to(double phi);

}  // namespace ads
