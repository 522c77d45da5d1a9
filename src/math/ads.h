// The universal cover of anti-de Sitter spacetime: shift points and shift matrices.
//
// Conventions (code indices 0..3 are the paper's 1..4):
//  - signature (+,+,-,-), g(x,x) = -1, origin O = e3 = (0,0,0,1);
//  - present slice S = {x2 = 0, x3 > 0}, a copy of H^2; time angle theta(x) = atan2(x2, x3),
//    defined everywhere because x2^2 + x3^2 = 1 + x0^2 + x1^2 >= 1; the future is increasing
//    theta, and the cover is "the same points with theta unwrapped to the real line";
//  - M^t = R^t_34 R^t_12 (paper) = rotation(2,3,t) * rotation(0,1,t): every point moves along a
//    timelike geodesic and its angle grows by exactly t; M^pi = -Id is central;
//  - the ship's clock R^t_34 = rotation(2,3,t); thrust at O is the boost L_13 / L_23 (paper) =
//    boost(0,2,a) / boost(1,2,a); L_14 / L_24 = boost(0,3,a) / boost(1,3,a) move O along S;
//  - a shift_point (y, h), y in S, is the event M^h j(y): the point with angle h unwrapped;
//  - a shift_matrix (T, h) is the cover isometry M^h j(T), where j(T) is the lift of T that
//    takes O (angle 0) to T O with its principal angle in (-pi, pi]; canonical when T O is in S;
//  - a shift is kept as half_turns * pi + rest with |rest| <= pi/2, so whole multiples of pi
//    (the central M^pi) are exact integers and a shift of any size keeps full precision.
#pragma once

#include <cstdint>

#include "math/linear.h"

namespace math {

// A real time angle h = half_turns * pi + rest, |rest| <= pi/2 (normalised).
struct shift {
    std::int64_t half_turns = 0;
    double rest = 0;

    // Splits h exactly enough: rest = h - k pi with pi in two parts (Cody-Waite).
    static shift of(double h);
    double value() const;
};

shift operator+(const shift& a, const shift& b);
shift operator-(const shift& a);
shift operator-(const shift& a, const shift& b);

inline constexpr vec4 ads_origin{{0, 0, 0, 1}};

// The event M^h j(y); canonical: y[2] == 0 and y[3] > 0.
struct shift_point {
    vec4 y = ads_origin;
    shift h;
};

// The cover isometry M^h j(T); canonical: T O in S (T[2][3] == 0, T[3][3] > 0).
struct shift_matrix {
    mat4 T = mat4::identity();
    shift h;
};

// M^r as a matrix of R^4, for any r (uses (-1)^k for the half turns).
mat4 time_rotation(const shift& r);
mat4 time_rotation(double r);

// The event (x, h) read as M^h j(x) for any point x of AdS, in canonical form.
shift_point canonical(const vec4& x, const shift& h = {});
// The isometry (T, h) read as M^h j(T) for any isometry T, in canonical form.
shift_matrix canonical(const mat4& t, const shift& h = {});
// j(T): the lift of a wrapped isometry with T O at its principal angle.
inline shift_matrix lift(const mat4& t) { return canonical(t); }

// The point or matrix of R^4 that the cover element projects to (M^h y, M^h T).
vec4 wrapped(const shift_point& p);
mat4 wrapped(const shift_matrix& a);

// a o b, exact in the shift: never off by a multiple of 2 pi, for shifts of any size.
shift_matrix compose(const shift_matrix& a, const shift_matrix& b);
// a applied to the event p.
shift_point apply(const shift_matrix& a, const shift_point& p);
// a^-1, with compose(inverse(a), a) = (Id, 0).
shift_matrix inverse(const shift_matrix& a);

inline shift_matrix operator*(const shift_matrix& a, const shift_matrix& b) { return compose(a, b); }
inline shift_point operator*(const shift_matrix& a, const shift_point& p) { return apply(a, p); }

// M^t lifted along its own path: (Id, t).
shift_matrix time_shift(const shift& t);
inline shift_matrix time_shift(double t) { return time_shift(shift::of(t)); }
// The ship's clock R^t_34 lifted along its path: (R^{-t}_12, t), since R^t_34 = M^t R^{-t}_12.
shift_matrix ship_clock(const shift& t);
inline shift_matrix ship_clock(double t) { return ship_clock(shift::of(t)); }

// The translation along S taking O to y in S (a boost in the x0, x1, x3 space, x2 fixed).
// It fixes e2 but does NOT commute with M^t.
mat4 slice_translation(const vec4& y);

// Left multiplication by the unit split quaternion q (AdS as SL(2,R)): takes O to q and
// commutes with M^t for every t, so frames built from it (tiles, rigid objects) may have
// shifts moved across them freely. With spin(a) = R^a_12 (which also commutes with M^t) these
// are the lifts of the isometries of the H^2 that the map tiles.
mat4 left_translation(const vec4& q);

// The event at proper time t on the worldline a M^t O.
shift_point worldline_event(const shift_matrix& a, const shift& t);

// Re-orthonormalise T (position column first) and restore the canonical form.
void renormalise(shift_matrix& a);

// Largest of |g(T O, T O) + 1| and the isometry error of T: drift after long products.
double drift(const shift_matrix& a);

}  // namespace math
