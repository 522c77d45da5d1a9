// What an observer sees of dS objects: the stereographic projection of a slice of spacetime
// (its present slice, or its past or future light cone carried to the sphere), with every
// vertex of an object on its own geodesic (the paper's per-vertex method).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "math/ds.h"

namespace ds {

// Which events the observer (at O, in its own coordinates) is shown: its present slice
// x3 = 0; the past light cone x2 = 1, x3 < 0 (what it sees); the future light cone.
enum class slice : std::uint8_t { present, past, future };
inline constexpr int slice_count = 3;
const char* slice_name(slice s);

// Stereographic coordinates of a point x of the unit sphere x3 = 0 from the antipode of O:
// (x0, x1) / (1 + x2); the hemisphere around the observer is the unit disc.
struct flat {
    double x = 0, y = 0;
};
std::optional<flat> stereographic(const math::vec4& x);

// A worldline x(t) = cosh t p + sinh t q (for A L^t O: p = A e2, q = A e3), and where it meets
// the observer's slice: the parameter t and the point on the unit sphere x3 = 0 (light-cone
// events are carried there by normalising (x0, x1, x2), as the reference does).
struct worldline {
    math::vec4 p, q;
};
worldline worldline_of(const math::mat4& a);
std::optional<math::ds_crossing> meet(const worldline& w, slice s);

// An outline in an object's own frame (vertex (vx, vy) at R_13(vx) R_23(vy) O), with each
// vertex's point R_13 R_23 e2 computed once for its scale.
struct shape {
    std::vector<flat> outline;
    std::vector<math::vec4> points;
    double radius = 0;  // the largest vertex distance from the centre (slice units)
};
shape make_shape(std::span<const flat> outline, double scale);

// An object seen from the observer (A = observer^-1 L^{tb - observer.tb} T): each vertex, in the
// object's frame at the moment its centre meets the slice, is the worldline
// A L^s R_13(vx) R_23(vy) L^t O met with the slice again. `step` > 1 uses every step-th vertex
// (small images). Nothing when a crossing fails or the image is back-facing (clockwise).
bool project_shape(const math::mat4& a, const shape& s, slice which, std::vector<flat>& out, int step = 1);

// A regular n-gon of radius r (counter-clockwise), and a star of `points` points.
std::vector<flat> disc_shape(double r, int n);
std::vector<flat> star_shape(double outer, double inner, int points);

}  // namespace ds
