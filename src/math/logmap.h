// The log and exp maps at the viewer's origin O: an event as the tangent vector of the geodesic
// from O that reaches it, scaled by the geodesic's proper time (timelike) or length (spacelike).
//
// Tangent vectors at O are written (x, y, t): x, y the spatial directions (code x0, x1) and t
// the local time axis (AdS code x2, dS code x3). For a timelike event the vector has
// Minkowski length t^2 - x^2 - y^2 = (proper time)^2, and t > 0 in the future of O; for a
// spacelike one x^2 + y^2 - t^2 = (distance)^2. These are the coordinates of the spacetime view.
#pragma once

#include <optional>

#include "math/ads.h"

namespace math {

struct tangent {
    double x = 0, y = 0, t = 0;
};

// AdS, in the universal cover. A timelike geodesic from O, exp(z u) = cos z O + sin z u
// (u unit, future), has angle growing from 0 by exactly pi per pi of z and passes the angles
// k pi at the refocusing points (-1)^k O; so an event of angle h in (k pi, (k+1) pi) with
// |x3| < 1 is reached at z = k pi + atan2(|sin z|, (-1)^k x3). Spacelike geodesics
// cosh z O + sinh z u stay at |angle| < pi/2, so a spacelike event (x3 > 1) of any other
// sheet, and every event with x3 <= -1, is reached by no geodesic: then nothing. The event at
// a refocusing point (-1)^k O itself gives the ship's own time axis (0, 0, k pi).
std::optional<tangent> ads_log(const shift_point& p);
// The event exp(v) in the cover, the angle followed continuously along the geodesic.
shift_point ads_exp(const tangent& v);

// dS (signature +,+,+,-, O = e2): timelike geodesics cosh z O + sinh z u (x2 = cosh z >= 1),
// spacelike ones cos z O + sin z u, which reach every event with |x2| < 1 at z = atan2(r, x2)
// in (0, pi). Events with x2 <= -1 (behind the antipode) are reached by no geodesic.
std::optional<tangent> ds_log(const vec4& p);
vec4 ds_exp(const tangent& v);

}  // namespace math
