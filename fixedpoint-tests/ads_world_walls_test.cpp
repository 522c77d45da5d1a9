// The turrets' missiles against walls: stopped by solid and destructible walls (destroying
// these) and by Great Walls, never by gates or open tiles.
#include <gtest/gtest.h>

#include <cmath>

#include "ads/world.h"
#include "ads_support.h"

namespace {

struct outcome {
    bool stopped = false;     // a wall_hit event for the missile
    double life_end = 0;      // the missile's end (pi when it flew its whole life)
    double destroyed_at = 0;  // the wall tile's destruction time
    bool ship_hit = false;
};

// A turret missile leaving the origin tile towards edge 0 at the missile rapidity, with the
// tile across edge 0 given the wall `kind` (no other walls); the ship at rest at the centre,
// behind the missile.
outcome fly(ads::wall kind)
{
    ads::world w;
    ads_test::start(w, {{"ads.invincibility", "0"}}, 1);  // no other walls
    tiling::tile_id target = w.tiles.neighbour(tiling::origin_tile, 0);
    ads::tile_state& t = w.tile_info[target];
    t.generated = true;
    t.kind = kind;
    ads::refresh_near(w);
    ads::object m;
    m.what = ads::kind::turret_missile;
    m.where = {tiling::origin_tile, math::lift(math::left_translation(ads_test::slice_point(0.2, 0))) *
                                        math::lift(ads::spin_to(0) * math::boost(0, 2, w.r.missile_rapidity))};
    m.life_start = 0;
    m.life_end = std::acos(-1.0);
    std::int32_t index = ads::add_object(w, m);
    w.flying.push_back(index);
    input::tick_command none;
    for (int i = 0; i < 600 && !w.game_over; ++i) ads::step(w, none);
    outcome o;
    for (const ads::event& e : w.events) {
        o.stopped = o.stopped || (e.what == ads::event::type::wall_hit && e.a == index);
        o.ship_hit = o.ship_hit || e.what == ads::event::type::ship_hit;
    }
    o.life_end = w.objects[index].life_end;
    o.destroyed_at = ads::tile_at(w, target).destroyed_at;
    return o;
}

TEST(AdsWorldWalls, TurretMissilesStopAtWalls)
{
    const double pi = std::acos(-1.0);
    outcome open = fly(ads::wall::none), gate = fly(ads::wall::gate);
    // Unstopped, the missile's geodesic comes back to the ship (all geodesics refocus at pi).
    EXPECT_FALSE(open.stopped);
    EXPECT_TRUE(open.ship_hit);
    EXPECT_GT(open.life_end, pi - 0.1);
    EXPECT_FALSE(gate.stopped);
    EXPECT_TRUE(gate.ship_hit);
    for (ads::wall k : {ads::wall::solid, ads::wall::great_wall, ads::wall::destructible}) {
        outcome o = fly(k);
        EXPECT_TRUE(o.stopped) << static_cast<int>(k);
        EXPECT_GT(o.life_end, 0);
        EXPECT_LT(o.life_end, 1.0) << static_cast<int>(k);  // the wall is less than a tile away
        EXPECT_FALSE(o.ship_hit);
        if (k == ads::wall::destructible) EXPECT_LT(o.destroyed_at, ads::forever);
        else EXPECT_EQ(o.destroyed_at, ads::forever);
    }
}

}  // namespace
