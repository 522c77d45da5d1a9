// Objects per tile (rocks, turrets and their rings, gate resources), from the map key and the
// tile's address.
#include "ads/generate.h"

#include <cmath>
#include <numbers>

#include "ads/generate_rolls.h"

namespace ads {
namespace {

constexpr double tau = 2 * std::numbers::pi;
constexpr double turret_frequency = 0.02;  // times ads.rock_density, per eligible tile
constexpr double gate_resource_chance = 0.2;
constexpr int ring_size = 6;

// {7,3} circumradius in H^2: cosh R = cot(pi/7) cot(pi/3).
double circumradius()
{
    return std::acosh(1 / std::tan(std::numbers::pi / 7) / std::tan(std::numbers::pi / 3));
}

// A point of S uniform by area in the part of the tile centred at O within H^2 radius `maxr`
// (area grows as cosh r - 1), kept only inside the heptagon.
math::vec4 point_in_tile(shell::rng& g, double maxr)
{
    double big = std::cosh(maxr) - 1;
    for (;;) {
        double r = std::acosh(1 + g.uniform01() * big) / 2;  // slice distance: half the H^2 one
        double a = g.uniform(0, tau);
        math::vec4 y{{std::sinh(r) * std::cos(a), std::sinh(r) * std::sin(a), 0, std::cosh(r)}};
        if (tiling::exit_edge(y) < 0) return y;
    }
}

// The reference's placement: position, a uniform phase and orientation, and a rapidity below
// the maximum: left_translation(y) M^phase turn(orientation) boost(0, 2, rapidity).
math::shift_matrix placement(shell::rng& g, double maxr, double max_rapidity)
{
    math::vec4 y = point_in_tile(g, maxr);
    double phase = g.uniform(0, tau), orientation = g.uniform(0, tau);
    double rapidity = g.uniform(0, 1) * max_rapidity;
    return math::lift(math::left_translation(y)) * math::time_shift(phase) * math::lift(tiling::turn(orientation)) *
           math::lift(math::boost(0, 2, rapidity));
}

// The reference's expiry threshold: 20/U - 15, U uniform in (0, 1].
double expiry_threshold(shell::rng& g) { return 20 / (1 - g.uniform01()) - 15; }

// None, hull, ammo, fuel, oxygen or the land's treasure, 1/6 each.
content draw_content(shell::rng& g, int slot)
{
    auto c = static_cast<int>(g.below(6));
    if (c == 5) return slot >= 0 ? treasure_of(slot) : content::none;
    return static_cast<content>(c);
}

object body(kind what, tiling::tile_id t, const math::shift_matrix& at, int slot, shell::rng& g)
{
    object o;
    o.what = what;
    o.where = {t, at};
    o.slot = static_cast<std::int8_t>(slot);
    o.expires_above = expiry_threshold(g);
    return o;
}

}  // namespace

std::vector<object> rocks_of(const world& w, tiling::tile_id t)
{
    std::vector<object> rocks;
    shell::rng g = tile_generator(w, t, roll::objects);
    std::int64_t count = g.poisson(w.r.rock_density);
    for (std::int64_t i = 0; i < count; ++i) {
        math::shift_matrix at = placement(g, circumradius(), w.r.rock_rapidity);
        content holds = static_cast<content>(g.below(6));  // none..oxygen, or platinum
        object rock = body(kind::rock, t, at, 0, g);
        rock.holds = holds;
        rocks.push_back(rock);
    }
    return rocks;
}

// The reference drops a rock whose centre would ever enter a barrier cell; its lands are
// regions many cells across. Ours are smaller (about one tile in nine is a Great Wall), and
// dropping would leave about a quarter of the rolled rocks (2319 of 3020 within 8 steps over
// five seeds), far below the reference's Poisson(0.25) per Asteroid Field tile. So a rock
// rolled onto such a path is placed again (position, phase, orientation, rapidity; its content
// and expiry stay) from the tile's own stream, up to this many times, and dropped only after.
constexpr int rock_placements_again = 8;

std::vector<object> made_rocks(world& w, tiling::tile_id t)
{
    std::vector<object> rocks = rocks_of(w, t);
    if (!w.r.terrain || rocks.empty()) return rocks;  // physics tests: no Great Walls to stop a rock
    if (is_great_wall(w, t) && !near_start(w, t)) return {};
    std::vector<object> made;
    shell::rng again = tile_generator(w, t, roll::rock_again);
    for (object rock : rocks) {
        bool clear = !meets_great_wall(w, rock);
        for (int i = 0; !clear && i < rock_placements_again; ++i) {
            rock.where.at = placement(again, circumradius(), w.r.rock_rapidity);
            clear = !meets_great_wall(w, rock);
        }
        if (clear) made.push_back(rock);
    }
    return made;
}

namespace {

void add_rocks(world& w, tiling::tile_id t)
{
    for (const object& rock : made_rocks(w, t)) add_object(w, rock);
}

void add_gate_resource(world& w, tiling::tile_id t)
{
    shell::rng g = tile_generator(w, t, roll::gate_resource);
    if (!g.chance(gate_resource_chance)) return;
    math::shift_matrix at = placement(g, circumradius() / 2, w.r.rock_rapidity / 100);
    content holds = draw_content(g, 1);
    object o = body(kind::resource, t, at, 1, g);
    o.holds = holds;
    if (holds != content::none) add_object(w, o);
}

bool war_zone_all_round(world& w, tiling::tile_id t)
{
    for (int i = 0; i < tiling::sides; ++i) {
        tiling::tile_id a = w.tiles.neighbour(t, i);
        if (land_of(w, a) != land::war_zone) return false;
        for (int j = 0; j < tiling::sides; ++j)
            if (land_of(w, w.tiles.neighbour(a, j)) != land::war_zone) return false;
    }
    return true;
}

// A turret and its ring: six resources on the turret's rigid body (its frame times a
// translation commuting with M^t), so each moves with the turret, every point geodesically.
void add_turrets(world& w, tiling::tile_id t)
{
    if (!war_zone_all_round(w, t)) return;
    shell::rng g = tile_generator(w, t, roll::turrets);
    std::int64_t count = g.poisson(turret_frequency * w.r.rock_density);
    for (std::int64_t i = 0; i < count; ++i) {
        math::shift_matrix at = placement(g, circumradius(), w.r.rock_rapidity / 10);
        add_object(w, body(kind::turret, t, at, 2, g));
        for (int k = 0; k < ring_size; ++k) {
            double a = k * tau / ring_size, d = w.r.ring_distance();
            math::vec4 q{{std::sinh(d) * std::cos(a), std::sinh(d) * std::sin(a), 0, std::cosh(d)}};
            content holds = draw_content(g, 2);
            object o = body(kind::resource, t, at * math::lift(math::left_translation(q)), 2, g);
            o.holds = holds;
            if (holds != content::none) add_object(w, o);
        }
    }
}

}  // namespace

void generate_tile(world& w, tiling::tile_id t)
{
    if (tile_at(w, t).generated) return;
    tile_state s;
    s.where = land_of(w, t);
    s.kind = w.r.terrain ? wall_of(w, t) : wall::none;
    s.generated = true;
    w.tile_info[t] = s;
    ++w.tiles_filled;
    switch (s.where) {
    case land::asteroid_field: add_rocks(w, t); break;
    case land::gate_zone:
        if (s.kind == wall::gate) add_gate_resource(w, t);
        break;
    case land::war_zone: add_turrets(w, t); break;
    case land::space_roads: break;
    }
}

}  // namespace ads
