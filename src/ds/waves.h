// Bullet waves as data: each pattern is a row of the table (name, weight, its parameter
// ranges and the construction it uses), scheduled ahead of the main star's time.
//
// A pattern emits objects (T, tb): T is the bullet's frame relative to the star at star time
// tb. Patterns whose bullets pass through the star use a T that fixes O, so the bullet is at
// the star exactly at star time tb.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "ds/world.h"

namespace ds {

struct range {
    double lo = 0, hi = 0;
};

// How a pattern places its bullets (the engine knows nothing more about patterns).
enum class construction : std::uint8_t {
    cross,        // `count` bullets from symmetric directions through the star at once
    static_field, // bullets at random points, at rest relative to the star
    chaotic_field,// bullets at random points with random directions and rapidities
    divergent,    // a spiral of null rotations: with the star in the far past
    convergent,   // a spiral of null rotations: with the star in the far future
    rack,         // rows of bullets on a great circle through the star, moving across it
    hyperboloid,  // a ring off the star, each bullet moving along the ring
    machine_gun,  // a stream of fast bullets through the star along one line
    death_spiral, // a stream through the star from a turning direction: a spiral arm
};

struct pattern {
    const char* name;
    construction how;
    double weight;         // relative chance of being picked
    range lead, tail;      // star time before and after the wave
    range rapidity;
    range step;            // star time between bullets (spirals, machine gun), spacing (rack)
    int count_lo, count_hi;// bullets (or rows for the rack)
    double radius;         // ring radius (hyperboloid)
    double offset;         // ring centre offset (hyperboloid)
    double turn = 0;       // angle between successive bullets (death spiral)
};

// The nine waves of the reference, with its numbers, and the death spiral.
std::span<const pattern> default_patterns();

// Appends one wave of `p` starting at star time `cursor`, returns the cursor after it.
double emit(const pattern& p, std::uint8_t index, double cursor, double scale, shell::rng& r,
            std::vector<object>& out);

// Adds waves, picked by weight from `table`, until the cursor passes `until`.
void schedule(std::span<const pattern> table, double until, double scale, shell::rng& r, double& cursor,
              std::vector<object>& out);

// Adds pickups (hull, ammo, fuel, oxygen, uniformly) until the cursor passes `until`, ever
// sparser: the gap is U[.5,1] (1 + cursor / 10) of star time. Each is U[.2,.5] from the star,
// moving sideways at rapidity U[0,3].
void schedule_pickups(double until, double scale, shell::rng& r, double& cursor, std::vector<object>& out);

// The null rotations of the spirals (the reference's limits, exact in binary).
math::mat4 divergent_rotation();
math::mat4 convergent_rotation();

}  // namespace ds
