// How the views draw the ship: its hull (ship_hull, shapes.h: the outline the collisions use
// too), and its heading at any point of its recorded past.
#pragma once

#include <optional>

#include "ads/shapes.h"
#include "ads/world.h"

namespace ads {

// The ship's heading just after history record k: the thrust direction that made the record
// (each record after the first is made by a thrust), read from the boost between the record
// before, coasted to this one, and this one; 0 for the first record (the start). Empty when
// the two records are not both on tiles simulated around the ship.
std::optional<double> heading_at_record(const world& w, std::size_t k);

// The heading at proper time t after record k, coasting: it turns with the map (-t) unless the
// ship auto-rotates. Falls back to the present heading when the record's is not known.
double heading_after_record(const world& w, std::size_t k, double t);

}  // namespace ads
