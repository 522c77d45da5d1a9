// The ship's missiles: fired along the heading, flown on their own worldlines, and stopped by
// the first bullet (or the main star) their worldline enters.
#pragma once

#include "ds/world.h"

namespace ds {

// On a press of fire with a missile in stock: a missile leaves the ship's present event along
// its heading with rapidity ds.missile_rapidity.
void fire(world& w, const params& p, const controls& c);

// Flies every missile to where its worldline crosses the ship's (new) present slice and checks
// that stretch of worldline against every live bullet and the main star, in closed form
// (tube_entry). The earliest body entered stops the missile there; a bullet entered is shot
// down. A missile whose worldline no longer crosses the ship's slice within its horizon is
// dropped: it can never be seen again.
void fly_missiles(world& w, const params& p);

}  // namespace ds
