// Lands, Great Walls, wall clusters and gates, from the map key and the tile addresses.
#include <numbers>
#include <string>
#include <vector>

#include "ads/collide.h"
#include "ads/generate.h"
#include "ads/generate_rolls.h"

namespace ads {
namespace {

constexpr int region_rings = 3;
constexpr double cluster_seed_chance = 0.06;
constexpr double gate_chance = 0.5;

// The root of the tile's region: its ancestor at the last multiple of three rings.
tiling::tile_id region_root(world& w, tiling::tile_id t)
{
    int d = w.tiles.distance(t);
    for (int k = d % region_rings; k > 0; --k) t = w.tiles.neighbour(t, 0);
    return t;
}

// Deeper regions come later; at equal depth, the greater address.
bool region_later(world& w, tiling::tile_id a, tiling::tile_id b)
{
    tiling::tile_id ra = region_root(w, a), rb = region_root(w, b);
    int da = w.tiles.distance(ra), db = w.tiles.distance(rb);
    if (da != db) return da > db;
    return w.tiles.address(ra) > w.tiles.address(rb);
}

}  // namespace

bool is_great_wall(world& w, tiling::tile_id t)
{
    land own = land_of(w, t);
    if (own == land::space_roads) return false;
    for (int e = 0; e < tiling::sides; ++e) {
        tiling::tile_id n = w.tiles.neighbour(t, e);
        land other = land_of(w, n);
        if (other != own && other != land::space_roads && region_later(w, t, n)) return true;
    }
    return false;
}

// The cluster a seed tile builds, if it seeds one: which tiles, and the wall kind.
namespace {

struct cluster {
    wall kind = wall::none;
    std::vector<tiling::tile_id> tiles;
};

cluster cluster_of(world& w, tiling::tile_id seed)
{
    cluster c;
    if (land_of(w, seed) != land::asteroid_field) return c;
    shell::rng g = tile_generator(w, seed, roll::cluster);
    bool seeds = g.chance(cluster_seed_chance);
    bool solid = g.chance(0.5);
    if (!seeds) return c;
    c.kind = solid ? wall::solid : wall::destructible;
    c.tiles.push_back(seed);
    for (int i = 0; i < tiling::sides; ++i) {
        tiling::tile_id c1 = w.tiles.neighbour(seed, i);
        bool take1 = g.chance(0.5);
        bool rolls2[tiling::sides];
        for (bool& r : rolls2) r = g.chance(0.5);  // drawn whatever happens: fixed consumption
        if (!take1 || land_of(w, c1) != land::asteroid_field) continue;
        c.tiles.push_back(c1);
        for (int j = 0; j < tiling::sides; ++j) {
            tiling::tile_id c2 = w.tiles.neighbour(c1, j);
            if (rolls2[j] && land_of(w, c2) == land::asteroid_field) c.tiles.push_back(c2);
        }
    }
    return c;
}

// The tiles within two steps of t (t included).
std::vector<tiling::tile_id> two_steps(world& w, tiling::tile_id t)
{
    std::vector<tiling::tile_id> out{t};
    for (int i = 0; i < tiling::sides; ++i) {
        tiling::tile_id a = w.tiles.neighbour(t, i);
        out.push_back(a);
        for (int j = 0; j < tiling::sides; ++j) out.push_back(w.tiles.neighbour(a, j));
    }
    return out;
}

wall cluster_wall(world& w, tiling::tile_id t)
{
    wall best = wall::none;
    for (tiling::tile_id seed : two_steps(w, t)) {
        cluster c = cluster_of(w, seed);
        if (c.kind == wall::none || best == wall::solid) continue;
        for (tiling::tile_id x : c.tiles)
            if (x == t) best = c.kind == wall::solid ? wall::solid : wall::destructible;
    }
    return best;
}

// The tiles a rock can reach: a rock (rapidity <= 1.5, slice distance <= 1.5, H^2 <= 3) stays
// within 4 steps of home.
constexpr int sweep_steps = 4;

// Whether the body of a rock (made within `sweep_steps` of t, and not dropped at a Great Wall)
// ever passes through t's tube. A rock's geodesic comes back to the same fibres after pi
// (M^pi = -Id), so [0, pi] covers it.
bool swept_by_rock(world& w, tiling::tile_id t)
{
    tiling::tiles_nearby near(w.tiles, t, sweep_steps);  // frames only for the tiles with rocks
    for (std::size_t i = 0; i < near.size(); ++i) {
        if (land_of(w, near.tile(i)) != land::asteroid_field) continue;
        for (const object& rock : made_rocks(w, near.tile(i))) {
            math::mat4 b = math::wrapped(near.frame(i) * rock.where.at);
            if (first_pass(b, w.r.rock_radius(), 0, std::numbers::pi)) return true;
        }
    }
    return false;
}

}  // namespace

// The reference traces the rock's centre (its worldline, cell by cell) and drops it when a cell
// on the way is a Great Wall: the same walk here, over a whole period, at any rapidity.
bool meets_great_wall(world& w, const object& rock)
{
    bool met = false;
    walk_path(w.tiles, rock.where.tile, rock.where.at, 0, std::numbers::pi, [&](const path_tile& p) {
        met = is_great_wall(w, p.tile) && !near_start(w, p.tile);
        return met;
    });
    return met;
}

bool near_start(const world& w, tiling::tile_id t) { return w.tiles.distance(t) <= 1; }

// A region's land is drawn from its root's address and the land of the region above it (the
// root three rings up the tree): a chain from the start region, worked out once per root. Other
// tiles take their root's land (up to two steps up the tree), so no tile but a root builds its
// address.
land land_of(world& w, tiling::tile_id t)
{
    if (static_cast<std::size_t>(t) < w.land_memo.size() && w.land_memo[t] >= 0)
        return static_cast<land>(w.land_memo[t]);
    land current = land::space_roads;
    if (w.tiles.distance(t) >= region_rings) {
        tiling::tile_id root = region_root(w, t);
        if (root != t) {
            current = land_of(w, root);
        } else {
            tiling::tile_id above = t;
            for (int k = 0; k < region_rings; ++k) above = w.tiles.neighbour(above, 0);
            land outer = land_of(w, above);
            shell::rng g = address_generator(w, w.tiles.address(t), roll::land);
            int pick = static_cast<int>(g.below(3));
            current = static_cast<land>(pick >= static_cast<int>(outer) ? pick + 1 : pick);
        }
    }
    if (w.land_memo.size() <= static_cast<std::size_t>(t)) w.land_memo.resize(static_cast<std::size_t>(t) + 1, -1);
    w.land_memo[t] = static_cast<std::int8_t>(current);
    return current;
}

wall wall_of(world& w, tiling::tile_id t)
{
    if (near_start(w, t)) return wall::none;
    if (is_great_wall(w, t)) return wall::great_wall;
    switch (land_of(w, t)) {
    case land::asteroid_field: {
        wall k = cluster_wall(w, t);
        return k != wall::none && swept_by_rock(w, t) ? wall::none : k;
    }
    case land::gate_zone: {
        bool gate = tile_generator(w, t, roll::gate).chance(gate_chance);
        return gate && !swept_by_rock(w, t) ? wall::gate : wall::none;
    }
    default: return wall::none;
    }
}

}  // namespace ads
