// Forgetting far tiles (world_forget.cpp) bounds the tessellation and never changes the game.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ads/game.h"
#include "ads/generate.h"
#include "ads_support.h"

namespace {

using input::action;

// A player who runs away and turns: a burst of thrust every 2.5 s through four directions, a
// shot every other burst (the shell benchmark's player, at the default pace).
input::tick_command runaway(int t)
{
    static constexpr action directions[] = {action::thrust_up, action::thrust_left, action::thrust_down,
                                            action::thrust_right};
    input::tick_command c;
    int n = t / 300;
    if (t % 300 < 40) {
        c.buttons |= input::bit(directions[n % 4]);
        if (n % 2 == 0) c.buttons |= input::bit(action::fire);
    }
    return c;
}

struct run {
    std::vector<std::uint64_t> hashes;
    std::size_t most_tiles = 0;   // the largest tessellation seen
    std::int64_t forgotten = 0;   // tiles forgotten
    int restored = 0;             // ticks at which forgotten tiles were given back
    std::int64_t events = 0, filled = 0;
};

run play(std::int64_t forget_above, int keep_radius, int ticks)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"ads.max_fuel", "100tau"}, {"ads.max_oxygen", "100tau"}, {"ads.max_hp", "100"},
                                     {"ads.max_ammo", "1000"}, {"ads.invincibility", "tau"}}),
            1);
    g.state().r.forget_above = forget_above;
    g.state().r.keep_radius = keep_radius;
    run r;
    for (int t = 0; t < ticks; ++t) {
        std::size_t parked = g.state().parked.size();
        g.step(runaway(t));
        r.hashes.push_back(g.state_hash());
        r.most_tiles = std::max(r.most_tiles, g.state().tiles.size());
        r.restored += g.state().parked.size() < parked;
    }
    r.forgotten = g.state().forgotten;
    r.events = static_cast<std::int64_t>(g.state().events.size());
    r.filled = g.state().tiles_filled;
    return r;
}

// The same game with tiles forgotten often (at 3000 tiles, keeping only the simulated 4 steps)
// and never: the same state hash at every tick, with tiles forgotten and given back on the way.
TEST(AdsForget, ForgettingNeverChangesTheGame)
{
    constexpr int ticks = 6000;  // 50 s at the default pace: the ship runs far away and back
    run kept = play(1 << 30, 6, ticks);
    run small = play(3000, ads::near_radius, ticks);
    EXPECT_EQ(kept.forgotten, 0);
    EXPECT_GT(small.forgotten, 10 * 3000);
    EXPECT_GT(small.restored, 0) << "no forgotten tile was reached again";
    EXPECT_GT(kept.events, 10);
    EXPECT_EQ(kept.events, small.events);
    EXPECT_EQ(kept.filled, small.filled);
    ASSERT_EQ(kept.hashes.size(), small.hashes.size());
    int first_difference = -1;
    for (std::size_t i = 0; i < kept.hashes.size() && first_difference < 0; ++i)
        if (kept.hashes[i] != small.hashes[i]) first_difference = static_cast<int>(i);
    EXPECT_EQ(first_difference, -1);
    // The working set stays bounded while the full tessellation grows with the distance flown.
    EXPECT_GT(kept.most_tiles, 10 * small.most_tiles / 2);
    EXPECT_LT(small.most_tiles, 3000u + 20000u);
}

// A forgotten tile that is made again is the same tile: its key, address, land and wall, and a
// destructible wall destroyed before it was forgotten stays destroyed from the same tile time.
TEST(AdsForget, ATileMadeAgainIsTheSameTile)
{
    ads::world w;
    ads_test::start(w, {}, 1, false);
    tiling::tile_id far = tiling::origin_tile;
    for (int e : {1, 3, 3, 4, 3, 3}) far = w.tiles.neighbour(far, e);
    std::uint64_t key = w.tiles.key(far);
    std::string address = w.tiles.address(far);
    ads::generate_tile(w, far);
    ads::tile_state& s = w.tile_info[far];
    s.kind = ads::wall::destructible;
    s.destroyed_at = 1.25;
    ads::object rock;
    rock.where = {far, math::time_shift(0.5)};
    std::int32_t index = ads::add_object(w, rock);
    std::uint64_t digest = w.made_digest;
    std::vector<std::int32_t> homed = w.at_tile[far];

    w.r.forget_above = 0;
    w.r.keep_radius = ads::near_radius;
    ads::forget_far_tiles(w);
    EXPECT_FALSE(w.tiles.alive(far) && w.tiles.key(far) == key);
    EXPECT_EQ(w.objects[index].where.tile, -1);
    ASSERT_EQ(w.parked.count(key), 1u);

    tiling::tile_id again = tiling::origin_tile;
    for (int e : {1, 3, 3, 4, 3, 3}) again = w.tiles.neighbour(again, e);
    EXPECT_EQ(w.tiles.key(again), key);
    EXPECT_EQ(w.tiles.address(again), address);
    ads::restore_tile(w, again);
    EXPECT_EQ(w.parked.count(key), 0u);
    const ads::tile_state& back = ads::tile_at(w, again);
    EXPECT_TRUE(back.generated);
    EXPECT_EQ(back.kind, ads::wall::destructible);
    EXPECT_EQ(back.destroyed_at, 1.25);
    EXPECT_TRUE(ads::wall_stands(w, again, 1.0));
    EXPECT_FALSE(ads::wall_stands(w, again, 1.5));
    EXPECT_EQ(w.objects[index].where.tile, again);
    EXPECT_EQ(w.at_tile[again], homed);
    EXPECT_EQ(homed.back(), index);
    EXPECT_EQ(w.made_digest, digest);
}

}  // namespace
