// Two pictures of de Sitter spacetime beyond the present slice: the spacetime around the ship in
// perspective (as in AdS: events at the log map of the ship's frame, objects as stacks of
// outlines along their worldlines, the light cone, the velocity grid around the main star's
// frame), and the H^3 dual view.
//
// The dual view: dS = {g(x,x) = +1} and H^3 = {g(x,x) = -1, x3 > 0} share the signature
// (+,+,+,-) and so their isometries. The ship's view isometry W = (L^{tb} T_ship)^-1, applied to
// H^3, places a camera at e3 looking along +x2 (the ship's time L_34 translates H^3 along x2:
// time passing moves the camera forward; thrust L_14 / L_24 moves it sideways). Each object's
// frame A (relative to the ship) puts it at the H^3 point A e3; its position on the ship's
// slice, a point x of dS with x3 = 0, is the projective point (x0 : x1 : x2 : x3) outside the
// Klein ball, at infinity for x3 = 0 (the paper's "points of S at infinity"): a ghost. The
// {4,3,5} honeycomb marks H^3. Perspective from the camera is the projection (x0/x2, x1/x2),
// the same for points of H^3, ideal points and ultra-ideal ones; the Klein ball view shows the
// ball from outside, the ghosts at the ideal points in their directions.
#pragma once

#include <optional>
#include <vector>

#include "ds/world.h"
#include "math/logmap.h"
#include "render/painter.h"
#include "spacetime/diagram.h"

namespace ds {

struct stack_copy {
    double proper_time = 0;  // relative to the object's frame
    std::optional<math::tangent> centre;
    std::vector<std::optional<math::tangent>> vertices;
};

// Copies at the proper times s0 + k step (|k| <= copies) of an object seen from the ship with
// frame A (relative_to_ship), s0 where it crosses the ship's slice; `radius` the body's size.
std::vector<stack_copy> object_stack(const math::mat4& a, double radius, int vertices, const spacetime::options& o);

// `viewer` is whoever looks: the ship, or the paused camera (math::ds_frame as the ship's).
void draw_spacetime(render::painter& p, const world& w, const params& prm, const spacetime::options& o,
                    const math::ds_frame& viewer);

// The ship's view isometry of H^3 with the honeycomb's symmetries taken out (camera inside C0).
math::mat4 dual_view(const math::ds_frame& viewer);

struct dual_options {
    bool klein_ball = false;
    std::uint32_t ghost_rgba = 0x800080FF;  // view.ghost_color
};
void draw_dual(render::painter& p, const world& w, const params& prm, const dual_options& o, const math::ds_frame& viewer);

}  // namespace ds
