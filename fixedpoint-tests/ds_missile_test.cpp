// dS missiles: firing, the closed-form hit along worldlines, the star, the horizon.
#include <gtest/gtest.h>

#include <cmath>

#include "ds/collide.h"
#include "ds/game.h"
#include "ds/missiles.h"
#include "ds/world.h"
#include "math/ds.h"

using namespace ds;

namespace {

params quiet(std::int64_t rate = 120)
{
    params p;
    p.waves = false;
    p.invincibility = 0;
    p.tick_rate = rate;
    return p;
}

world empty_world(const params& p)
{
    world w = new_world(p, 3);
    w.objects.clear();
    w.pickup_cursor = 1e9;  // no pickups in the way
    return w;
}

// Distance from the event A L^s O to the centre's worldline L^t O in the centre's rest frame:
// the event is carried back along the centre's clock to the centre's slice x3 = 0 (the slice
// of the centre's time at which the event is simultaneous), where it is an angle on the sphere.
double rest_distance(const math::mat4& a, double s)
{
    math::vec4 y = a * math::vec4{{0, 0, std::cosh(s), std::sinh(s)}};
    math::vec4 back = math::ds_time(-std::atanh(y[3] / y[2])) * y;
    return std::atan2(std::hypot(back[0], back[1]), back[2]);
}

// The first s in [lo, hi] with rest_distance < reach, by scanning and bisection.
double scan_entry(const math::mat4& a, double lo, double hi, double reach)
{
    double step = (hi - lo) / 4000, s = lo;
    while (s < hi && !(rest_distance(a, s) < reach)) s += step;  // NaN: beyond the horizon
    double a0 = s - step, b0 = s;
    for (int i = 0; i < 200; ++i) {
        double mid = (a0 + b0) / 2;
        (rest_distance(a, mid) < reach ? b0 : a0) = mid;
    }
    return b0;
}

}  // namespace

TEST(DsMissile, TubeEntryMatchesAScanInsideAndOut)
{
    // A point boosted at rapidity r from distance d of the disc's centre, aimed past it by an
    // angle: both outcomes occur, and each entry agrees with the scan.
    int hits = 0, misses = 0;
    for (double d : {0.3, 0.6, 1.0})
        for (double r : {0.5, 2.0, 5.0})
            for (double aim : {0.0, 0.05, 0.2, 0.8}) {
                math::mat4 a = math::rotation(0, 2, d) * math::rotation(0, 1, aim) * math::boost(0, 3, -r);
                auto got = tube_entry(a, 0, 3, 0.1);
                double scanned = scan_entry(a, 0, 3, 0.1);
                if (scanned < 3) {
                    ++hits;
                    ASSERT_TRUE(got) << d << " " << r << " " << aim;
                    EXPECT_NEAR(*got, scanned, 1e-9) << d << " " << r << " " << aim;
                } else {
                    ++misses;
                    EXPECT_FALSE(got) << d << " " << r << " " << aim;
                }
            }
    EXPECT_GT(hits, 5);
    EXPECT_GT(misses, 5);
    // Already inside at s0: the entry is s0. The disc's antipode is not the disc.
    EXPECT_EQ(*tube_entry(math::rotation(0, 2, 0.05), 0.5, 1, 0.1), 0.5);
    EXPECT_FALSE(tube_entry(math::rotation(0, 2, 3.1), 0, 1, 0.1));
}

// A missile fired along the heading at a bullet at rest beyond it: the hit comes at the
// missile proper time of an independent scan, the same at every tick rate; the bullet is
// shot down and the missile is spent.
TEST(DsMissile, HitsABulletAtTheExactProperTimeAtAnyTickRate)
{
    params p0 = quiet();
    math::mat4 bullet = math::rotation(0, 2, p0.start_offset + 0.5);
    math::mat4 missile = math::rotation(0, 2, p0.start_offset) * thrust_boost(1, 0, p0.missile_rapidity);
    math::mat4 seen = math::isometry_inverse(math::ds_signature, bullet) * missile;
    double expected = scan_entry(seen, 0, 2, p0.bullet_radius);
    ASSERT_LT(expected, 2);
    for (std::int64_t rate : {30, 60, 120, 1000}) {
        params p = quiet(rate);
        world w = empty_world(p);
        object b;
        b.T = bullet;
        w.objects.push_back(b);
        double ammo = w.ammo;
        step(w, p, {0, 0, true});
        EXPECT_EQ(w.shots, 1);
        EXPECT_EQ(w.ammo, ammo - 1);
        while (w.hits == 0 && w.ship_time < 3) step(w, p, {0, 0, true});  // held: no second shot
        EXPECT_EQ(w.shots, 1) << rate;
        EXPECT_EQ(w.hits, 1) << rate;
        EXPECT_NEAR(w.last_hit_time, expected, 1e-9) << rate;
        EXPECT_TRUE(w.objects.empty()) << rate;  // bullet and missile gone
        EXPECT_EQ(w.crashes, 0);
    }
}

// Fired at the home star, the missile stops there and the star stays; fired into empty space
// it recedes beyond the ship's horizon and is dropped. Without ammo nothing is fired.
TEST(DsMissile, StarStopsItEmptySpaceLosesItNoAmmoNoShot)
{
    params p = quiet();
    world w = empty_world(p);
    w.heading = std::acos(-1.0);  // towards the star
    step(w, p, {0, 0, true});
    for (int i = 0; i < 600 && !w.objects.empty(); ++i) step(w, p, {});
    EXPECT_TRUE(w.objects.empty());
    EXPECT_EQ(w.hits, 0);
    EXPECT_GT(w.last_hit_time, 0);
    EXPECT_LT(w.last_hit_time, 0.2);  // the star is 0.2 away, the missile at 0.995c

    world v = empty_world(p);
    step(v, p, {0, 0, true});
    int ticks = 0;
    while (!v.objects.empty() && ticks < 20000) step(v, p, {}), ++ticks;
    EXPECT_TRUE(v.objects.empty());
    EXPECT_EQ(v.last_hit_time, -1);
    // Light from the ship reaches its horizon (distance pi/2 on the slice) only as the ship's
    // proper time goes to infinity, but the slice crossing passes beyond it in finite time.
    EXPECT_GT(ticks, 10);

    world e = empty_world(p);
    e.ammo = 0.5;
    step(e, p, {0, 0, true});
    EXPECT_EQ(e.shots, 0);
    EXPECT_TRUE(e.objects.empty());
}

// Pickups are not targets: the reference tests its dS missiles against the bullets and the
// main star only (the pickups are a kind of their own, touched by the ship alone). A missile
// fired through a pickup flies on and hits the bullet behind it at the same proper time as
// with nothing in between, and the pickup stays, still collectable.
TEST(DsMissile, PassesThroughPickupsAndHitsTheBulletBehind)
{
    params p = quiet();
    math::mat4 bullet = math::rotation(0, 2, p.start_offset + 0.5);
    math::mat4 missile = math::rotation(0, 2, p.start_offset) * thrust_boost(1, 0, p.missile_rapidity);
    double expected = scan_entry(math::isometry_inverse(math::ds_signature, bullet) * missile, 0, 2, p.bullet_radius);
    math::mat4 pickup = math::rotation(0, 2, p.start_offset + 0.25);
    // The pickup lies on the missile's way: its worldline enters the pickup's disc first.
    double through = scan_entry(math::isometry_inverse(math::ds_signature, pickup) * missile, 0, 2, p.pickup_radius);
    ASSERT_LT(through, expected);
    world w = empty_world(p);
    object b, k;
    b.T = bullet;
    k.T = pickup;
    k.kind = object_kind::pickup;
    k.what = resource::fuel;
    w.objects = {k, b};
    step(w, p, {0, 0, true});
    while (w.hits == 0 && w.ship_time < 3) step(w, p, {});
    EXPECT_EQ(w.hits, 1);
    EXPECT_NEAR(w.last_hit_time, expected, 1e-9);
    ASSERT_EQ(w.objects.size(), 1u);
    EXPECT_EQ(w.objects[0].kind, object_kind::pickup);
    EXPECT_EQ(w.objects[0].what, resource::fuel);
}
