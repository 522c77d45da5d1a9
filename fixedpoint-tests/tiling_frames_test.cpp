// Lifted tile frames: the vertex holonomy, closed walks composing to the identity in the cover,
// and frames that do not depend on the path taken to a tile.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>
#include <random>

#include "math_oracle.h"
#include "tiling/explore.h"
#include "tiling/frames.h"

using namespace tiling;

namespace {

constexpr double pi = 3.141592653589793116;

double gap_to_identity(const math::mat4& t)
{
    double g = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) g = std::fmax(g, std::fabs(t[i][j] - (i == j ? 1 : 0)));
    return g;
}

}  // namespace

TEST(TilingFrames, VertexHolonomyIsOneUnitByTheStepByStepOracle)
{
    // (slide(d/2) turn(9 pi / 7))^3 is the product around a vertex (frames.h); slide(s) is
    // L14:s L23:-s and a counter-clockwise turn by phi is R12:-phi. Followed in small steps
    // with the angle unwrapped as it goes, O ends at angle pi / 14 with y back at O.
    double s = centre_distance() / 2;
    std::vector<math::factor> fs;
    for (int n = 0; n < 3; ++n) {
        fs.push_back({math::factor_kind::l14, s});
        fs.push_back({math::factor_kind::l23, -s});
        fs.push_back({math::factor_kind::r12, -9 * pi / 7});
    }
    oracle::event e = oracle::image(fs);
    EXPECT_NEAR(e.angle, vertex_holonomy * pi / 14, 1e-9);
    EXPECT_NEAR(e.x[0], 0, 1e-9);
    EXPECT_NEAR(e.x[1], 0, 1e-9);
    // And the fast cover composition agrees.
    math::shift_matrix p = math::canonical(slide(s)) * math::canonical(turn_steps(9));
    p = p * p * p;
    EXPECT_NEAR(p.h.value(), vertex_holonomy * pi / 14, 1e-12);
    EXPECT_LT(gap_to_identity(p.T), 1e-12);
}

TEST(TilingFrames, EdgeTransformsPutTheNeighbourCentreAtHalfTheDistance)
{
    // cosh(inradius) = cos(pi/3) / sin(pi/7): d = 1.0905..., slice distance d / 2.
    EXPECT_NEAR(centre_distance(), 1.0905496635070, 1e-12);
    for (int i = 0; i < sides; ++i) {
        const math::shift_matrix& e = edge_transform(i, 3);
        math::vec4 c = e.T.column(3);
        EXPECT_NEAR(std::acosh(c[3]), centre_distance() / 2, 1e-12);
        EXPECT_NEAR(std::atan2(c[1], c[0]), std::remainder(2 * pi * i / 7, 2 * pi), 1e-12);
        EXPECT_EQ(e.h.half_turns, 0);
        EXPECT_EQ(e.h.rest, 0);
    }
    // Edge 0 of the origin tile is in the direction +y1, where L14 moves O.
    EXPECT_GT(edge_transform(0, 0).T[0][3], 0);
    EXPECT_EQ(edge_transform(0, 0).T[1][3], 0);
}

TEST(TilingFrames, EveryVertexLoopComposesToTheIdentityWithShiftZero)
{
    tessellation tiles;
    ring_sizes(tiles, 5);
    tile_id generated = static_cast<tile_id>(tiles.size());
    for (tile_id x = 0; x < generated; ++x)
        for (int i = 0; i < sides; ++i) {
            tile_id y = tiles.neighbour(x, i);
            int j1 = edge_add(tiles.back_edge(x, i), 1);
            tile_id z = tiles.neighbour(y, j1);
            int k1 = edge_add(tiles.back_edge(y, j1), 1);
            math::shift_matrix loop = crossing(tiles, x, i) * crossing(tiles, y, j1) * crossing(tiles, z, k1);
            ASSERT_LT(gap_to_identity(loop.T), 1e-12);
            ASSERT_EQ(loop.h.half_turns, 0);
            ASSERT_LT(std::fabs(loop.h.rest), 1e-14);
            // Without the levels the same loop is the pure time shift M^(pi/14).
            math::shift_matrix plain = edge_transform(i, tiles.back_edge(x, i)) *
                                       edge_transform(j1, tiles.back_edge(y, j1)) *
                                       edge_transform(k1, tiles.back_edge(z, k1));
            ASSERT_NEAR(plain.h.value(), pi / 14, 1e-12);
        }
}

TEST(TilingFrames, WalkAroundATileClosesOnlyWithTheLevels)
{
    // The ring of the seven neighbours of a tile encloses its seven vertices.
    tessellation tiles;
    for (tile_id t : {tile_id{0}, tiles.neighbour(0, 3), tiles.neighbour(tiles.neighbour(0, 1), 4)}) {
        math::shift_matrix with = math::time_shift(0), without = math::time_shift(0);
        for (int e = 0; e < sides; ++e) {
            // From nb(t, e) to nb(t, e + 1): they share the vertex between edges e and e + 1.
            tile_id a = tiles.neighbour(t, e);
            int back = tiles.back_edge(t, e);
            int across = edge_add(back, -1);
            ASSERT_EQ(tiles.neighbour(a, across), tiles.neighbour(t, edge_add(e, 1)));
            with = with * crossing(tiles, a, across);
            without = without * edge_transform(across, tiles.back_edge(a, across));
        }
        // Conjugated by the frame of nb(t, 0): the loop starts and ends there.
        EXPECT_LT(gap_to_identity(with.T), 1e-12);
        EXPECT_EQ(with.h.half_turns, 0);
        EXPECT_LT(std::fabs(with.h.rest), 1e-13);
        EXPECT_GT(std::fabs(without.h.value()), 0.5);  // a 7-vertex loop shifts by 7 pi / 14 plain
    }
}

TEST(TilingFrames, FramesDoNotDependOnThePathToATile)
{
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<int> edge(0, 6);
    tessellation tiles;
    std::map<tile_id, math::shift_matrix> first;
    int compared = 0;
    for (int w = 0; w < 4000; ++w) {
        tile_id t = origin_tile;
        math::shift_matrix f = math::time_shift(0);
        for (int n = 0; n < 7; ++n) {
            int e = edge(rng);
            f = f * crossing(tiles, t, e);
            t = tiles.neighbour(t, e);
        }
        auto [it, fresh] = first.emplace(t, f);
        if (fresh) continue;
        ++compared;
        ASSERT_LT(oracle::matrix_gap(f.T, it->second.T), 1e-10);
        ASSERT_EQ(f.h.half_turns, it->second.h.half_turns);
        ASSERT_NEAR(f.h.rest, it->second.h.rest, 1e-10);
    }
    EXPECT_GT(compared, 1000);
}

TEST(TilingFrames, CrossingBackUndoesCrossingExactlyInTheShift)
{
    tessellation tiles;
    ring_sizes(tiles, 3);
    for (tile_id t = 0; t < 29; ++t)
        for (int e = 0; e < sides; ++e) {
            math::shift_matrix p = crossing(tiles, t, e) * crossing_back(tiles, t, e);
            EXPECT_LT(gap_to_identity(p.T), 1e-13);
            EXPECT_EQ(p.h.half_turns, 0);
            EXPECT_LT(std::fabs(p.h.rest), 1e-15);
        }
}

// tiles_nearby makes a frame only when asked, in any order: the same tiles, steps and frames
// as the breadth-first crossings composed one by one (the definition, written out here).
TEST(TilingFrames, LazyFramesAreTheBreadthFirstCrossings)
{
    tessellation tiles;
    tile_id centre = tiles.neighbour(tiles.neighbour(origin_tile, 3), 5);
    tiles_nearby lazy(tiles, centre, 4);
    std::vector<std::pair<tile_id, math::shift_matrix>> eager{{centre, math::time_shift(0)}};
    std::vector<int> steps{0};
    std::map<tile_id, bool> seen{{centre, true}};
    for (std::size_t next = 0; next < eager.size(); ++next) {
        if (steps[next] == 4) continue;
        for (int e = 0; e < 7; ++e) {
            tile_id u = tiles.neighbour(eager[next].first, e);
            if (!seen.emplace(u, true).second) continue;
            eager.push_back({u, eager[next].second * crossing(tiles, eager[next].first, e)});
            steps.push_back(steps[next] + 1);
        }
    }
    ASSERT_EQ(lazy.size(), eager.size());
    std::mt19937_64 rng(3);
    std::vector<std::size_t> order(eager.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t i : order) {
        ASSERT_EQ(lazy.tile(i), eager[i].first);
        ASSERT_EQ(lazy.steps(i), steps[i]);
        const math::shift_matrix& f = lazy.frame(i);
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) ASSERT_EQ(f.T[r][c], eager[i].second.T[r][c]);
        ASSERT_EQ(f.h.half_turns, eager[i].second.h.half_turns);
        ASSERT_EQ(f.h.rest, eager[i].second.h.rest);
    }
    EXPECT_GT(eager.size(), 200u);
}
