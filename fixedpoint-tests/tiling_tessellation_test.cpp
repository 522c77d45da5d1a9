// The combinatorial {7,3} tessellation: rings, adjacency, vertices, walks and their reversal.
#include <gtest/gtest.h>

#include <deque>
#include <random>
#include <set>
#include <unordered_map>

#include "tiling/explore.h"
#include "tiling/tessellation.h"

using namespace tiling;

namespace {

// Tiles at distance <= radius, in order of generation by the ring walk.
std::vector<tile_id> ball(tessellation& tiles, int radius)
{
    ring_sizes(tiles, radius);
    std::vector<tile_id> out;
    for (tile_id t = 0; t < static_cast<tile_id>(tiles.size()); ++t)
        if (tiles.distance(t) <= radius) out.push_back(t);
    return out;
}

}  // namespace

TEST(TilingTessellation, RingSizesFollowTheKnownSequence)
{
    // Heptagons at distance n in {7,3}: 1, 7, 21, 56, ... = 7 F(2n) (OEIS A054888's rings).
    const std::vector<std::int64_t> known = {1, 7, 21, 56, 147, 385, 1008, 2639, 6909, 18088, 47355};
    tessellation tiles;
    EXPECT_EQ(ring_sizes(tiles, 10), known);
    std::int64_t ball10 = 0;
    for (auto n : known) ball10 += n;
    EXPECT_EQ(static_cast<std::int64_t>(tiles.size()), ball10);  // nothing beyond the ball is made
    EXPECT_LE(tessellation::bytes_per_tile(), 72u);
}

TEST(TilingTessellation, StoredDistanceIsTheGraphDistance)
{
    // An independent breadth-first search over the generated graph.
    tessellation tiles;
    std::unordered_map<tile_id, int> dist{{origin_tile, 0}};
    std::deque<tile_id> queue{origin_tile};
    while (!queue.empty()) {
        tile_id t = queue.front();
        queue.pop_front();
        EXPECT_EQ(tiles.distance(t), dist[t]);
        if (dist[t] == 7) continue;
        for (int e = 0; e < sides; ++e) {
            tile_id u = tiles.neighbour(t, e);
            if (dist.emplace(u, dist[t] + 1).second) queue.push_back(u);
        }
    }
    EXPECT_EQ(dist.size(), 1u + 7 + 21 + 56 + 147 + 385 + 1008 + 2639);
}

TEST(TilingTessellation, EdgesAreSymmetricAndTilesDistinct)
{
    tessellation tiles;
    std::set<std::string> names;
    for (tile_id t : ball(tiles, 6)) {
        EXPECT_TRUE(names.insert(tiles.address(t)).second) << tiles.address(t);
        std::set<tile_id> around;
        for (int e = 0; e < sides; ++e) {
            tile_id u = tiles.neighbour(t, e);
            int j = tiles.back_edge(t, e);
            EXPECT_EQ(tiles.neighbour(u, j), t);
            EXPECT_EQ(tiles.back_edge(u, j), e);
            EXPECT_EQ(tiles.level(u, j), -tiles.level(t, e));
            EXPECT_LE(std::abs(tiles.distance(u) - tiles.distance(t)), 1);
            around.insert(u);
        }
        EXPECT_EQ(around.size(), 7u);
        EXPECT_EQ(around.count(t), 0u);
    }
}

TEST(TilingTessellation, EveryVertexClosesAfterThreeTilesWithLevelsSummingToTheHolonomy)
{
    tessellation tiles;
    int vertices = 0;
    for (tile_id x : ball(tiles, 7))
        for (int i = 0; i < sides; ++i) {
            // The loop X -> Y -> Z -> X around the vertex between edges i - 1 and i of X.
            tile_id y = tiles.neighbour(x, i);
            int j1 = edge_add(tiles.back_edge(x, i), 1);
            tile_id z = tiles.neighbour(y, j1);
            int k1 = edge_add(tiles.back_edge(y, j1), 1);
            ASSERT_EQ(tiles.neighbour(z, k1), x);
            ASSERT_EQ(tiles.back_edge(z, k1), edge_add(i, -1));
            ASSERT_EQ(tiles.neighbour(x, edge_add(i, -1)), z);
            EXPECT_EQ(tiles.level(x, i) + tiles.level(y, j1) + tiles.level(z, k1), -vertex_holonomy);
            ++vertices;
        }
    EXPECT_EQ(vertices, 4264 * 7);  // 7 vertex loops from each tile of the ball of radius 7
}

TEST(TilingTessellation, AddressesDoNotDependOnTheOrderOfGeneration)
{
    // Two worlds grown in different orders name the end of the same walk alike.
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> turn(1, 6);
    std::vector<int> ks(300);
    for (int& k : ks) k = turn(rng);
    tessellation a, b;
    ring_sizes(b, 5);
    walker wa, wb;
    for (int k : ks) {
        wa = step(a, wa, k);
        wb = step(b, wb, k);
    }
    EXPECT_EQ(a.address(wa.tile), b.address(wb.tile));
    EXPECT_NE(a.size(), b.size());
}

TEST(TilingTessellation, RandomWalkFollowedByItsReversalReturnsToTheOrigin)
{
    std::mt19937_64 rng(2024);
    std::uniform_int_distribution<int> turn(1, 6);
    tessellation tiles;
    std::vector<int> ks(100000);
    walker w;
    for (int& k : ks) {
        k = turn(rng);
        w = step(tiles, w, k);
    }
    EXPECT_GT(tiles.distance(w.tile), 1000);  // a real excursion, not a loop near home
    // Back: cross the entry edge, then undo each turn in reverse order.
    w = step(tiles, {w.tile, w.entry}, 0);
    for (std::size_t n = ks.size() - 1; n >= 1; --n) w = step(tiles, w, sides - ks[n]);
    EXPECT_EQ(w.tile, origin_tile);
    EXPECT_EQ(w.entry, 0);
}

TEST(TilingTessellation, StraightWalksOfTurnThreeNeverComeBack)
{
    // Alternating turns 3, 4 cross opposite-most edges: a tile straight line, distance grows.
    tessellation tiles;
    walker w;
    int last = 0;
    for (int n = 0; n < 2000; ++n) {
        w = step(tiles, w, n % 2 ? 3 : 4);
        EXPECT_GE(tiles.distance(w.tile), last);
        last = tiles.distance(w.tile);
    }
    EXPECT_GT(last, 1000);
}
