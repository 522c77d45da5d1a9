// The AdS spacetime around the ship, in perspective: every event at the log map of the ship's
// frame (math/logmap.h), objects as stacks of outlines along their worldlines, the present
// slice's map as the floor, the light cone, and the grid of velocities around the map's rest
// frame (whose motion under thrust is the Klein-disk isometry of the boost).
//
// The dual spacetime is the same picture after conjugating every ship-relative isometry X by
// the swap D of (x0, x1) with (x2, x3): D X D exchanges the left and right actions of SL(2,R)
// on AdS = SL(2,R) (the time flow M^t commutes with D, so objects still move by it). The
// conjugates live in the wrapped AdS: their shifts are dropped, events are read at their
// principal angle, and the map (built from left actions) is not drawn.
#pragma once

#include <optional>
#include <vector>

#include "ads/world.h"
#include "math/logmap.h"
#include "render/painter.h"
#include "spacetime/diagram.h"

namespace ads {

// One outline of a stack: the proper time of its copy on the object's worldline, and where its
// centre and vertices are in the ship's tangent space (nothing for a vertex no geodesic reaches;
// no vertices at all for a copy whose centre is beyond spacetime::picture_reach).
struct stack_copy {
    double proper_time = 0;
    std::optional<math::tangent> centre;
    std::vector<std::optional<math::tangent>> vertices;
};

// The copies of object `index` (which must be near the ship) that fall inside its life:
// proper times s0 + k step for |k| <= copies, s0 where its worldline crosses the ship's slice.
// `viewer` is the frame of whoever looks, relative to the ship's tile (the ship: w.ship.at).
std::vector<stack_copy> object_stack(const world& w, std::int32_t index, const spacetime::options& o, bool dual,
                                     const math::shift_matrix& viewer);
inline std::vector<stack_copy> object_stack(const world& w, std::int32_t index, const spacetime::options& o, bool dual)
{
    return object_stack(w, index, o, dual, w.ship.at);
}

// The map's rest direction (the static worldline through the ship's event) in the ship's tangent
// space: a unit future timelike vector.
math::tangent map_rest_direction(const math::shift_matrix& viewer);
inline math::tangent map_rest_direction(const world& w) { return map_rest_direction(w.ship.at); }

void draw_spacetime(render::painter& p, const world& w, const spacetime::options& o, bool dual);
// The same from another viewer (the paused camera, a watched object): its frame relative to the
// ship's tile; the ship is drawn at the centre only when it is the viewer.
void draw_spacetime(render::painter& p, const world& w, const spacetime::options& o, bool dual,
                    const math::shift_matrix& viewer, bool viewer_is_ship);

}  // namespace ads
