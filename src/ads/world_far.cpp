// Missiles beyond the simulated tiles: a missile's path is followed tile by tile (walk_path), and
// in each tile it crosses it meets that tile's wall and every rock or turret whose body ever
// touches the tile, wherever that body is homed.
//
// The bodies a tile can meet are listed when they are made (`world::passing`, under the tile's
// key): a body's tube over a whole period (its geodesic comes back to the same fibres after pi)
// touches the tiles its centre crosses and some of their neighbours, found with first_pass. A missile (a point) that meets a body does so
// in the tile its centre is in, which that body touches, so the lists miss nothing. What is found
// depends only on the worldlines and the tiles filled (a function of the ticks), never on the
// frames drawn or the view.
#include <algorithm>
#include <numbers>

#include "ads/collide.h"
#include "ads/world_parts.h"

namespace ads {
namespace {

double passing_radius(const world& w, kind k)
{
    return k == kind::turret ? w.r.turret_radius() : w.r.rock_radius();
}

struct touched_tile {
    tiling::tile_id tile;
    math::shift_matrix frame;  // relative to the body's home
};

bool listed(const std::vector<touched_tile>& v, tiling::tile_id t)
{
    return std::any_of(v.begin(), v.end(), [&](const touched_tile& x) { return x.tile == t; });
}

}  // namespace

void list_passage(world& w, std::int32_t index)
{
    const object& o = w.objects[index];
    if (o.what != kind::rock && o.what != kind::turret) return;
    if (o.where.tile < 0) return;
    std::vector<touched_tile> touched;
    walk_path(w.tiles, o.where.tile, o.where.at, 0, std::numbers::pi, [&](const path_tile& p) {
        if (!listed(touched, p.tile)) touched.push_back({p.tile, p.frame});
        return false;
    });
    // A body touching a tile has its centre in that tile or in a neighbour: tiles that share no
    // edge are at least H^2 0.49 apart (slice 0.25: two edges of a heptagon with one between
    // them, sinh d = sinh(edge) sin 120 degrees), more than a rock's or a turret's radius (0.11,
    // 0.15 at creature scale 1). So one ring round the centre's tiles
    // holds them all. (Flooding on from touched tiles instead runs away for fast bodies, whose
    // pushed-out tile test is generous far along the path.)
    double radius = passing_radius(w, o.what);
    std::size_t centre_tiles = touched.size();
    for (std::size_t i = 0; i < centre_tiles; ++i) {
        for (int e = 0; e < tiling::sides; ++e) {
            tiling::tile_id n = w.tiles.neighbour(touched[i].tile, e);
            if (listed(touched, n)) continue;
            math::shift_matrix frame = touched[i].frame * tiling::crossing(w.tiles, touched[i].tile, e);
            math::mat4 b = math::wrapped(math::inverse(frame) * o.where.at);
            if (first_pass(b, radius, 0, std::numbers::pi)) touched.push_back({n, frame});
        }
    }
    for (const touched_tile& t : touched)
        w.passing[w.tiles.key(t.tile)].push_back({index, math::inverse(t.frame) * o.where.at});
}

std::optional<far_hit> far_flight(world& w, tiling::tile_id start, const math::shift_matrix& f, double from, double to,
                                  bool with_bodies)
{
    std::optional<far_hit> best;
    double until = to;
    math::mat4 mover = math::wrapped(f);
    walk_path(w.tiles, start, f, from, to, [&](const path_tile& p) {
        if (p.enter > until) return true;
        double hi = std::fmin(p.leave, until);
        bool near = w.near_index.count(p.tile) > 0;
        // A tile forgotten and made again by this walk gets its state back (a filled tile stays
        // filled, a destroyed wall destroyed), as a near tile does: forgetting changes nothing.
        if (!near) restore_tile(w, p.tile);
        if (!near && tile_at(w, p.tile).generated) {
            math::mat4 inverse = math::wrapped(math::inverse(p.frame));
            if (auto c = tile_wall_contact(w, p.tile, p.frame, inverse, f, mover, 0, p.enter, hi, true)) {
                if (c->s <= until) best = far_hit{-1, p.tile, {}, c->s, c->tile_time}, until = c->s;
            }
        }
        auto listed_here = with_bodies ? w.passing.find(w.tiles.key(p.tile)) : w.passing.end();
        if (listed_here == w.passing.end()) return false;
        for (const world::passing_body& b : listed_here->second) {
            const object& o = w.objects[b.index];
            if (o.where.tile >= 0 && w.near_index.count(o.where.tile)) continue;  // in bodies_near
            math::shift_matrix frame = p.frame * b.frame;
            math::mat4 inverse = math::isometry_inverse(math::ads_signature, math::wrapped(frame));
            auto s = missile_into_body(w, o.what, inverse, mover, p.enter, std::fmin(hi, until));
            if (!s) continue;
            double tau = body_time(math::inverse(frame) * f, *s);
            if (!(tau >= o.life_start && tau < o.life_end)) continue;
            best = far_hit{b.index, p.tile, b.frame, *s, tau}, until = *s;
        }
        return false;
    });
    return best;
}

const math::shift_matrix* missile_home_frame(const world& w, std::int32_t k)
{
    if (const math::shift_matrix* near = near_frame(w, w.objects[k].where.tile)) return near;
    auto carried = w.missile_homes.find(k);
    return carried == w.missile_homes.end() ? nullptr : &carried->second;
}

// A frame F relative to the old tile is moved^-1 F relative to the new one. Tile frames relative
// to each other never change, so the frame carried is the one composed along the tiles the ship
// crossed since the missile was fired; the near frames are used again once its home is near.
void carry_missile_homes(world& w, const math::shift_matrix& moved)
{
    math::shift_matrix back = math::inverse(moved);
    std::unordered_map<std::int32_t, math::shift_matrix> carried;
    for (std::int32_t k : w.flying)
        if (const math::shift_matrix* home = missile_home_frame(w, k)) carried.emplace(k, back * *home);
    w.missile_homes = std::move(carried);
}

}  // namespace ads
