// One tick of the AdS world: thrust, firing, turrets, the ship's clock, collisions,
// re-anchoring and generation.
#include "ads/world.h"

#include <cmath>
#include <numbers>
#include <tuple>

#include "ads/generate.h"
#include "ads/world_parts.h"
#include "math/crossing.h"
#include "shell/state_hash.h"

namespace ads {
namespace {

constexpr int renormalise_every = 64;

void record_ship(world& w)
{
    if (w.game_over) return;
    w.history.push_back({w.ship_pt, w.ship});
}

bool apply_thrust(world& w, const thrust& t)
{
    if (t.strength <= 0 || w.fuel <= 0 || w.game_over) return false;
    double dv = std::fmin(w.r.tick_time() * w.r.accel * t.strength, w.fuel);
    w.heading = t.angle;
    w.fuel -= dv;
    w.ship.at = w.ship.at * math::lift(spin_to(t.angle) * math::boost(0, 2, dv) * spin_to(-t.angle));
    emit_exhaust(w, dv);
    return true;
}

void check_game_over(world& w)
{
    if (w.game_over) return;
    if (w.hp <= 0) w.reason = w.last_crash.empty() ? "crashed into an asteroid" : w.last_crash;
    else if (w.oxygen <= 0) w.reason = "suffocated";
    else return;
    if (w.fuel <= 0) w.reason += " while out of fuel";
    if (w.ammo <= 0) w.reason += " while out of ammo";
    w.game_over = true;
}

void count_live_near(world& w)
{
    w.live_near = static_cast<std::int64_t>(w.flying.size());
    for (const world::near_body& n : w.bodies_near) w.live_near += w.objects[n.index].life_end == forever;
}

// The ship's clock for one tick: R^dt_34, or M^dt with auto-rotate (the frame then turns with
// the spacetime, so the map stops spinning on screen).
math::shift_matrix clock_step(const world& w, double dt)
{
    return w.r.auto_rotate ? math::time_shift(dt) : math::ship_clock(dt);
}

// The frame of the ship's new tile relative to the tile it left, where its frame was `left_at`:
// the near frame when the new tile was near (composed from the edge transforms), else from the
// ship's own frame, one cover element in both tiles: old left_at = new at.
math::shift_matrix tile_moved(const world& w, const math::shift_matrix& left_at)
{
    if (const math::shift_matrix* near = near_frame(w, w.ship.tile)) return *near;
    return left_at * math::inverse(w.ship.at);
}

}  // namespace

rules rules::from(const shell::settings& s)
{
    rules r;
    r.simspeed = s.real("ads.simspeed");
    r.accel = s.real("ads.accel");
    r.invincibility = s.real("ads.invincibility");
    r.missile_rapidity = s.real("ads.missile_rapidity");
    r.rock_rapidity = s.real("ads.rock_rapidity");
    r.rock_density = s.real("ads.rock_density");
    r.scale = s.real("game.creature_scale");
    r.max_hp = s.real("ads.max_hp");
    r.max_ammo = s.real("ads.max_ammo");
    r.max_fuel = s.real("ads.max_fuel");
    r.max_oxygen = s.real("ads.max_oxygen");
    r.tank_hp = s.real("ads.tank_hp");
    r.tank_ammo = s.real("ads.tank_ammo");
    r.tank_fuel = s.real("ads.tank_fuel");
    r.tank_oxygen = s.real("ads.tank_oxygen");
    r.tick_rate = s.integer("game.tick_rate");
    r.gen_per_tick = s.integer("ads.gen_per_tick");
    r.auto_rotate = s.flag("ads.auto_rotate");
    r.crash_rapidity = s.real("particles.crash_rapidity");
    r.crash_count = s.real("particles.crash_count");
    r.crash_life = s.real("particles.crash_life");
    r.fuel_rapidity = s.real("particles.fuel_rapidity");
    r.fuel_count = s.real("particles.fuel_count");
    r.fuel_life = s.real("particles.fuel_life");
    return r;
}

collision_shapes collision_shapes::of(const rules& r)
{
    return {tube_of(ship_outline(r.scale)), tube_of(rock_outline(r.rock_radius())),
            tube_of(turret_outline(r.turret_radius())), tube_of(pickup_outline(r.resource_radius()))};
}

math::mat4 spin_to(double phi) { return math::rotation(0, 1, -phi); }

thrust thrust_of(const input::tick_command& c)
{
    using input::action;
    int keys = 0;
    double x = 0, y = 0;
    for (auto [a, dx, dy] : {std::tuple{action::thrust_up, 0, 1}, {action::thrust_down, 0, -1},
                             {action::thrust_left, -1, 0}, {action::thrust_right, 1, 0}})
        if (c.held(a)) ++keys, x += dx, y += dy;
    if (keys > 0) {
        if (x == 0 && y == 0) return {};
        return {std::atan2(y, x), keys <= 2 ? 1.0 : 0.3};
    }
    double sx = c.stick_x / 32767.0, sy = c.stick_y / 32767.0;
    double m = std::hypot(sx, sy);
    if (m == 0) return {};
    return {std::atan2(sy, sx), std::fmin(m, 1.0)};
}

void reset(world& w, const rules& r, std::uint64_t seed)
{
    w = world{};
    w.r = r;
    w.shapes = collision_shapes::of(r);
    w.random = shell::random_streams(seed);
    w.map_key = w.random.gameplay.next_u64();
    w.hp = r.max_hp, w.ammo = r.max_ammo, w.fuel = r.max_fuel, w.oxygen = r.max_oxygen;
    w.invincible_until = r.invincibility;  // the reference's start-of-game invincibility
    refresh_near(w);
    for (std::size_t i = 0; i < w.near.size() && w.near[i].steps <= 1; ++i) generate_tile(w, w.near[i].tile);
    refresh_near(w);  // the start tile and its neighbours are there from the first tick
    record_ship(w);
    count_live_near(w);
}

std::int32_t add_object(world& w, const object& o)
{
    auto index = static_cast<std::int32_t>(w.objects.size());
    w.objects.push_back(o);
    w.objects.back().id = static_cast<std::uint32_t>(index);
    bool homed = o.what == kind::rock || o.what == kind::turret || o.what == kind::resource;
    if (homed) w.at_tile[o.where.tile].push_back(index);
    else if (o.what == kind::missile || o.what == kind::turret_missile) w.missiles.push_back(index);
    shell::state_hash h;
    h.add(w.made_digest);
    h.add(static_cast<std::uint32_t>(o.what));
    h.add(static_cast<std::uint32_t>(o.holds));
    h.add(w.tiles.key(o.where.tile));  // the tile, not its id (ids change when tiles are forgotten)
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) h.add(o.where.at.T[i][j]);
    h.add(o.where.at.h.half_turns);
    h.add(o.where.at.h.rest);
    h.add(o.life_start);
    h.add(o.life_end);
    h.add(static_cast<std::int32_t>(o.slot));
    h.add(o.expires_above);
    w.made_digest = h.value();
    list_passage(w, index);  // rocks and turrets: the tiles their bodies touch, for far missiles
    return index;
}

void fire(world& w)
{
    if (w.ammo < 1 || w.game_over) return;
    w.ammo -= 1;
    object m;
    m.what = kind::missile;
    m.where.tile = w.ship.tile;
    m.where.at = w.ship.at * math::lift(spin_to(w.heading) * math::boost(0, 2, w.r.missile_rapidity));
    m.life_start = 0;
    m.life_end = std::numbers::pi;  // all geodesics from the firing event refocus there
    w.flying.push_back(add_object(w, m));
}

void step(world& w, const input::tick_command& c)
{
    double dt = w.r.tick_time();
    if (apply_thrust(w, thrust_of(c))) record_ship(w);
    bool fire_pressed = c.held(input::action::fire) && !w.fire_held;
    w.fire_held = c.held(input::action::fire);
    if (fire_pressed) fire(w);
    math::shift_matrix f0 = w.ship.at;
    math::shift_matrix f1 = f0 * clock_step(w, dt);
    if (!w.game_over) run_turrets(w, f0, f1);
    turret_missiles_at_walls(w, f1);
    if (!w.game_over) ship_contacts(w, f0, f1, dt);
    advance_missiles(w, f1);
    w.ship.at = f1;
    // R^dt_34 leaves the ship's axes fixed while the map turns by -dt about it (M^t differs from
    // R^t_34 by R^t_12); the heading turns with the map, as the reference's does. Under
    // auto-rotate the frame turns with the map and the heading stays.
    if (!w.r.auto_rotate) w.heading -= dt;
    ++w.ticks;
    tiling::tile_id before = w.ship.tile;
    tiling::reanchor(w.tiles, w.ship);
    if (w.ship.tile != before) carry_missile_homes(w, tile_moved(w, f1));
    if (w.ticks % renormalise_every == 0) math::renormalise(w.ship.at);
    if (w.ship.tile != before) refresh_near(w);
    generate_some(w);
    forget_far_tiles(w);
    w.ship_pt += dt;
    if (!w.game_over) w.oxygen -= dt;
    check_game_over(w);
    prune_particles(w);
    count_live_near(w);
}

}  // namespace ads
