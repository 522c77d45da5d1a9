// The de Sitter game's plain state and its deterministic step: the main star on its geodesic,
// the ship beside it, thrust, resources, and the re-anchoring of star time every tick.
//
// Frames follow math/ds.h: an object (T, tb) is the isometry L^{tb} T relative to the main
// star at its proper time 0, i.e. T relative to the star at its time tb. The ship is such a
// frame too (ship coordinates -> star coordinates). Only differences of star times ever
// reach a boost, and every tick the ship's tb is moved to the star time its present slice
// crosses, so nothing grows like e^{tb}.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "math/ds.h"
#include "shell/random.h"

namespace ds {

inline constexpr double tau = 6.283185307179586;

// The gameplay parameters (from the settings, see params_from in game.cpp).
struct params {
    double simspeed = tau / 20;       // ship proper time per real second
    double accel = 15 * tau / 20;     // rapidity per unit of proper time of thrust
    double invincibility = tau / 8;   // proper time after the start and each crash
    double max_hp = 5, max_ammo = 10, max_fuel = 12 * tau, max_oxygen = 20 * tau;
    double tank_hp = 1, tank_ammo = 2, tank_fuel = 8 * tau, tank_oxygen = 15 * tau;  // one pickup
    double scale = 1;                 // game.creature_scale
    std::int64_t tick_rate = 120;
    bool waves = true;                // ds.waves
    double lost_after = 10;           // ds.lost_after: ship proper time without the star
    double future_shown = 5 * tau;    // star time prepared ahead (reference: 5 tau)
    double start_offset = 0.2;        // the ship starts this far from the star (x scale)
    double bullet_radius = 0.1;       // (x scale)
    double ship_radius = 0.05;        // (x scale)
    double star_radius = 0.1;         // (x scale)
    double pickup_radius = 0.06;      // (x scale)
    double missile_rapidity = 3;      // ds.missile_rapidity
    double missile_radius = 0.04;     // drawn size (x scale); it hits as a point

    double tick_time() const { return simspeed / static_cast<double>(tick_rate); }
};

enum class object_kind : std::uint8_t { bullet, pickup, missile };
enum class resource : std::uint8_t { hull, ammo, fuel, oxygen };

// An object of a wave: frame T relative to the main star at star time tb; it is evaluated
// only while the ship's star time lies in [tb - before, tb + after].
struct object {
    math::mat4 T;
    double tb = 0;
    double before = 5 * tau, after = 5 * tau;
    object_kind kind = object_kind::bullet;
    std::uint8_t pattern = 0;  // index into the wave table (waves.h)
    resource what = resource::hull;  // for pickups
    bool gone = false;               // collected, shot down, or a missile that hit
    double progress = 0;             // missiles: own proper time up to which hits were checked
    std::uint32_t id = 0;            // 1, 2, ... in order of creation (0: not numbered yet)
};

// What the player asks for in one tick: a thrust direction in the ship's frame (length <= 1;
// x right = ship x0, y up = ship x1).
struct controls {
    double thrust_x = 0, thrust_y = 0;
    bool fire = false;  // held; a missile leaves on each press
};

// The ship at the start of one tick (after its thrust): it then coasts on T L^s O for s in
// [0, duration]. Kept for the ghosts of the paused camera, for the whole game as in the
// reference. A tick without thrust continues the last state's geodesic, so it lengthens that
// state instead of adding one (up to segment_length, so that the boost L^s formed for a ghost
// stays small): a coasting ship costs one state per unit of proper time, a thrusting one a
// state per tick.
struct ship_state {
    math::ds_frame frame;
    double ship_time = 0;
    double heading = 0;
    double duration = 0;  // ship proper time covered
};
inline constexpr double segment_length = 1;  // ship proper time

// One contact of the ship in the last tick: the ship proper time into the tick, and the
// object's index (home_star for the main star).
struct contact_event {
    double at;
    std::size_t index;
};
inline constexpr std::size_t home_star = static_cast<std::size_t>(-1);

struct world {
    math::ds_frame ship;          // ship frame; ship.tb is the star time its slice crosses
    double ship_time = 0;         // ship proper time
    double score = 0;             // the largest star time seen
    double hp = 0, ammo = 0, fuel = 0, oxygen = 0;
    double invincible = 0;        // proper time of invincibility left
    double heading = 0;           // direction of the last thrust (radians, for drawing)
    bool star_visible = true;     // the star crosses the present slice within the ship's reach
    double lost_for = 0;          // ship proper time since the star was last within reach
    double star_rate = 1;         // star time seen per unit of ship proper time, last tick
    double wave_cursor = 2;       // star time up to which waves are scheduled
    double pickup_cursor = 1;     // star time up to which pickups are scheduled
    std::int64_t ticks = 0;
    std::uint32_t next_id = 1;    // the id the next object gets (the star is 0 to watchers)
    std::int64_t crashes = 0;
    std::int64_t shots = 0;       // missiles fired
    std::int64_t hits = 0;        // bullets shot down
    bool fire_held = false;       // fire was held the tick before (one missile per press)
    double last_crash_time = -1;  // ship proper time of the last crash's contact
    double last_hit_time = -1;    // missile proper time of the last missile's hit
    std::string reason;           // why the game ended, "" while playing
    std::vector<object> objects;
    std::deque<ship_state> history;  // the whole game's worldline (a function of the above)
    std::vector<contact_event> contacts;  // the last tick's contacts, in time order (ditto)
    shell::rng random{0, shell::gameplay_stream};
};

world new_world(const params& p, std::uint64_t seed);

// One tick: thrust, collisions along the tick, proper time, re-anchoring, waves.
void step(world& w, const params& p, const controls& c);

bool over(const world& w);

// The object (or the star) seen from the ship: ship^-1 L^{tb - ship.tb} T.
math::mat4 relative_to_ship(const world& w, const math::mat4& T, double tb);

// Whether the object is inside its evaluation window at the ship's star time.
inline bool in_window(const object& o, double star_time)
{
    return star_time >= o.tb - o.before && star_time <= o.tb + o.after;
}

// The boost of rapidity `a` in the ship's spatial direction (ux, uy) (unit vector): the
// paper's L_{14} / L_{24} combined, applied on the right of the ship frame.
math::mat4 thrust_boost(double ux, double uy, double a);

}  // namespace ds
