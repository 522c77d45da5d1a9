// The tiles a geodesic's centre passes through, one after the other (see collide.h).
#include <cmath>

#include "ads/collide.h"
#include "tiling/anchor.h"

namespace ads {
namespace {

// How far past a tile's exit the next tile is looked for: the point is then outside by about
// the speed times this, far above the edge margin of tiling::exit_edge (1e-12) and far below
// anything the game resolves.
constexpr double step_past = 1e-9;

// The tile holding f M^s O, with its frame relative to the frame f is given in (start's).
struct located {
    tiling::tile_id tile;
    math::shift_matrix frame;
};
located locate_at(tiling::tessellation& tiles, tiling::tile_id start, const math::shift_matrix& f, double s)
{
    math::shift_matrix event = f * math::time_shift(s);
    tiling::anchored a{start, event};
    tiling::reanchor(tiles, a);
    // a.at = frame^-1 event, so frame = event a.at^-1.
    return {a.tile, event * math::inverse(a.at)};
}

}  // namespace

void walk_path(tiling::tessellation& tiles, tiling::tile_id start, const math::shift_matrix& f, double lo, double hi,
               const std::function<bool(const path_tile&)>& visit)
{
    if (!(lo <= hi)) return;
    located here = locate_at(tiles, start, f, lo);
    double s = lo;
    // A path crosses a tile in at least ~0.25 H^2 units; the bound only stops a path that is
    // no geodesic any more (NaN).
    for (int steps = 0; steps < 4096; ++steps) {
        const math::shift_matrix rel = math::inverse(here.frame) * f;  // the path in this tile's frame
        math::mat4 b = math::wrapped(rel);
        auto pass = first_pass(b, 0, s, hi);
        double leave = pass ? std::fmax(s, pass->leave) : s;
        if (visit({here.tile, here.frame, s, leave})) return;
        if (leave >= hi) return;
        // The next tile is the one holding the point just past the exit; its stretch starts at
        // the exit itself (on its edge, going in), so the stretches join up.
        double next = std::fmin(hi, std::fmax(leave + step_past, std::nextafter(s, hi)));
        located there = locate_at(tiles, here.tile, rel, next);
        bool moved = there.tile != here.tile;
        here = {there.tile, here.frame * there.frame};
        s = moved ? leave : next;  // a graze of an edge (the same tile again) moves on
    }
}

}  // namespace ads
