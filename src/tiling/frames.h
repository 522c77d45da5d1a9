// Lifted tile frames: the edge transforms of the {7,3} tessellation in the AdS cover.
//
// Geometry. The wrapped AdS is SL(2,R), and the isometries that commute with M^t (rotations of S
// about O, and the translations slide(s) = L^s_14 L^-s_23 (paper indices), which take O to the
// point of S at distance s along +y1) act on the hyperbolic plane H^2 of which the map is the
// {7,3} tessellation. A point of S at distance r in direction u stands for the point of H^2 at
// distance 2r in direction u; a turn of S by phi stands for the turn of H^2 by phi, and slide(s)
// for the H^2 translation by 2s. Because these maps commute with M^t they move the tube that a
// heptagon sweeps along M^t onto the tube of another heptagon: they are the tile symmetries.
//
// Edge transform. A tile's own frame has its centre at O and its edge i in the direction
// theta_i = 2 pi i / 7 (counter-clockwise, from +y1 towards +y2). The neighbour across edge i,
// whose edge j is the shared one, has the frame
//     edge_transform(i, j) = turn(theta_i) slide(d / 2) turn(pi - theta_j)
// relative to this one (d = H^2 distance of adjacent centres): its centre is at slice distance
// d / 2 in direction theta_i, and its direction theta_j points back here. Each factor lifts to
// the cover along its own path with O kept in S, so the lift has shift 0.
//
// Holonomy. Around any vertex the three edge transforms compose to the identity of H^2, but in
// the cover to the pure time shift M^(H pi / 14), H = vertex_holonomy (tessellation.h): the dual
// triangle has area pi / 7 and the fibre twists by half the enclosed area, plus whole half turns
// from the three turns by pi. The frame of a neighbour is therefore
//     frame(nb) = frame(t) edge_transform(i, j) M^(level(t, i) pi / 14),
// with the integer levels of tessellation.h, and every closed walk composes to the identity.
#pragma once

#include <vector>

#include "math/ads.h"
#include "tiling/tessellation.h"

namespace tiling {

// H^2 distance between adjacent tile centres: twice the inradius, cosh(r) = cos(pi/3) / sin(pi/7).
double centre_distance();

// The counter-clockwise turn of S by phi about O (from +y1 towards +y2), the paper's R^-phi_12.
math::mat4 turn(double phi);
// The same for phi = m pi / 7, exact for multiples of pi.
math::mat4 turn_steps(int m);
// The tile symmetry taking O to the point of S at distance s along +y1.
math::mat4 slide(double s);

// The plain lifted edge transform (shift 0) for crossing edge i into a tile entered by edge j.
const math::shift_matrix& edge_transform(int i, int j);

// n holonomy units, n pi / 14, as an exact count of half turns plus a remainder.
math::shift level_shift(std::int32_t n);

// The frame of nb(t, e) relative to the frame of t: edge transform and level.
math::shift_matrix crossing(tessellation& tiles, tile_id t, int e);
// Its inverse, the frame of t relative to nb(t, e).
math::shift_matrix crossing_back(tessellation& tiles, tile_id t, int e);

// The frame of t relative to the origin tile, composed along its tree path (for tiles near the
// origin only: far frames have entries of size e^distance).
math::shift_matrix frame_from_origin(tessellation& tiles, tile_id t);

// The tiles within `radius` steps of `centre`, each with its frame relative to centre's frame,
// nearest first: what a view centred on `centre` draws. Frames are composed along a
// breadth-first tree; by the levels they agree with any other path.
struct placed_tile {
    tile_id tile;
    int steps;
    math::shift_matrix frame;
};
std::vector<placed_tile> tiles_around(tessellation& tiles, tile_id centre, int radius);

// The same tiles in the same order, each frame composed only when asked (and then the same
// matrix as tiles_around's): a frame costs a shift-matrix product per step of the tree, and a
// caller that looks at a few of the tiles (the generator, for the tiles holding rocks) saves
// the rest.
class tiles_nearby {
public:
    tiles_nearby(tessellation& tiles, tile_id centre, int radius);
    std::size_t size() const { return nodes_.size(); }
    tile_id tile(std::size_t i) const { return nodes_[i].tile; }
    int steps(std::size_t i) const { return nodes_[i].steps; }
    // The frame of tile(i) relative to centre's.
    const math::shift_matrix& frame(std::size_t i);

private:
    struct node {
        tile_id tile;
        int steps;
        std::int32_t parent;  // index of the node it was reached from (-1: the centre)
        int edge;             // the parent's edge towards it
        bool framed;
        math::shift_matrix frame;
    };
    tessellation& tiles_;
    std::vector<node> nodes_;
};

}  // namespace tiling
