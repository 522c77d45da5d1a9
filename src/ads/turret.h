// Turrets: they see the ship only through their past light cone, predict that it coasts from
// the state they see, and fire on the exact intercept.
//
// Sighting. The ship's recorded worldline (world::history: a state after each change, coasting
// in between) is searched (binary search: the records are in causal order) for the last state
// in the causal past of the turret's event E; the ship's geodesic from there crosses E's past light cone exactly once, in closed
// form (math::cone_crossing). That event and the ship's frame there are what the turret sees.
//
// Intercept. In E's frame a missile of rapidity v in direction alpha is at
// spin(alpha) (sinh v sin d, 0, cosh v sin d, cos d) after its proper time d, so an event y is
// reached exactly when y0^2 + y1^2 = tanh^2 v * y2^2 with y2 > 0 (and angle in (0, pi)).
// Along the predicted geodesic y(u) = a cos u + b sin u this is m + A cos(2u - phi) = 0: the
// first root gives the ship time u of the hit, alpha = atan2(y1, y0) and d = atan2(y2 / cosh v, y3).
#pragma once

#include <optional>

#include "ads/world.h"

namespace ads {

struct sighting {
    double pt;                 // the ship's proper time at the event seen
    math::shift_matrix frame;  // the ship's frame there (relative to the ship's current tile)
};

// The latest ship state on the past light cone of the event eye O (eye relative to the ship's
// current tile), from the recorded history; nothing if no record near enough is in its past.
std::optional<sighting> latest_seen(const world& w, const math::shift_matrix& eye);

struct intercept {
    double direction;     // in the shooter's frame, from +y1 towards +y2 (as spin_to)
    double missile_time;  // the missile's proper time at the hit
    double target_time;   // the target's proper time after `target` at the hit
};

// Updates the turret's `aim` to the direction it would fire in at its proper time c (drawing
// only: the aim is never read by the simulation).
void track(world& w, const world::near_body& turret, double c);

// A missile of the given rapidity from the event `from` O meeting the geodesic target M^u O.
std::optional<intercept> solve_intercept(const math::shift_matrix& from, const math::shift_matrix& target,
                                         double rapidity);

}  // namespace ads
