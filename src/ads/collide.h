// Collisions between worldlines, solved in closed form (no sampling, no tunnelling).
//
// A rock is a rigid disk of radius R moving by M^t: at its proper time tau its body is
// A M^tau D, D the disk of radius R about O in S. A point x of AdS lies in the tube of
// these bodies exactly when x = A M^h y with y in D, and since M^h keeps x2^2 + x3^2 = y3^2
// (code indices) that is x2^2 + x3^2 <= cosh^2 R for x = A^-1 p. Along a geodesic
// p(s) = F M^s O this is the trigonometric quadratic
//     q(s) = x2(s)^2 + x3(s)^2 = m + a cos(2s - phi),  x(s) = cos s B e3 + sin s B e2,
// with B = A^-1 F, so the first proper time at which the point enters the body has a closed
// form, exact at any speed and for any length of step.
#pragma once

#include <optional>
#include <vector>

#include "math/ads.h"

namespace ads {

// The first s in [lo, hi] at which F M^s O lies in the tube of radius `radius` about the
// worldline A M^t O (B = A^-1 F, wrapped), or nothing.
std::optional<double> first_contact(const math::mat4& b, double radius, double lo, double hi);
// The same with the bound given as cosh_limit (x2^2 + x3^2 <= cosh_limit^2), for a tube that is
// not a disk's but lies within one.
std::optional<double> first_within(const math::mat4& b, double cosh_limit, double lo, double hi);

// The part of B = body_inverse * mover that first_contact reads (rows and columns 2, 3): the
// whole test of one pair then costs a few dozen operations.
math::mat4 contact_rows(const math::mat4& body_inverse, const math::mat4& mover);

// The proper time of the body A at the event F M^s O (the shift of A^-1 F M^s O), cover-exact.
double body_time(const math::shift_matrix& a_inverse_f, double s);

// q(s) = x2^2 + x3^2 of cos s P e3 + sin s P e2 for P = k b, written m + c cos 2s + d sin 2s:
// the squared fibre coordinates of the geodesic F M^s O seen from a frame K (b = F's part). It
// reads only rows 2, 3 of k and columns 2, 3 of b.
struct fibre_quadratic {
    double m = 0, c = 0, d = 0;
};
fibre_quadratic fibre_quadratic_of(const math::mat4& k, const math::mat4& b);

}  // namespace ads

namespace ads {

// Tiles as tubes. A tile is the tube that its heptagon sweeps along M^t: the events whose
// fibre (the H^2 point they stand for) is nearer to the tile's centre than to any of the seven
// neighbour centres. With Q_c(x) = |(C^-1 x)_{2,3}|^2 = cosh^2(d(x, c) / 2) (d the H^2 distance
// of the fibres; C a frame of c commuting with M^t) the condition for edge i is
//     D_i(x) = Q_{c_i}(x) - Q_O(x) = sinh(sigma) sqrt(2 cosh D - 2) / 2 >= 0,
// sigma the signed H^2 distance from the edge's line (D the distance of adjacent centres). A
// disk of slice radius r touches the tile when its centre has sigma >= -2r for every edge (the
// heptagon with its edges pushed out by 2r: exact along the edges, a little generous at the
// corners). Along F M^s O each D_i is m + a cos 2s + b sin 2s, so entering and leaving have
// closed forms, for any speed and any length of step.
struct tile_pass {
    double enter, leave;  // the stretch of s inside the tube (leave is capped at the query's end)
};

// The first stretch of s in [lo, hi] during which the disk of radius `radius` about F M^s O
// touches the tube of the tile centred at O (b = tile^-1 F, wrapped; only its columns 2 and 3
// are read), or nothing.
std::optional<tile_pass> first_pass(const math::mat4& b, double radius, double lo, double hi);

// The first s in [lo, hi] at which the tile time of F M^s O (a_inverse_f = tile^-1 F) reaches
// `when`, or nothing; the tile time grows strictly along a timelike worldline.
std::optional<double> when_tile_time(const math::shift_matrix& a_inverse_f, double when, double lo, double hi);

// The corners of a tile's heptagon in its own frame (points of S: the {7,3} circumradius R of
// the base, cosh R = cot(pi/7) cot(pi/3), is twice their slice distance), and that distance.
const std::vector<math::vec4>& tile_corners();
double tile_circumradius();

}  // namespace ads

#include <functional>

#include "tiling/tessellation.h"

namespace ads {

// One tile on the way of a geodesic's centre: the tile, its frame relative to the start tile's,
// and the stretch of s during which the centre is inside it.
struct path_tile {
    tiling::tile_id tile;
    math::shift_matrix frame;
    double enter, leave;
};

// Follows the centre of F M^s O (F relative to the tile `start`) for s in [lo, hi] through the
// tiles it crosses, in order, calling `visit` for each stretch until it returns true or the path
// ends. The tiles are found by crossing the exit edge (tiling::reanchor), so only the tiles on
// the way are made, whatever the speed; the stretches come from first_pass and join up. This is
// the reference's cell-by-cell trace of a worldline, exact in the cover.
void walk_path(tiling::tessellation& tiles, tiling::tile_id start, const math::shift_matrix& f, double lo, double hi,
               const std::function<bool(const path_tile&)>& visit);

}  // namespace ads
