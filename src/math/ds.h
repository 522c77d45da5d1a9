// de Sitter spacetime: points, the main star's clock, and crossings with the viewer's slice.
//
// Conventions (code indices 0..3 are the paper's 1..4):
//  - signature (+,+,+,-), g(x,x) = +1, origin O = e2 = (0,0,1,0), slice S = {x3 = 0} (a sphere);
//  - time is L^t_34 = boost(2,3,t): O -> (0, 0, cosh t, sinh t); thrust is L_14 / L_24;
//    spatial moves are R_13 / R_23 (rotations of the sphere);
//  - an object is (T, t_b): the matrix L^{t_b} T relative to the main star at its time 0, that
//    is T relative to the star at its proper time t_b. Only differences of star times ever
//    reach a boost, so nothing grows like e^{t_b}.
#pragma once

#include <optional>

#include "math/linear.h"

namespace math {

inline constexpr vec4 ds_origin{{0, 0, 1, 0}};

struct ds_frame {
    mat4 T = mat4::identity();
    double tb = 0;
};

// L^t_34.
inline mat4 ds_time(double t) { return boost(2, 3, t); }

// The matrix L^{tb} T of R^4 (exponentially large for large tb; for tests and small tb).
mat4 ds_wrapped(const ds_frame& f);

// The object seen from the viewer: viewer^-1 object = V^-1 L^{tb_o - tb_v} T_o.
mat4 ds_relative(const ds_frame& viewer, const ds_frame& object);

// Moves star time out of T: the same object with T O in the star's slice S, if T O is inside
// the star's static patch (x2 > |x3|), else nothing.
std::optional<ds_frame> ds_rebase(const ds_frame& f);

// A point of a worldline A L^t O: the proper time t and the event of R^4.
struct ds_crossing {
    double t;
    vec4 event;
};

// Where A L^t O crosses S (x3 = 0): tanh t = -A[3][2] / A[3][3]. A timelike worldline always
// does (x3 is a time function), so nothing is returned only when |tanh t| rounds to >= 1.
std::optional<ds_crossing> ds_slice_crossing(const mat4& a);

enum class ds_cone { past, future };

// Where A L^t O crosses the past / future light cone of O: g(x, O) = x2 = 1 with x3 < 0 (past)
// or x3 > 0 (future). Beyond the horizon there is none.
std::optional<ds_crossing> ds_cone_crossing(const mat4& a, ds_cone which);

// The light ray A (t, 0, 1, t) crosses S where its x3 = 0, if it does.
std::optional<ds_crossing> ds_light_crossing(const mat4& a);

// Re-orthonormalise a dS isometry (position column O first).
void ds_renormalise(mat4& a);

}  // namespace math
