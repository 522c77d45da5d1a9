// The AdS tile state: gate clocks and walls in each tile's own time.
#include <gtest/gtest.h>

#include <cmath>

#include "ads/world.h"

namespace {

// The reference's gate: closed when floor(t) mod 4 == 0, by the tile's clock.
TEST(AdsTiles, GateClosedExactlyWhenItsClockSays)
{
    ads::gate_clock g;
    for (int i = -4000; i <= 4000; ++i) {
        double t = i * 0.0137;
        long f = static_cast<long>(std::floor(t));
        bool reference = ((f % 4) + 4) % 4 == 0;
        EXPECT_EQ(g.closed_at(t), reference) << t;
    }
    EXPECT_TRUE(g.closed_at(0));
    EXPECT_TRUE(g.closed_at(std::nextafter(1.0, 0.0)));
    EXPECT_FALSE(g.closed_at(1));
    EXPECT_FALSE(g.closed_at(std::nextafter(4.0, 0.0)));
    EXPECT_TRUE(g.closed_at(4));
    EXPECT_TRUE(g.closed_at(-4));
    EXPECT_FALSE(g.closed_at(-0.5));
}

TEST(AdsTiles, GateBoundariesAreTheNextClosingAndOpening)
{
    ads::gate_clock g{4, 1, 0.25};
    EXPECT_DOUBLE_EQ(g.next_closed(1.3), 4.25);
    EXPECT_DOUBLE_EQ(g.next_closed(0.5), 0.5);  // closed now
    EXPECT_DOUBLE_EQ(g.next_open(0.5), 1.25);
    EXPECT_DOUBLE_EQ(g.next_closed(-2.0), 0.25);
    EXPECT_DOUBLE_EQ(g.next_open(-3.5), -2.75);
    for (double t = -10; t < 10; t += 0.173) {
        double c = g.next_closed(t);
        EXPECT_GE(c, t);
        EXPECT_TRUE(g.closed_at(c)) << t;
        if (c > t) {
            EXPECT_FALSE(g.closed_at(c - 1e-9)) << t;
        }
    }
}

TEST(AdsTiles, WallsStandInTileTime)
{
    ads::tile_state s;
    s.generated = true;
    EXPECT_FALSE(ads::wall_present(s, 0));
    s.kind = ads::wall::solid;
    EXPECT_TRUE(ads::wall_present(s, -1e6));
    s.kind = ads::wall::destructible;
    s.destroyed_at = 2.5;
    EXPECT_TRUE(ads::wall_present(s, 2.4));
    EXPECT_FALSE(ads::wall_present(s, 2.5));
    s.kind = ads::wall::gate;
    EXPECT_TRUE(ads::wall_present(s, 8.5));
    EXPECT_FALSE(ads::wall_present(s, 9.5));
    EXPECT_FALSE(ads::stops_missiles(ads::wall::gate));
    EXPECT_TRUE(ads::stops_missiles(ads::wall::great_wall));
}

}  // namespace
