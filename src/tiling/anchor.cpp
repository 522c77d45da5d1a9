// Re-anchoring by walking to the nearest neighbour centre (see anchor.h).
#include "tiling/anchor.h"

#include <array>
#include <cmath>

#include "tiling/frames.h"

namespace tiling {

namespace {

constexpr double edge_margin = 1e-12;

struct edge_directions {
    std::array<double, sides> c, s;
    double lhs_scale, rhs_scale;  // cosh d - 1 and 2 sinh d
};

const edge_directions& directions()
{
    static const edge_directions dirs = [] {
        edge_directions t{};
        for (int i = 0; i < sides; ++i) {
            t.c[i] = std::cos(2 * 3.141592653589793116 * i / sides);
            t.s[i] = std::sin(2 * 3.141592653589793116 * i / sides);
        }
        double d = centre_distance();
        t.lhs_scale = std::cosh(d) - 1;
        t.rhs_scale = 2 * std::sinh(d);
        return t;
    }();
    return dirs;
}

}  // namespace

// With k = (y1, y2) / y4 (the Klein point of S, which is the Poincare point of H^2), the H^2
// point is (2 k, 1 + |k|^2) / (1 - |k|^2) on the hyperboloid. Its cosh-distance to O is
// proportional to 1 + |k|^2 and to the neighbour centre (sinh d u_i, cosh d) to
// (1 + |k|^2) cosh d - 2 sinh d (k . u_i): the nearest neighbour maximises k . u_i, and it is
// nearer than O when (1 + |k|^2)(cosh d - 1) < 2 sinh d (k . u_i).
int exit_edge(const math::vec4& y)
{
    const edge_directions& dirs = directions();
    double k0 = y[0] / y[3], k1 = y[1] / y[3];
    int best = 0;
    double best_dot = k0 * dirs.c[0] + k1 * dirs.s[0];
    for (int i = 1; i < sides; ++i) {
        double dot = k0 * dirs.c[i] + k1 * dirs.s[i];
        if (dot > best_dot) best = i, best_dot = dot;
    }
    // A point within rounding of an edge stays where it is (the margin is far below any
    // distance the game resolves): otherwise rounding on the two sides of an edge could send
    // it back and forth for ever.
    double lhs = (1 + k0 * k0 + k1 * k1) * dirs.lhs_scale;
    bool outside = lhs * (1 + edge_margin) < dirs.rhs_scale * best_dot;
    return outside ? best : -1;
}

int reanchor(tessellation& tiles, anchored& a)
{
    if (a.at.T[2][3] != 0 || !(a.at.T[3][3] > 0)) a.at = math::canonical(a.at.T, a.at.h);
    // A point at H^2 distance D = 2 acosh(y4) is reached in well under 4 D + 16 crossings (each
    // tile along the way is at least a quarter of a unit across); the bound only stops the walk
    // for a state that is not a point any more (far beyond precision, or a null vector).
    double limit = 16 + 8 * std::acosh(std::fmax(1.0, a.at.T[3][3]));
    int crossings = 0;
    for (; crossings < limit; ++crossings) {
        if (a.at.T[2][3] != 0 || !(a.at.T[3][3] > 0)) a.at = math::canonical(a.at.T, a.at.h);
        int e = exit_edge(a.at.T.column(3));
        if (e < 0) break;
        // The frame of t is frame(nb) crossing_back, so the object's frame relative to nb is
        // crossing_back * at. Each crossing strictly nears the point to the centre: it ends.
        a.at = math::compose(crossing_back(tiles, a.tile, e), a.at);
        a.tile = tiles.neighbour(a.tile, e);
    }
    return crossings;
}

anchored locate(tessellation& tiles, const math::shift_matrix& f)
{
    anchored a{origin_tile, f};
    reanchor(tiles, a);
    return a;
}

}  // namespace tiling
