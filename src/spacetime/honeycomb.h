// The {4,3,5} honeycomb of hyperbolic 3-space (cubes, five around each edge), for the H^3 dual
// view of de Sitter space.
//
// H^3 is {x : g(x,x) = -1, x3 > 0} in the signature (+,+,+,-) of dS, so the isometries of dS act
// on it too. The cube C0 is centred at e3 with faces x_i = +-b x3 (Klein coordinates
// x_i / x3 = +-b); the dihedral angle between adjacent faces satisfies cos = b^2 / (1 - b^2),
// which is 2 pi / 5 for b^2 = c / (1 + c), c = cos(2 pi / 5). The honeycomb is what the
// reflections in the faces of C0 generate; its edges near C0 are listed once (built by a
// breadth-first walk over cells, deduplicated by position: cosmetic, never simulated).
#pragma once

#include <array>
#include <vector>

#include "math/linear.h"

namespace spacetime {

struct honeycomb {
    double b = 0;  // the faces of C0 in Klein coordinates
    std::vector<std::array<math::vec4, 2>> edges;

    // Every edge of the cells whose centres are within `radius` of e3.
    static const honeycomb& around_origin();
    // The reflection in the face x_axis = side * b x3 of C0 (side = +-1).
    math::mat4 reflection(int axis, int side) const;
    // Replaces `view` (points -> camera) by view R_1 ... R_k, with reflections of the honeycomb,
    // until the camera's position view^-1 e3 lies in C0: the honeycomb is drawn the same
    // (view R maps it onto the same set), and its listed edges are then the ones around the camera.
    void reduce(math::mat4& view) const;
};

}  // namespace spacetime
