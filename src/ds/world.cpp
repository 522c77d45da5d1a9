// The dS game's step: thrust, collisions, proper time, re-anchoring to the star, waves.
#include "ds/world.h"

#include <algorithm>
#include <cmath>

#include "ds/collide.h"
#include "ds/missiles.h"
#include "ds/waves.h"

namespace ds {

using math::mat4;

mat4 thrust_boost(double ux, double uy, double a)
{
    // The boost in the plane of the unit spatial vector u = (ux, uy, 0, 0) and e3:
    // I + (cosh a - 1)(u u^T + e3 e3^T) + sinh a (u e3^T + e3 u^T).
    double ch = std::cosh(a) - 1, sh = std::sinh(a);
    double u[4] = {ux, uy, 0, 0};
    mat4 b = mat4::identity();
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) b[i][j] += ch * u[i] * u[j];
    b[3][3] += ch;
    for (int i = 0; i < 2; ++i) {
        b[i][3] = sh * u[i];
        b[3][i] = sh * u[i];
    }
    return b;
}

// Objects are numbered once, as they appear, so that a watcher can follow one as others come
// and go (the simulation never reads the numbers).
static void number_new_objects(world& w)
{
    for (object& o : w.objects)
        if (o.id == 0) o.id = w.next_id++;
}

world new_world(const params& p, std::uint64_t seed)
{
    world w;
    w.random = shell::rng(seed, shell::gameplay_stream);
    w.ship.T = math::rotation(0, 2, p.start_offset * p.scale);
    w.hp = p.max_hp;
    w.ammo = p.max_ammo;
    w.fuel = p.max_fuel;
    w.oxygen = p.max_oxygen;
    w.invincible = p.invincibility;
    if (p.waves) schedule(default_patterns(), p.future_shown, p.scale, w.random, w.wave_cursor, w.objects);
    schedule_pickups(p.future_shown, p.scale, w.random, w.pickup_cursor, w.objects);
    number_new_objects(w);
    return w;
}

mat4 relative_to_ship(const world& w, const mat4& T, double tb)
{
    return math::ds_relative(w.ship, math::ds_frame{T, tb});
}

bool over(const world& w) { return !w.reason.empty(); }

namespace {

// Whether the ship was boosted.
bool thrust(world& w, const params& p, const controls& c, double dt)
{
    double len = std::hypot(c.thrust_x, c.thrust_y);
    if (!(len > 0) || !(w.fuel > 0)) return false;
    double amount = std::min(len, 1.0);
    double used = std::min(amount * dt, w.fuel);
    w.fuel -= used;
    w.heading = std::atan2(c.thrust_y, c.thrust_x);
    w.ship.T = w.ship.T * thrust_boost(c.thrust_x / len, c.thrust_y / len, p.accel * used);
    return true;
}

// The tick's start goes into the history: a new state after a boost, else the coasting
// continues the last one's geodesic.
void record(world& w, bool boosted, double dt)
{
    if (!boosted && !w.history.empty() && w.history.back().duration + dt <= segment_length) {
        w.history.back().duration += dt;
        return;
    }
    w.history.push_back({w.ship, w.ship_time, w.heading, dt});
}

void crash(world& w, const params& p, double at, const char* what)
{
    w.crashes += 1;
    w.last_crash_time = w.ship_time + at;
    if (w.invincible > at) return;
    w.hp -= 1;
    w.invincible = at + p.invincibility;
    if (w.hp <= 0 && w.reason.empty()) w.reason = what;
}

void collect(world& w, const params& p, object& o)
{
    o.gone = true;
    auto fill = [](double& have, double tank, double most) { have = std::min(most, have + tank); };
    switch (o.what) {
    case resource::hull: fill(w.hp, p.tank_hp, p.max_hp); break;
    case resource::ammo: fill(w.ammo, p.tank_ammo, p.max_ammo); break;
    case resource::fuel: fill(w.fuel, p.tank_fuel, p.max_fuel); break;
    case resource::oxygen: fill(w.oxygen, p.tank_oxygen, p.max_oxygen); break;
    }
}

// Rows 2 and 3, columns 2 and 3 of S L^d T (S the ship's inverse), the other entries 0: all
// that closeness() reads. L^d mixes only rows 2 and 3 of T, so this costs 24 products.
mat4 clock_block(const mat4& S, double d, const mat4& T)
{
    double e = std::exp(d), ch = 0.5 * (e + 1 / e), sh = 0.5 * (e - 1 / e);
    mat4 a{};
    for (int j = 2; j < 4; ++j) {
        double c2 = ch * T[2][j] + sh * T[3][j], c3 = sh * T[2][j] + ch * T[3][j];
        for (int i = 2; i < 4; ++i) a[i][j] = S[i][0] * T[0][j] + S[i][1] * T[1][j] + S[i][2] * c2 + S[i][3] * c3;
    }
    return a;
}

// Ship against bullets, pickups and the star over the coming tick of proper time dt. The ship
// (a point, the reaches adding its radius) enters an object where its worldline enters the
// object's body in the object's rest frame (tube_interval: closed form, so exact at any tick
// rate); an entry in (0, dt] is this tick's, one at 0 or before was the last tick's. Objects
// whose distance on the ship's slice exceeds reach + dt at the start are skipped after one
// evaluation: that distance changes at most as fast as the ship's proper time (static
// coordinates, lapse cos d), and it never exceeds the distance in the object's rest frame.
// The tick's contacts are applied in the order of their times, so invincibility from the first
// absorbs the next ones whatever the tick rate.
void collide(world& w, const params& p, double dt)
{
    double bullet_reach = (p.ship_radius + p.bullet_radius) * p.scale;
    double pickup_reach = (p.ship_radius + p.pickup_radius) * p.scale;
    mat4 to_ship = math::isometry_inverse(math::ds_signature, w.ship.T);
    w.contacts.clear();
    auto consider = [&](const mat4& T, double tb, double reach, std::size_t index) {
        auto near = closeness(clock_block(to_ship, tb - w.ship.tb, T), 0);
        if (near && *near < std::cos(std::fmin(reach + 1.001 * dt + 1e-12, 3.14159))) return;
        auto stay = tube_interval(math::ds_relative({T, tb}, w.ship), reach);
        if (stay && stay->enter > 0 && stay->enter <= dt) w.contacts.push_back({stay->enter, index});
    };
    for (std::size_t i = 0; i < w.objects.size(); ++i) {
        const object& o = w.objects[i];
        if (o.kind == object_kind::missile || !in_window(o, w.ship.tb)) continue;
        consider(o.T, o.tb, o.kind == object_kind::pickup ? pickup_reach : bullet_reach, i);
    }
    consider(mat4::identity(), w.ship.tb, (p.ship_radius + p.star_radius) * p.scale, home_star);
    std::sort(w.contacts.begin(), w.contacts.end(),
              [](const contact_event& a, const contact_event& b) { return a.at < b.at || (a.at == b.at && a.index < b.index); });
    for (const contact_event& c : w.contacts) {
        if (c.index == home_star) crash(w, p, c.at, "crashed into the home star");
        else if (w.objects[c.index].kind == object_kind::pickup) collect(w, p, w.objects[c.index]);
        else crash(w, p, c.at, "crashed into a star");
    }
    std::erase_if(w.objects, [](const object& o) { return o.gone; });
}

// Moves the ship's star time to where its present slice crosses the star's worldline.
void reanchor(world& w, double dt)
{
    auto c = math::ds_slice_crossing(math::isometry_inverse(math::ds_signature, w.ship.T));
    // Within reach: the star is on the ship's side of the slice (closer than its horizon).
    w.star_visible = c && c->event[2] > 0;
    w.star_rate = c ? c->t / dt : 0;
    if (c) {
        w.ship.T = math::ds_time(-c->t) * w.ship.T;
        w.ship.tb += c->t;
    }
    w.lost_for = w.star_visible ? 0 : w.lost_for + dt;
    if (w.star_visible) w.score = std::max(w.score, w.ship.tb);
}

void forget_past(world& w)
{
    // Objects whose window ended long ago (with margin: the star time seen can go back when
    // the ship turns) are dropped.
    double now = w.ship.tb;
    std::erase_if(w.objects, [now](const object& o) { return now > o.tb + o.after + tau; });
}

}  // namespace

void step(world& w, const params& p, const controls& c)
{
    if (over(w)) return;
    double dt = p.tick_time();
    bool boosted = thrust(w, p, c, dt);
    fire(w, p, c);
    number_new_objects(w);
    record(w, boosted, dt);
    collide(w, p, dt);
    w.ship.T = w.ship.T * math::ds_time(dt);
    math::ds_renormalise(w.ship.T);
    w.ship_time += dt;
    w.ticks += 1;
    w.oxygen -= dt;
    w.invincible = std::max(0.0, w.invincible - dt);
    reanchor(w, dt);
    fly_missiles(w, p);
    forget_past(w);
    if (p.waves && w.star_visible)
        schedule(default_patterns(), w.ship.tb + p.future_shown, p.scale, w.random, w.wave_cursor, w.objects);
    if (w.star_visible) schedule_pickups(w.ship.tb + p.future_shown, p.scale, w.random, w.pickup_cursor, w.objects);
    number_new_objects(w);
    if (w.reason.empty() && w.oxygen <= 0) w.reason = "suffocated";
    if (w.reason.empty() && w.lost_for >= p.lost_after) w.reason = "lost the home star";
}

}  // namespace ds
