// One tick of the AdS world: thrust, firing, the ship's clock, collisions, re-anchoring.
#include "ads/world.h"

#include <cmath>
#include <numbers>
#include <tuple>

#include "ads/collide.h"
#include "ads/generate.h"
#include "math/crossing.h"
#include "shell/state_hash.h"

namespace ads {
namespace {

constexpr int renormalise_every = 64;

}  // namespace

void refresh_near(world& w)
{
    w.near = tiling::tiles_around(w.tiles, w.ship.tile, near_radius);
    w.near_index.clear();
    w.bodies_near.clear();
    for (std::size_t i = 0; i < w.near.size(); ++i) {
        const tiling::placed_tile& p = w.near[i];
        w.near_index[p.tile] = static_cast<std::int32_t>(i);
        generate_tile(w, p.tile);
        auto found = w.at_tile.find(p.tile);
        if (found == w.at_tile.end()) continue;
        for (std::int32_t r : found->second) {
            math::shift_matrix f = p.frame * w.objects[r].where.at;
            w.bodies_near.push_back({r, f, math::isometry_inverse(math::ads_signature, math::wrapped(f))});
        }
    }
}

namespace {

void crash_ship(world& w, double when, std::int32_t rock, double rock_time)
{
    w.events.push_back({event::type::ship_crash, -1, rock, when, rock_time});
    w.invincible_until = when + w.r.invincibility;
    w.hp -= 1;
}

// The ship's worldline during the tick is F M^u O, u in [0, dt] (R^u_34 and M^u move O alike).
void ship_against_rocks(world& w, const math::shift_matrix& f, double dt)
{
    double lo = std::fmax(0.0, w.invincible_until - w.ship_pt);
    math::mat4 mover = math::wrapped(f);
    for (const world::near_body& n : w.bodies_near) {
        if (lo > dt) return;
        const object& rock = w.objects[n.index];
        auto u = first_contact(contact_rows(n.inverse, mover), w.r.rock_radius() + w.r.ship_radius(), lo, dt);
        if (!u) continue;
        double tau = body_time(math::inverse(n.frame) * f, *u);
        if (tau >= rock.life_end) continue;
        crash_ship(w, w.ship_pt + *u, n.index, tau);
        lo = std::fmax(lo, w.invincible_until - w.ship_pt);
    }
}

// The earliest rock the missile's path F M^s O enters for s in [from, to].
void missile_against_rocks(world& w, std::int32_t m, const math::shift_matrix& f, double from, double to)
{
    std::int32_t hit = -1;
    double best = to, hit_time = 0;
    math::mat4 mover = math::wrapped(f);
    for (const world::near_body& n : w.bodies_near) {
        auto s = first_contact(contact_rows(n.inverse, mover), w.r.rock_radius(), from, best);
        if (!s) continue;
        double tau = body_time(math::inverse(n.frame) * f, *s);
        if (tau >= w.objects[n.index].life_end) continue;
        hit = n.index, best = *s, hit_time = tau;
    }
    if (hit < 0) return;
    w.events.push_back({event::type::missile_hit, m, hit, best, hit_time});
    w.objects[m].life_end = best;
    w.objects[hit].life_end = hit_time;
}

// Flies every missile up to where it crosses the ship's new present slice `f1`, testing the
// whole stretch of its worldline flown in this tick.
void advance_missiles(world& w, const math::shift_matrix& f1)
{
    std::size_t kept = 0;
    for (std::int32_t k : w.flying) {
        object& o = w.objects[k];
        const math::shift_matrix* tile = near_frame(w, o.where.tile);
        if (tile) {  // else out of the simulated neighbourhood: it waits until the ship is near
            math::shift_matrix a = *tile * o.where.at;
            double target = std::fmin(math::present_crossing(math::inverse(f1) * a).t.value(), o.life_end);
            if (target > o.s_at) {
                missile_against_rocks(w, k, a, o.s_at, target);
                o.s_at = std::fmin(target, o.life_end);
            }
        }
        if (o.s_at < o.life_end) w.flying[kept++] = k;
    }
    w.flying.resize(kept);
}

void apply_thrust(world& w, const thrust& t)
{
    if (t.strength <= 0 || w.fuel <= 0 || w.game_over) return;
    double dv = std::fmin(w.r.tick_time() * w.r.accel * t.strength, w.fuel);
    w.heading = t.angle;
    w.fuel -= dv;
    w.ship.at = w.ship.at * math::lift(spin_to(t.angle) * math::boost(0, 2, dv) * spin_to(-t.angle));
}

void check_game_over(world& w)
{
    if (w.game_over) return;
    if (w.hp <= 0) w.reason = "crashed into an asteroid";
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
    return r;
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
    w.random = shell::random_streams(seed);
    w.map_key = w.random.gameplay.next_u64();
    w.hp = r.max_hp, w.ammo = r.max_ammo, w.fuel = r.max_fuel, w.oxygen = r.max_oxygen;
    w.invincible_until = r.invincibility;  // the reference's start-of-game invincibility
    refresh_near(w);
    count_live_near(w);
}

std::int32_t add_object(world& w, const object& o)
{
    auto index = static_cast<std::int32_t>(w.objects.size());
    w.objects.push_back(o);
    if (o.what == kind::rock) w.at_tile[o.where.tile].push_back(index);
    shell::state_hash h;
    h.add(w.made_digest);
    h.add(static_cast<std::uint32_t>(o.what));
    h.add(static_cast<std::uint32_t>(o.holds));
    h.add(o.where.tile);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) h.add(o.where.at.T[i][j]);
    h.add(o.where.at.h.half_turns);
    h.add(o.where.at.h.rest);
    h.add(o.life_end);
    w.made_digest = h.value();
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
    m.life_end = std::numbers::pi;  // all geodesics from the firing event refocus there
    w.flying.push_back(add_object(w, m));
}

void step(world& w, const input::tick_command& c)
{
    double dt = w.r.tick_time();
    apply_thrust(w, thrust_of(c));
    bool fire_pressed = c.held(input::action::fire) && !w.fire_held;
    w.fire_held = c.held(input::action::fire);
    if (fire_pressed) fire(w);
    if (!w.game_over) ship_against_rocks(w, w.ship.at, dt);
    math::shift_matrix f1 = w.ship.at * math::ship_clock(dt);
    advance_missiles(w, f1);
    w.ship.at = f1;
    ++w.ticks;
    tiling::tile_id before = w.ship.tile;
    tiling::reanchor(w.tiles, w.ship);
    if (w.ticks % renormalise_every == 0) math::renormalise(w.ship.at);
    if (w.ship.tile != before) refresh_near(w);
    w.ship_pt += dt;
    if (!w.game_over) w.oxygen -= dt;
    check_game_over(w);
    count_live_near(w);
}

}  // namespace ads
