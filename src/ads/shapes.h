// The bodies' outlines in their own frames, as points of S: one definition for the views,
// which draw them, and for the collisions (collide_shape.h), which split them into convex
// pieces.
#pragma once

#include <vector>

#include "math/linear.h"

namespace ads {

// A closed outline, counter-clockwise, and convex pieces whose union is the region it bounds
// (each piece counter-clockwise; pieces share only edges).
struct outline {
    std::vector<math::vec4> points;
    std::vector<std::vector<math::vec4>> pieces;
};

// The ship: the reference's 20-vertex hull (a dart with swept-back wings, nose at 0.07 and
// wing tips at 0.094 from the centre, given in Klein coordinates of S: the point (x, y) is
// (x, y, 0, 1) normalised), times the creature scale, nose along +y1. It is not star-shaped
// about its centre (the canards fold forward), so it is cut into 8 convex pieces by hand.
outline ship_outline(double scale);

// The hull turned to `heading` (from +y1 towards +y2): spin_to(heading) applied to its points.
std::vector<math::vec4> ship_hull(double scale, double heading);

// A rock: 12 points at the radius and 0.85 of it in turn; a turret: 18 points at the radius and
// 0.9 of it. Both are stars (the inner points lie inside the chord of their neighbours), cut
// into the triangles of a fan about the centre.
outline rock_outline(double radius);
outline turret_outline(double radius);
// A resource's pickup area: the regular 12-gon of the radius (a fan of triangles), round as
// the pickup rule is, whatever the resource looks like.
outline pickup_outline(double radius);

}  // namespace ads
