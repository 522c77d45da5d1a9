// Walking the known tiles out to an observer away from the ship (see view_beyond.h).
#include "ads/view_beyond.h"

#include <deque>

#include "ads/view_cross.h"
#include "tiling/frames.h"

namespace ads {
namespace {

constexpr int most_steps_out = 256;  // the walk towards the observer; each step gets nearer

// The frame of the neighbour across edge e of a tile with frame f, from a known link.
math::shift_matrix across(const math::shift_matrix& f, int e, const tiling::tessellation::link_info& link)
{
    math::shift_matrix a = tiling::edge_transform(e, link.back);
    a.h = a.h + tiling::level_shift(link.level);
    return f * a;
}

// cosh of the slice distance from the observer to the centre of the tile with frame f, where
// the centre's static worldline meets the observer's present slice (as the views order tiles).
double cosh_from(const math::shift_matrix& eye_inverse, const math::shift_matrix& f)
{
    return cosh_distance(cross_present(lines_of(math::wrapped(eye_inverse * f)), math::ads_origin));
}

}  // namespace

const math::shift_matrix* beyond_tiles::frame_of(const world& w, tiling::tile_id t) const
{
    if (const math::shift_matrix* f = near_frame(w, t)) return f;
    auto it = index.find(t);
    return it == index.end() ? nullptr : &tiles[it->second].frame;
}

void find_tiles_beyond(const world& w, const math::shift_matrix& eye, beyond_tiles& out)
{
    out.clear();
    const math::shift_matrix eye_inverse = math::inverse(eye);
    // Downhill from the ship's tile: to the known neighbour whose centre is nearest the observer,
    // while that is nearer than the tile we are in (the tiles are the Voronoi cells of their
    // centres, so this ends in the observer's cell unless a link is not known yet).
    tiling::tile_id at = w.ship.tile;
    math::shift_matrix frame;
    double here = cosh_from(eye_inverse, frame);
    for (int step = 0; step < most_steps_out; ++step) {
        tiling::tile_id best = -1;
        math::shift_matrix best_frame;
        double best_d = here;
        for (int e = 0; e < tiling::sides; ++e) {
            tiling::tessellation::link_info link = w.tiles.known_neighbour(at, e);
            if (link.tile < 0) continue;
            math::shift_matrix f = across(frame, e, link);
            double d = cosh_from(eye_inverse, f);
            if (d < best_d) best = link.tile, best_frame = f, best_d = d;
        }
        if (best < 0) break;
        at = best, frame = best_frame, here = best_d;
    }
    if (at == w.ship.tile) return;
    // Every known tile within near_radius steps of it, breadth first; those near the ship are
    // drawn as near tiles already.
    std::unordered_map<tiling::tile_id, int> steps{{at, 0}};
    std::deque<tiling::placed_tile> queue{{at, 0, frame}};
    while (!queue.empty()) {
        tiling::placed_tile p = queue.front();
        queue.pop_front();
        if (!near_frame(w, p.tile)) {
            out.index.emplace(p.tile, out.tiles.size());
            out.tiles.push_back(p);
        }
        if (p.steps == near_radius) continue;
        for (int e = 0; e < tiling::sides; ++e) {
            tiling::tessellation::link_info link = w.tiles.known_neighbour(p.tile, e);
            if (link.tile < 0 || !steps.emplace(link.tile, p.steps + 1).second) continue;
            queue.push_back({link.tile, p.steps + 1, across(p.frame, e, link)});
        }
    }
    for (const tiling::placed_tile& p : out.tiles) {
        if (!tile_at(w, p.tile).generated) continue;
        auto homed = w.at_tile.find(p.tile);
        if (homed == w.at_tile.end()) continue;
        for (std::int32_t k : homed->second) {
            const object& o = w.objects[static_cast<std::size_t>(k)];
            if (o.where.tile != p.tile) continue;
            math::shift_matrix f = p.frame * o.where.at;
            out.bodies.push_back({k, f, math::mat4{}});
        }
    }
}

}  // namespace ads
