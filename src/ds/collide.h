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

}  // namespace ds
