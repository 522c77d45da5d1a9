// Collisions of outlines: a rigid body moving by M^t is the tube its outline sweeps, and a
// point is inside it when its fibre lies in the outline's region of the base.
//
// The fibre of a point x of AdS (the M^t orbit through it) is the point of the base H^2
//     b(x) = (2 (x0 x3 - x1 x2), 2 (x1 x3 + x0 x2), |x|^2)  in R^{2,1}, <b, b> = -1,
// (the invariants of x0 + i x1 and x3 - i x2, which M^t turns by the same angle). A point y of
// S at distance r and angle a has b(y) = (sinh 2r cos a, sinh 2r sin a, cosh 2r): the Klein disk
// of S is the Poincare disk of the base. A geodesic line of the base with unit normal n bounds
// the half-plane <n, b> = sinh(signed distance) >= 0, a quadratic form in x; so a convex
// piece of an outline (its corners' fibres joined by base geodesics: in S they bow from the
// straight chords by at most 1e-5 at the bodies' sizes) is where a few quadratic forms are
// >= 0, and along any cos s P + sin s Q each is m + c cos 2s + d sin 2s (b is quadratic):
// entering a piece has a closed form (first_stretch, collide_wave.h), at any speed.
//
// Two bodies first touch (in the mover's time) when a corner of one enters the other's tube:
// every point of a body moves by M^t on a geodesic x(t) = A (cos t y + sin t J y), J = M^(pi/2),
// so a corner of the mover (parameter: the mover's time u, in which M^u keeps it in the mover's
// slice) is tested against the body's pieces, and a corner of the body (parameter: the body's
// time, windowed by where it crosses the mover's slices at both ends) against the mover's. The
// cross-sections of a tube by another body's slices are bounded by conic arcs, so two edges
// can also first touch between corners, by less than the edges' bow (see README.md).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "ads/shapes.h"
#include "math/ads.h"

namespace ads {

using base_point = std::array<double, 3>;  // a point or direction of R^{2,1} (signs +, +, -)

// The fibre of cos s P + sin s Q: b(s) = m + c cos 2s + d sin 2s.
struct fibre_path {
    base_point m, c, d;
};
fibre_path fibre_path_of(const math::vec4& p, const math::vec4& q);
base_point fibre_of(const math::vec4& x);

// An outline ready for the tests: its corners, and each convex piece as the inward unit
// normals of its edges in the base.
struct outline_tube {
    std::vector<math::vec4> corners;
    std::vector<std::vector<base_point>> pieces;
    double circumradius = 0;  // slice distance of the farthest corner from the centre
    double cosh_r = 1, sinh_r = 0;  // of the circumradius
};
outline_tube tube_of(const outline& o);

// The first s in [lo, hi] at which the point with fibre path `path` (in the body's frame), or
// a disk of slice radius `radius` about it (the pieces' edges pushed out by 2 radius in the
// base, a little generous at the corners), enters the body's tube; or nothing.
std::optional<double> first_entry(const outline_tube& body, const fibre_path& path, double radius, double lo,
                                  double hi);

// Whether the path ever comes within the disk of the body's corners grown by `radius` (a
// cheap test before anything costlier), and whether it is inside the body's tube at s.
bool may_enter(const outline_tube& body, const fibre_path& path, double radius);
bool inside_at(const outline_tube& body, const fibre_path& path, double s);

// The same for the geodesic G M^s O (g = body^-1 G, wrapped).
std::optional<double> first_entry(const outline_tube& body, const math::mat4& g, double radius, double lo, double hi);

// Rows 2 and 3 of body_inverse * mover (every column): what broad_start reads.
math::mat4 fibre_rows(const math::mat4& body_inverse, const math::mat4& mover);

// The broad phase of two bodies: the first u in [lo, hi] before which the mover (frame F at
// u = 0, moving by M^u, within slice distance r of its centre) cannot meet the tube of the body
// (frame A, within slice distance R), from the mover's centre path alone; k = rows 2, 3 of
// A^-1 F (wrapped, every column). A point y = cosh r' M^u O + sinh r' M^u e of the mover
// (r' <= r, e a unit vector of S at O: M^u keeps e in the span of e0, e1) has
//     |K M^u y| >= |K M^u O| - sinh r |K e| >= |K M^u O| - sinh r sigma,
// sigma the Frobenius norm of K on e0, e1; it is in the body's tube only if |K M^u y| <=
// cosh R. At any relative speed (sigma grows with it).
std::optional<double> broad_start(const math::mat4& k, double cosh_body_radius, double sinh_mover_radius, double lo,
                                  double hi);
// The bound itself: cosh R + sigma sinh r.
double broad_limit(const math::mat4& k, double cosh_body_radius, double sinh_mover_radius);

// The first contact of a mover (frame F at its time 0, outline `mover`) with a body (frame A
// at its time 0), for the mover's times u in [lo, hi]: the mover's time and the body's at the
// event (the touching corner's event), or nothing. F and A relative to the same tile.
struct outline_contact {
    double u, body_time;
};
std::optional<outline_contact> first_outline_contact(const math::shift_matrix& f, const outline_tube& mover,
                                                     const math::shift_matrix& a, const outline_tube& body,
                                                     double lo, double hi);

}  // namespace ads
