// Collisions between worldlines: the ship against the bullets and the main star, found in the
// simulation over each tick, with the proper time of first contact (not from drawn frames).
#pragma once

#include <optional>

#include "math/linear.h"

namespace ds {

// cos of the distance, on the ship's present slice at ship proper time s, between the ship
// (at O) and the worldline A L^t O (A seen from the ship at s = 0); nothing when the
// worldline does not cross that slice.
std::optional<double> closeness(const math::mat4& a, double s);

// The ship proper time in [0, dt] at which the worldline comes within `reach` of the ship, if
// it is outside at 0 and inside at some sampled time of the tick; refined by bisection.
std::optional<double> contact(const math::mat4& a, double dt, double reach);

// A point moving on A L^s O, seen in the rest frame of a disc of radius R on L^t O (A is the
// point's frame in the disc's coordinates). In those coordinates the disc's body is the tube
// y0^2 + y1^2 <= sin^2 R, y2 > 0 (a point at distance r from the centre's worldline is
// (sin r cos p, sin r sin p, cos r cosh t, cos r sinh t)). Along the worldline
// y0^2 + y1^2 - sin^2 R = alpha cosh 2s + beta sinh 2s + gamma with alpha >= |beta|, a convex
// function of 2s, so the proper times inside form one interval, found in closed form
// (exact over any step: nothing tunnels through). Returns the first s in [s0, s1] inside.
std::optional<double> tube_entry(const math::mat4& a, double s0, double s1, double radius);

}  // namespace ds
