// Collisions between worldlines in one tick: the ship against bodies, walls, gates and enemy
// missiles; pickups; the player's missiles against bodies and walls. Every contact is solved in
// closed form (collide.h), at its exact proper times, whatever the speed and the tick rate.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "ads/collide.h"
#include "ads/world_parts.h"
#include "math/crossing.h"

namespace ads {

namespace {

constexpr std::uint32_t hull_colour = 0x40C0C0;

double body_radius(const world& w, kind k)
{
    switch (k) {
    case kind::rock: return w.r.rock_radius();
    case kind::turret: return w.r.turret_radius();
    case kind::resource: return w.r.resource_radius();
    default: return 0;
    }
}

bool alive_at(const object& o, double tau) { return tau >= o.life_start && tau < o.life_end; }

// The outline a rock or a turret collides by.
const outline_tube& body_shape(const world& w, kind k) { return k == kind::turret ? w.shapes.turret : w.shapes.rock; }

// Missile k's frame at its proper time 0 relative to the ship's tile, wherever it is homed (its
// home's near frame, or the one carried while the ship moved away: world::missile_homes).
std::optional<math::shift_matrix> missile_frame(const world& w, std::int32_t k)
{
    const math::shift_matrix* home = missile_home_frame(w, k);
    if (!home) return std::nullopt;
    return *home * w.objects[k].where.at;
}

// A quick bound for a disk of radius r whose path starts at s = lo: a tile whose centre is
// farther than its circumradius plus 2r (the tube's edges are pushed out by 2r in H^2, a little
// more at the corners) over the whole stretch cannot be touched. With Q(s) = x2^2 + x3^2 of the
// path in the tile's frame, Q(s) = m + h cos 2s + c sin 2s moves by at most 2 (|h| + |c|) per
// unit of s. first_pass would find nothing for such a tile either; this skips its set-up.
struct reach_bound {
    double lo, cos_lo, sin_lo, limit;
    reach_bound(double lo_, double radius)
        : lo(lo_), cos_lo(std::cos(2 * lo_)), sin_lo(std::sin(2 * lo_)),
          limit(std::pow(std::cosh(circumradius() + 2 * radius + 0.01), 2))
    {
    }
    static double circumradius()
    {
        static const double r = std::acosh(1 / std::tan(std::numbers::pi / 7) / std::tan(std::numbers::pi / 3)) / 2;
        return r;
    }
    // Whether the path (tile^-1 times mover: rows 2, 3 and columns 2, 3 are enough) stays out of
    // reach for s in [lo, hi].
    bool out_of_reach(const math::mat4& tile_inverse, const math::mat4& mover, double hi) const
    {
        fibre_quadratic q = fibre_quadratic_of(tile_inverse, mover);
        double m = q.m, h = q.c, c = q.d;
        double q_lo = m + h * cos_lo + c * sin_lo;
        return q_lo - 2 * (std::fabs(h) + std::fabs(c)) * (hi - lo) > limit * (1 + 1e-9);
    }
};

// The first contact with the wall of a near tile (see tile_wall_contact), after the reach bound.
std::optional<wall_contact> against_wall(const world& w, const world::near_wall& nw, const math::shift_matrix& f,
                                         const math::mat4& mover, double radius, double lo, double hi, bool missile,
                                         const reach_bound& reach)
{
    if (hi - lo < 0.5 && reach.out_of_reach(nw.inverse, mover, hi)) return std::nullopt;
    const tiling::placed_tile& p = w.near[nw.near];
    return tile_wall_contact(w, p.tile, p.frame, nw.inverse, f, mover, radius, lo, hi, missile);
}

std::string crash_reason(const world& w, const tiling::placed_tile& p)
{
    switch (tile_at(w, p.tile).kind) {
    case wall::gate: return "crashed into a gate";
    case wall::great_wall: return "hit a Great Wall";
    default: return "crashed into a wall";
    }
}

void crash(world& w, double u, const std::string& why, const math::shift_matrix& f0)
{
    w.invincible_until = w.ship_pt + u + w.r.invincibility;
    w.hp -= 1;
    w.last_crash = why;
    emit_debris(w, w.ship.tile, f0 * math::time_shift(u), hull_colour, 2 * w.r.crash_count);
}

// What the ship meets first in [lo, dt]: a body, a wall or an enemy missile.
struct ship_hit {
    double u = forever;
    enum { none, body, tile, missile } what = none;
    std::int32_t index = -1;  // object, or index into walls_near
    double other_time = 0;    // body or missile proper time, or tile time
};

// What the ship already crashed into in this tick (with no invincibility, each thing it is
// inside costs one hull point per tick, as each frame inside did in the reference).
struct crashed {
    std::vector<std::int32_t> bodies, tiles;
    static bool has(const std::vector<std::int32_t>& v, std::int32_t i) { return std::find(v.begin(), v.end(), i) != v.end(); }
};

// Rocks and turrets against the ship's hull, outline against outline (collide_shape.h), after
// the broad phase of their circumscribed disks.
void nearest_body(const world& w, const math::shift_matrix& f0, const math::mat4& mover, double lo, const crashed& done,
                  ship_hit& best)
{
    for (const world::near_body& n : w.bodies_near) {
        const object& o = w.objects[n.index];
        if (o.what == kind::resource || o.life_end != forever || crashed::has(done.bodies, n.index)) continue;
        double hi = std::fmin(best.u, w.r.tick_time());
        const outline_tube& shape = body_shape(w, o.what);
        auto start = broad_start(fibre_rows(n.inverse, mover), shape.cosh_r, w.shapes.ship.sinh_r, lo, hi);
        if (!start) continue;
        auto c = first_outline_contact(ship_body(w, f0), w.shapes.ship, n.frame, shape, *start, hi);
        if (!c || !alive_at(o, c->body_time)) continue;
        best = {c->u, ship_hit::body, n.index, c->body_time};
    }
}

void nearest_wall(const world& w, const math::shift_matrix& f0, const math::mat4& mover, double lo, const crashed& done,
                  ship_hit& best)
{
    math::shift_matrix ship = ship_body(w, f0);
    math::mat4 mover_lo = mover * math::time_rotation(lo);  // the hull's frame at u = lo
    for (std::size_t i = 0; i < w.walls_near.size(); ++i) {
        if (crashed::has(done.tiles, static_cast<std::int32_t>(i))) continue;
        double hi = std::fmin(best.u, w.r.tick_time());
        auto c = hull_against_wall(w, w.walls_near[i], ship, mover_lo, lo, hi);
        if (c && c->s < best.u) best = {c->s, ship_hit::tile, static_cast<std::int32_t>(i), c->tile_time};
    }
}

// The first s in [from, to] at which the missile path a M^s O, a disk of radius
// missile_radius, meets the tube of the ship's hull: the disk of the hull's corners first.
std::optional<double> hull_entry(const world& w, const math::shift_matrix& f0, const math::mat4& ship_inverse,
                                 const math::shift_matrix& a, double from, double to)
{
    double reach = w.shapes.ship.circumradius + w.r.missile_radius();
    auto s = first_contact(contact_rows(ship_inverse, math::wrapped(a)), reach, from, to);
    if (!s) return s;
    math::mat4 rel = math::wrapped(math::inverse(ship_body(w, f0)) * a);
    return first_entry(w.shapes.ship, rel, w.r.missile_radius(), *s, to);
}

// An enemy missile's stretch up to the ship's new slice against the ship's tube in this tick
// (hull_entry: the missile's disk against the hull's pieces): the hull at the ship's proper time
// u lies in its present slice f0 M^u S, so the tube's time at a contact is the ship's proper
// time u.
void nearest_missile(const world& w, const math::shift_matrix& f0, const math::shift_matrix& f1, double lo,
                     ship_hit& best)
{
    math::mat4 ship_inverse = math::wrapped(math::inverse(f0));
    for (std::int32_t k : w.flying) {
        const object& m = w.objects[k];
        if (m.what != kind::turret_missile) continue;
        auto found = missile_frame(w, k);
        if (!found) continue;
        const math::shift_matrix& a = *found;
        double to = std::fmin(math::present_crossing(math::inverse(f1) * a).t.value(), m.life_end);
        auto s = hull_entry(w, f0, ship_inverse, a, m.s_at, to);
        if (!s || *s >= m.life_end) continue;
        double u = std::clamp(body_time(math::inverse(f0) * a, *s), 0.0, w.r.tick_time());
        if (u < lo || u >= best.u) continue;
        best = {u, ship_hit::missile, k, *s};
    }
}

// Resources the ship's hull reaches in [0, dt], each collected at that event: the hull against
// the resource's round pickup area (collide_shape.h), as the rocks are met.
void pickups(world& w, const math::shift_matrix& f0, const math::mat4& mover, double dt)
{
    const outline_tube& area = w.shapes.resource;
    for (const world::near_body& n : w.bodies_near) {
        object& o = w.objects[n.index];
        if (o.what != kind::resource || o.life_end != forever) continue;
        auto start = broad_start(fibre_rows(n.inverse, mover), area.cosh_r, w.shapes.ship.sinh_r, 0, dt);
        if (!start) continue;
        auto c = first_outline_contact(ship_body(w, f0), w.shapes.ship, n.frame, area, *start, dt);
        if (!c || !alive_at(o, c->body_time)) continue;
        gain(w, current_content(o, w.treasure));
        o.life_end = c->body_time;
        record_event(w, event{event::type::pickup, -1, n.index, w.ship_pt + c->u, c->body_time});
    }
}

// A destroyed rock's content goes on along the rock's geodesic from the event, as a resource.
// `at` is the rock's home and frame, or, for a rock whose home is forgotten, the tile where it was
// hit and its frame there.
void release(world& w, const object& rock, const tiling::anchored& at, double tau)
{
    content c = current_content(rock, w.treasure);
    if (c == content::none) return;
    object r;
    r.what = kind::resource;
    r.holds = c;
    r.where = {at.tile, at.at * math::time_shift(tau)};
    r.life_start = 0;
    r.slot = rock.slot;
    r.expires_above = rock.expires_above;
    std::int32_t index = add_object(w, r);
    if (const math::shift_matrix* tile = near_frame(w, r.where.tile)) {
        math::shift_matrix f = *tile * r.where.at;
        w.bodies_near.push_back({index, f, math::isometry_inverse(math::ads_signature, math::wrapped(f))});
    }
}

std::uint32_t debris_colour(const object& o) { return o.what == kind::turret ? 0xC0C060 : 0x703800; }

// How a missile's flight ends in this stretch: at a body (with the body's anchored frame) or at
// a tile's wall, at the missile's proper time s (the body's proper time or the tile time: other).
struct flight_end {
    enum { none, body, wall } what = none;
    std::int32_t index = -1;  // the body
    tiling::anchored at;      // the body's frame (its home's, or the tile's where it was met); the wall's tile
    double s = 0, other = 0;
};

flight_end near_flight(const world& w, const math::shift_matrix& f, double from, double to, bool with_bodies)
{
    flight_end end;
    end.s = to;
    math::mat4 mover = math::wrapped(f);
    for (const world::near_body& n : w.bodies_near) {
        if (!with_bodies) break;
        const object& o = w.objects[n.index];
        if (o.what == kind::resource) continue;
        auto s = missile_into_body(w, o.what, n.inverse, mover, from, end.s);
        if (!s) continue;
        double tau = body_time(math::inverse(n.frame) * f, *s);
        if (!alive_at(o, tau)) continue;
        end = {flight_end::body, n.index, o.where, *s, tau};
    }
    reach_bound reach(from, 0);
    for (const world::near_wall& nw : w.walls_near) {
        auto c = against_wall(w, nw, f, mover, 0, from, end.s, true, reach);
        if (!c || c->s >= end.s) continue;
        end = {flight_end::wall, -1, {w.near[nw.near].tile, {}}, c->s, c->tile_time};
    }
    return end;
}

// The earliest thing the missile path F M^s O (s in [from, to]) runs into: near bodies and walls,
// then what lies on the tiles it crosses beyond them (world_far.cpp). A turret's missile (with_bodies
// false) meets only walls.
void missile_flight(world& w, std::int32_t m, const math::shift_matrix& f, double from, double to,
                    bool with_bodies = true)
{
    flight_end end = near_flight(w, f, from, to, with_bodies);
    // Beyond the near tiles the path is walked from the ship's tile, or, for a missile homed
    // beyond them, from its home (in the home's frame), so the walk crosses only tiles near the
    // missile's own path, however far the ship has gone.
    const tiling::anchored& home = w.objects[m].where;
    bool homed_near = near_frame(w, home.tile) != nullptr;
    tiling::tile_id start = homed_near ? w.ship.tile : home.tile;
    if (auto far = far_flight(w, start, homed_near ? f : home.at, from, end.s, with_bodies); far && far->s < end.s) {
        bool homed = far->index >= 0 && w.objects[far->index].where.tile >= 0;
        tiling::anchored at = homed ? w.objects[far->index].where : tiling::anchored{far->tile, far->body};
        end = {far->index >= 0 ? flight_end::body : flight_end::wall, far->index, at, far->s, far->other_time};
    }
    if (end.what == flight_end::body) {
        object& o = w.objects[end.index];
        record_event(w, event{event::type::missile_hit, m, end.index, end.s, end.other});
        w.objects[m].life_end = end.s;
        o.life_end = end.other;
        if (o.what == kind::rock) release(w, o, end.at, end.other);
        emit_debris(w, end.at.tile, end.at.at * math::time_shift(end.other), debris_colour(o), 2 * w.r.crash_count);
    } else if (end.what == flight_end::wall) {
        tile_state& st = w.tile_info[end.at.tile];
        record_event(w, event{event::type::wall_hit, m, end.at.tile, end.s, end.other});
        w.objects[m].life_end = end.s;
        if (st.kind == wall::destructible) st.destroyed_at = std::fmin(st.destroyed_at, end.other);
        emit_debris(w, w.ship.tile, f * math::time_shift(end.s), 0x301800, w.r.crash_count);
    }
}

}  // namespace

std::optional<double> missile_into_body(const world& w, kind k, const math::mat4& body_inverse,
                                        const math::mat4& mover, double lo, double hi)
{
    auto disk = first_contact(contact_rows(body_inverse, mover), body_radius(w, k), lo, hi);
    if (!disk) return std::nullopt;
    return first_entry(body_shape(w, k), body_inverse * mover, 0, *disk, hi);
}

void gain(world& w, content c)
{
    auto add = [](double& v, double tank, double max) { v = max != 0 ? std::fmin(v + tank, max) : v + tank; };
    switch (c) {
    case content::none: break;
    case content::hull: add(w.hp, w.r.tank_hp, w.r.max_hp); break;
    case content::ammo: add(w.ammo, w.r.tank_ammo, w.r.max_ammo); break;
    case content::fuel: add(w.fuel, w.r.tank_fuel, w.r.max_fuel); break;
    case content::oxygen: add(w.oxygen, w.r.tank_oxygen, w.r.max_oxygen); break;
    case content::platinum: w.treasure[0] += 1; break;
    case content::plasteel: w.treasure[1] += 1; break;
    case content::uranium: w.treasure[2] += 1; break;
    }
}

void ship_contacts(world& w, const math::shift_matrix& f0, const math::shift_matrix& f1, double dt)
{
    math::mat4 mover = math::wrapped(f0);
    pickups(w, f0, mover, dt);
    crashed done;
    for (int round = 0; round < 16; ++round) {
        double lo = std::fmax(0.0, w.invincible_until - w.ship_pt);
        if (lo > dt) return;
        ship_hit best;
        nearest_body(w, f0, mover, lo, done, best);
        nearest_wall(w, f0, mover, lo, done, best);
        nearest_missile(w, f0, f1, lo, best);
        switch (best.what) {
        case ship_hit::none: return;
        case ship_hit::body: {
            const object& o = w.objects[best.index];
            record_event(w, event{event::type::ship_crash, -1, best.index, w.ship_pt + best.u, best.other_time});
            crash(w, best.u, o.what == kind::turret ? "crashed into a turret" : "crashed into an asteroid", f0);
            done.bodies.push_back(best.index);
            break;
        }
        case ship_hit::tile: {
            const tiling::placed_tile& p = w.near[w.walls_near[best.index].near];
            record_event(w, event{event::type::wall_crash, -1, p.tile, w.ship_pt + best.u, best.other_time});
            crash(w, best.u, crash_reason(w, p), f0);
            done.tiles.push_back(best.index);
            break;
        }
        case ship_hit::missile:
            record_event(w, event{event::type::ship_hit, -1, best.index, w.ship_pt + best.u, best.other_time});
            w.objects[best.index].life_end = best.other_time;
            crash(w, best.u, "hit by a missile", f0);
            break;
        }
    }
}

void turret_missiles_at_walls(world& w, const math::shift_matrix& f1)
{
    for (std::int32_t k : w.flying) {
        const object& o = w.objects[k];
        if (o.what != kind::turret_missile) continue;
        auto found = missile_frame(w, k);
        if (!found) continue;
        const math::shift_matrix& a = *found;
        double target = std::fmin(math::present_crossing_time(math::inverse(f1) * a).value(), o.life_end);
        if (target > o.s_at) missile_flight(w, k, a, o.s_at, target, false);
    }
}

void advance_missiles(world& w, const math::shift_matrix& f1)
{
    std::size_t kept = 0;
    for (std::int32_t k : w.flying) {
        object& o = w.objects[k];
        if (auto found = missile_frame(w, k)) {
            const math::shift_matrix& a = *found;
            double target = std::fmin(math::present_crossing_time(math::inverse(f1) * a).value(), o.life_end);
            if (target > o.s_at) {
                if (o.what == kind::missile && !w.game_over) missile_flight(w, k, a, o.s_at, target);
                o.s_at = std::fmin(target, o.life_end);
            }
        }
        if (o.s_at < o.life_end) w.flying[kept++] = k;
    }
    w.flying.resize(kept);
}

}  // namespace ads
