// How the views draw the ship: its hull, and its heading at any point of its recorded past.
#pragma once

#include <optional>
#include <vector>

#include "ads/world.h"

namespace ads {

// The ship's hull in its own frame, turned to `heading` (from +y1 towards +y2): the reference's
// 20-vertex outline (a dart with swept-back wings, nose at 0.07, wing tips at 0.094 from the
// centre), scaled by game.creature_scale, as points of S (the outline is given in Klein
// coordinates of S: the point (x, y) is (x, y, 0, 1) normalised).
std::vector<math::vec4> ship_hull(double scale, double heading);

// The ship's heading just after history record k: the thrust direction that made the record
// (each record after the first is made by a thrust), read from the boost between the record
// before, coasted to this one, and this one; 0 for the first record (the start). Empty when
// the two records are not both on tiles simulated around the ship.
std::optional<double> heading_at_record(const world& w, std::size_t k);

// The heading at proper time t after record k, coasting: it turns with the map (-t) unless the
// ship auto-rotates. Falls back to the present heading when the record's is not known.
double heading_after_record(const world& w, std::size_t k, double t);

}  // namespace ads
