// Re-anchoring and locating points in tiles, and flights far from home.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "math_oracle.h"
#include "tiling/anchor.h"
#include "tiling/explore.h"
#include "tiling/frames.h"

using namespace tiling;

namespace {

constexpr double pi = 3.141592653589793116;

double inradius() { return centre_distance() / 2; }

double g_error(const math::shift_matrix& a)
{
    math::vec4 x = a.T.column(3);
    return std::fabs(math::inner(math::ads_signature, x, x) + 1);
}

}  // namespace

TEST(TilingAnchor, PointsAtTwiceTheirSliceDistanceDecideTheTile)
{
    // Edge 0's midpoint is at H^2 distance = inradius in direction +y1, so at slice distance
    // inradius / 2 along L14: just short of it is the origin tile, just past it the neighbour.
    tessellation tiles;
    auto at = [&](double r, double phi) {
        return locate(tiles, math::canonical(turn(phi) * math::boost(0, 3, r))).tile;
    };
    for (int i = 0; i < sides; ++i) {
        double phi = 2 * pi * i / 7;
        EXPECT_EQ(at(inradius() / 2 - 1e-7, phi), origin_tile);
        EXPECT_EQ(at(inradius() / 2 + 1e-7, phi), tiles.neighbour(origin_tile, i));
    }
    // The vertices (circumradius R, cosh R = cot(pi/7) cot(pi/3)) bound the tile in between.
    double circumradius = std::acosh(1 / (std::tan(pi / 7) * std::tan(pi / 3)));
    EXPECT_EQ(at(circumradius / 2 - 1e-7, pi / 7), origin_tile);
    EXPECT_NE(at(circumradius / 2 + 1e-7, pi / 7), origin_tile);
    EXPECT_EQ(at(inradius() / 2 + 1e-3, pi / 7), origin_tile);  // past the inradius, but inside
}

TEST(TilingAnchor, LocateFindsTheTileOfAFrameAtItsCentre)
{
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<int> edge(0, 6);
    tessellation tiles;
    for (int w = 0; w < 300; ++w) {
        tile_id t = origin_tile;
        math::shift_matrix f = math::time_shift(0);
        for (int n = 0; n < 8; ++n) {
            int e = edge(rng);
            f = f * crossing(tiles, t, e);
            t = tiles.neighbour(t, e);
        }
        anchored a = locate(tiles, f);
        ASSERT_EQ(a.tile, t);
        EXPECT_LT(oracle::matrix_gap(a.at.T, math::mat4::identity()), 1e-10);
        EXPECT_EQ(a.at.h.half_turns, 0);
        EXPECT_LT(std::fabs(a.at.h.rest), 1e-10);
    }
}

TEST(TilingAnchor, ReanchoringKeepsTheCoverElementAndTubesFollowTime)
{
    std::mt19937_64 rng(5);
    tessellation tiles;
    int ties = 0;
    for (int n = 0; n < 300; ++n) {
        math::shift_matrix f = math::product_lift(oracle::random_ads_factors(rng, 4));
        anchored a = locate(tiles, f);
        EXPECT_EQ(exit_edge(a.at.T.column(3)), -1);
        math::shift_matrix back = frame_from_origin(tiles, a.tile) * a.at;
        EXPECT_LT(oracle::matrix_gap(back.T, f.T), 1e-9);
        EXPECT_EQ(back.h.half_turns, f.h.half_turns);
        EXPECT_NEAR(back.h.rest, f.h.rest, 1e-9);
        // M^h F O lies in the same tube: same tile, same point, the shift grown by h. (Products
        // like L14:a R12:b put F O on a mirror line of the tessellation, which runs along edges
        // beyond a vertex; there rounding may pick either tile of the edge.)
        math::shift later = math::shift::of(1000.25);
        anchored b = locate(tiles, math::time_shift(later) * f);
        if (b.tile != a.tile) {
            ++ties;
            bool adjacent = false;
            for (int e = 0; e < sides; ++e) adjacent |= tiles.neighbour(a.tile, e) == b.tile;
            EXPECT_TRUE(adjacent);
            continue;
        }
        EXPECT_LT(oracle::point_gap(b.at.T.column(3), a.at.T.column(3)), 1e-9);
        EXPECT_NEAR((b.at.h - a.at.h - later).value(), 0, 1e-9);
    }
    EXPECT_LE(ties, 3);
}

TEST(TilingAnchor, TilesAroundAViewCentreCarryConsistentFrames)
{
    tessellation tiles;
    tile_id centre = tiles.neighbour(tiles.neighbour(origin_tile, 2), 3);
    auto around = tiles_around(tiles, centre, 3);
    EXPECT_EQ(around.size(), 1u + 7 + 21 + 56);
    math::shift_matrix to_centre = frame_from_origin(tiles, centre);
    for (const placed_tile& p : around) {
        anchored a = locate(tiles, to_centre * p.frame);
        ASSERT_EQ(a.tile, p.tile);
        EXPECT_LT(oracle::matrix_gap(a.at.T, math::mat4::identity()), 1e-10);
        EXPECT_LT(std::fabs(a.at.h.value()), 1e-10);
    }
}

// A ship-like object flies along the straight line through the midpoints of edges 0 and 3 of
// the origin tile, which crosses the tiles of the walk 0, 3, 4, 3, 4, ... through the midpoints
// of their edges. It moves by right multiplication with slide(delta) (a tile symmetry: the
// line of the map, not of the origin's slice) and is re-anchored and renormalised every tick.
namespace {

constexpr double tick = 0.05;

math::shift_matrix flight_start()
{
    // The line is perpendicular to direction 3 pi / 7 at H^2 distance p from O,
    // tanh p = tanh(inradius) cos(3 pi / 7); the ship there faces the midpoint of edge 0.
    double p = std::atanh(std::tanh(inradius()) * std::cos(3 * pi / 7));
    return math::canonical(turn(3 * pi / 7) * slide(p / 2) * turn(-pi / 2));
}

struct flight_log {
    double worst_g = 0;
    double worst_drift = 0;
    double worst_reach = 0;  // largest y4 of the point relative to its tile
    int crossings = 0;
    int straight_crossings = 0;  // crossings made while still on the tiles of the straight walk
};

// The straight walk: edge 0 first, then turns 3, 4, 3, 4, ...
walker along_line(tessellation& tiles, walker w, int crossing) { return step(tiles, w, crossing % 2 ? 3 : 4); }

void fly(tessellation& tiles, anchored& ship, int ticks, double step, flight_log& log)
{
    math::shift_matrix move = math::canonical(slide(step));
    walker line;
    bool on_line = true;
    for (int n = 0; n < ticks; ++n) {
        ship.at = ship.at * move;
        int c = reanchor(tiles, ship);
        math::renormalise(ship.at);
        if (on_line && c > 0) {
            line = along_line(tiles, line, log.crossings);
            on_line = c == 1 && line.tile == ship.tile;
            log.straight_crossings += on_line;
        }
        log.crossings += c;
        log.worst_g = std::fmax(log.worst_g, g_error(ship.at));
        log.worst_drift = std::fmax(log.worst_drift, math::drift(ship.at));
        log.worst_reach = std::fmax(log.worst_reach, ship.at.T[3][3]);
    }
}

// The same flight kept relative to the origin tile only, renormalised every tick.
struct naive_flight {
    math::mat4 at;
    double worst_g = 0;

    void fly(int ticks, double step)
    {
        math::mat4 move = slide(step);
        for (int n = 0; n < ticks; ++n) {
            at = at * move;
            math::renormalise(math::ads_signature, at, {3, 2, 0, 1});
            math::vec4 x = at.column(3);
            double g = std::fabs(math::inner(math::ads_signature, x, x) + 1);
            worst_g = std::isfinite(g) ? std::fmax(worst_g, g) : INFINITY;
        }
    }
};

}  // namespace

TEST(TilingFlight, ARoundTripOfFourteenTilesComesHome)
{
    tessellation tiles;
    const math::shift_matrix start = flight_start();
    anchored ship{origin_tile, start};
    flight_log out, back;
    fly(tiles, ship, 150, tick, out);
    EXPECT_EQ(out.crossings, 14);
    EXPECT_EQ(out.straight_crossings, 14);
    EXPECT_EQ(tiles.distance(ship.tile), 14);
    fly(tiles, ship, 150, -tick, back);
    EXPECT_EQ(ship.tile, origin_tile);
    EXPECT_LT(oracle::point_gap(ship.at.T.column(3), start.T.column(3)), 1e-9);
    EXPECT_LT(std::fabs(ship.at.h.value()), 1e-9);
    EXPECT_LT(std::fmax(out.worst_g, back.worst_g), 1e-12);

    // Kept relative to the origin alone, the same trip leaves the hyperboloid by more.
    naive_flight naive{start.T};
    naive.fly(150, tick);
    naive.fly(150, -tick);
    EXPECT_GT(naive.worst_g, 1e-12);
}

// Out to 10^4 tiles from home. The representation stays exact: every tick the ship is on the
// hyperboloid to 1e-12, an isometry to 1e-12, inside its tile with small numbers, and the
// tiles it crosses are the straight walk's for as long as the line is followed to the width of
// a tile. (Returning to the start is not asked of so long a flight: on H^2 a heading error of
// one rounding, 1e-16, grows like e^L along a geodesic of length L, so no double-precision
// flight over L >> 37 retraces itself; the 14-tile round trip above shows the re-anchored
// flight does come home where that growth allows.)
TEST(TilingFlight, TenThousandTilesOutNothingDrifts)
{
    tessellation tiles;
    anchored ship{origin_tile, flight_start()};
    flight_log out;
    fly(tiles, ship, 100000, tick, out);
    EXPECT_GE(tiles.distance(ship.tile), 10000);
    EXPECT_LT(out.worst_g, 1e-12);
    EXPECT_LT(out.worst_drift, 1e-12);
    EXPECT_LT(out.worst_reach, 1.06);  // y4 = cosh(circumradius / 2) = 1.0489 at a corner
    EXPECT_GE(out.straight_crossings, 30);

    naive_flight naive{flight_start().T};
    naive.fly(100000, tick);
    EXPECT_FALSE(naive.worst_g < 1e-3);  // overflows to inf / NaN long before 10^4 tiles
}

TEST(TilingAnchor, AStateThatIsNoPointStopsTheWalk)
{
    // A null vector (a point at infinity) and NaN: bounded walks, no hang.
    tessellation tiles;
    math::shift_matrix at_infinity = math::canonical(math::boost(0, 3, 20));
    at_infinity.T[0][3] = at_infinity.T[3][3];
    anchored a{origin_tile, at_infinity};
    EXPECT_LT(reanchor(tiles, a), 1000);
    math::shift_matrix broken;
    broken.T[0][3] = NAN;
    anchored b{origin_tile, broken};
    EXPECT_EQ(reanchor(tiles, b), 0);
}

TEST(TilingAnchor, ARockThrownAcrossTilesRefocusesInItsTileAfterTimePi)
{
    // A rock of frame A ages along A M^t O. Thrown with rapidity 1.5 it crosses several tiles,
    // re-anchored every step; timelike geodesics refocus after pi, and M^pi is central, so at
    // t = pi it is back in its own tile at its own point with its shift grown by exactly pi.
    tessellation tiles;
    tile_id home = tiles.neighbour(tiles.neighbour(origin_tile, 0), 3);
    math::shift_matrix start = math::canonical(turn(0.4) * math::boost(0, 3, 0.1) * math::boost(0, 2, 1.5));
    anchored rock{home, start};
    const int steps = 2000;
    math::shift_matrix age = math::time_shift(pi / steps);
    int crossings = 0;
    std::set<tile_id> visited;
    for (int n = 0; n < steps; ++n) {
        rock.at = rock.at * age;
        crossings += reanchor(tiles, rock);
        math::renormalise(rock.at);
        visited.insert(rock.tile);
    }
    EXPECT_GE(visited.size(), 4u);
    EXPECT_GE(crossings, 6);
    EXPECT_EQ(rock.tile, home);
    EXPECT_LT(oracle::point_gap(rock.at.T.column(3), start.T.column(3)), 1e-9);
    EXPECT_NEAR((rock.at.h - start.h).value(), pi, 1e-9);
}
