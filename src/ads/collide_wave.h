// Trigonometric quadratics m + c cos 2s + d sin 2s: what every membership test of a tube
// (a disk's, a tile edge's, a body outline edge's) becomes along cos s P + sin s Q, and the
// first stretch of s during which several of them are all at or above a floor (collide.h).
#pragma once

#include <cmath>
#include <optional>
#include <span>

#include "ads/collide.h"

namespace ads {

struct wave {
    double m = 0, c = 0, d = 0;
    double at(double s) const { return m + c * std::cos(2 * s) + d * std::sin(2 * s); }
    double slope(double s) const { return 2 * (d * std::cos(2 * s) - c * std::sin(2 * s)); }
    wave operator-(const wave& o) const { return {m - o.m, c - o.c, d - o.d}; }
};

// The first stretch of s in [lo, hi] during which every wave is at or above `floor` (leave is
// capped at hi), or nothing. Values within 1e-12 of the floor count as on it; a query that
// starts where a stretch ended, on the boundary and going out, does not find it again.
std::optional<tile_pass> first_stretch(std::span<const wave> waves, double floor, double lo, double hi);

}  // namespace ads
