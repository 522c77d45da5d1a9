// The present-slice view: the stereographic projection of the ship's slice, with every
// vertex of an object on its own geodesic (the paper's per-vertex method).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "math/linear.h"

namespace ds {

// Stereographic coordinates of a point x of the slice (x3 = 0) from the antipode of O:
// (x0, x1) / (1 + x2); the hemisphere around the ship is the unit disc.
struct flat {
    double x = 0, y = 0;
};
std::optional<flat> stereographic(const math::vec4& x);

// An object seen from the ship (A = ship^-1 L^{tb - ship.tb} T): each vertex (vx, vy) of its
// shape, in its own frame at the moment its centre crosses the slice, is the worldline
// A L^s R_13(vx) R_23(vy) L^t O crossed with the slice again. Nothing when a crossing fails or
// the image is back-facing (clockwise in stereographic coordinates).
bool project_shape(const math::mat4& a, std::span<const flat> shape, double scale, std::vector<flat>& out);

// A regular n-gon of radius r (counter-clockwise), and a star of `points` points.
std::vector<flat> disc_shape(double r, int n);
std::vector<flat> star_shape(double outer, double inner, int points);

}  // namespace ds
