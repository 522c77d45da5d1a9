// Where worldlines meet the viewer's present slice and light cones, in the AdS universal cover.
//
// The viewer sits at O (angle 0). Its present slice is S lifted at angle 0. Its light cones are
// meant in the cover: the boundary of the set of events that can reach O by a causal curve
// (past) or be reached from O (future): {x3 = 1, angle in (-pi/2, 0]} and {x3 = 1, angle in
// [0, pi/2)}. Every event with angle >= pi/2 is in the future of O, every one <= -pi/2 in its past.
//
// Objects move along a M^t O, the ship along a R^t_34 O; both are the same events, since the
// lifts of R^t_34 and M^t take O to the same place (they differ by R^t_12, which fixes O). Only
// the frame at the event differs: compose(a, time_shift(t)) or compose(a, ship_clock(t)).
#pragma once

#include <optional>

#include "math/ads.h"

namespace math {

// A parameter on a worldline (proper time, or the affine parameter of a light ray) and the event.
struct crossing {
    shift t;
    shift_point event;
};

// The t at which a M^t O crosses the present slice, and the event there (canonical, angle 0).
// A timelike worldline's angle grows strictly, by exactly pi per pi of proper time, so the
// crossing always exists and is unique.
crossing present_crossing(const shift_matrix& a);
// Its t alone (the same bits), without the event: an application of a less.
shift present_crossing_time(const shift_matrix& a);

enum class cone { past, future };

// Where a M^t O crosses the past / future light cone of O. In the cover every complete timelike
// worldline crosses each exactly once; nothing is returned only for non-finite input.
std::optional<crossing> cone_crossing(const shift_matrix& a, cone which);

// The light ray a (O + t n), n = (1, 0, 1, 0), crosses the present slice at most once: a null
// geodesic spans an angle interval of length pi only.
std::optional<crossing> light_crossing(const shift_matrix& a);

enum class causal { past, future, elsewhere };

// Whether the event p can reach O by a future timelike curve (past), can be reached from O
// (future), or neither (elsewhere; this includes the light cone itself).
causal relation(const shift_point& p);
// The same for the event `to` seen from the event `from`.
causal relation(const shift_point& from, const shift_point& to);

// A frame at the event p: time shift, then the translation along S.
shift_matrix frame_at(const shift_point& p);

}  // namespace math
