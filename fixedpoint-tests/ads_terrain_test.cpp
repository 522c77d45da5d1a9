// AdS terrain: tile tubes against an independent H^2 oracle, gates by their tile's clock,
// destructible walls, lands and walls from the seed, the generation budget.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "ads/collide.h"
#include "ads/generate.h"
#include "ads/generate_rolls.h"
#include "ads_outline_oracle.h"
#include "ads_support.h"
#include "math/crossing.h"

namespace {

using input::action;
constexpr double pi = std::numbers::pi;

// The oracle: the fibre of x (its point of S, then the H^2 point at twice the distance), and
// its signed H^2 distance from each edge line of the heptagon, by plain hyperboloid geometry.
bool inside_oracle(const math::vec4& x, double radius)
{
    math::vec4 y = math::canonical(x).y;
    double r = std::acosh(std::fmax(1.0, y[3])), u = std::atan2(y[1], y[0]);
    double p[3] = {std::sinh(2 * r) * std::cos(u), std::sinh(2 * r) * std::sin(u), std::cosh(2 * r)};
    double d = tiling::centre_distance();
    for (int i = 0; i < 7; ++i) {
        double th = 2 * pi * i / 7;
        double c[3] = {std::sinh(d) * std::cos(th), std::sinh(d) * std::sin(th), std::cosh(d)};
        double cosh_pc = p[2] * c[2] - p[0] * c[0] - p[1] * c[1], cosh_po = p[2];
        double norm = std::sqrt(2 * std::cosh(d) - 2);
        double sigma = std::asinh((cosh_pc - cosh_po) / norm);
        if (sigma < -2 * radius) return false;
    }
    return true;
}

math::vec4 at(const math::mat4& b, double s) { return std::cos(s) * b.column(3) + std::sin(s) * b.column(2); }

std::optional<double> scanned_entry(const math::mat4& b, double radius, double lo, double hi)
{
    if (inside_oracle(at(b, lo), radius)) return lo;
    const double step = 2e-4;
    for (double s = lo; s < hi; s += step) {
        double e = std::fmin(hi, s + step);
        if (!inside_oracle(at(b, e), radius)) continue;
        double a = s;
        for (int i = 0; i < 60; ++i) {
            double m = (a + e) / 2;
            (inside_oracle(at(b, m), radius) ? e : a) = m;
        }
        return e;
    }
    return std::nullopt;
}

// The first tile other than the origin tile that the worldline f M^s O (f relative to the
// origin tile) enters: the map turns under a moving thing, so this is not simply the tile in
// the direction it was launched.
tiling::tile_id first_tile_on_path(ads::world& w, const math::shift_matrix& f)
{
    for (double s = 0; s < 3; s += 1e-3) {
        tiling::anchored a = tiling::locate(w.tiles, f * math::time_shift(s));
        if (a.tile != tiling::origin_tile) return a.tile;
    }
    return tiling::origin_tile;
}

TEST(AdsTerrain, TilePassAgreesWithAnH2OracleAtAnySpeed)
{
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> angle(0, 2 * pi), dist(0, 1.2), rap(0, 5);
    int entered = 0, missed = 0;
    for (int i = 0; i < 400; ++i) {
        math::mat4 b = math::wrapped(math::lift(math::left_translation(ads_test::slice_point(dist(g), angle(g)))) *
                                     math::time_shift(angle(g)) * math::lift(ads::spin_to(angle(g))) *
                                     math::lift(math::boost(0, 2, rap(g))));
        double radius = i % 2 ? 0.07 : 0;
        auto fast = ads::first_pass(b, radius, 0, 1.5);
        auto slow = scanned_entry(b, radius, 0, 1.5);
        if (fast && !slow) {  // a pass shorter than the scan's step: check it is real
            EXPECT_TRUE(inside_oracle(at(b, (fast->enter + fast->leave) / 2), radius + 1e-9)) << i;
            continue;
        }
        ASSERT_EQ(fast.has_value(), slow.has_value()) << i;
        if (!fast) {
            ++missed;
            continue;
        }
        ++entered;
        EXPECT_NEAR(fast->enter, *slow, 1e-9) << i;
        EXPECT_GE(fast->leave, fast->enter);
        for (double m = fast->enter + 1e-6; m < fast->leave - 1e-6; m += 1e-3)
            ASSERT_TRUE(inside_oracle(at(b, m), radius + 1e-9)) << i << " " << fast->enter << " " << m << " " << fast->leave;
        if (fast->leave < 1.5) {
            EXPECT_TRUE(inside_oracle(at(b, (fast->enter + fast->leave) / 2), radius + 1e-9)) << i;
            EXPECT_FALSE(inside_oracle(at(b, fast->leave + 1e-7), radius)) << i;
        }
    }
    EXPECT_GT(entered, 50);
    EXPECT_GT(missed, 50);
}

// The ship at rest in the origin tile, made a gate that closes at tile time 0.5 (its clock is
// the ship's: a ship at rest at the centre keeps the tile's time). It crashes exactly then,
// whatever the tick rate, and again when its invincibility has ended and the gate is closed.
TEST(AdsTerrain, AGateClosesExactlyWhenItsClockSays)
{
    for (const char* rate : {"30", "120", "1000"}) {
        ads::world w;
        ads_test::start(w, {{"ads.invincibility", "0.25"}, {"game.tick_rate", rate}, {"ads.max_hp", "100"}});
        w.invincible_until = 0;
        w.tile_info[tiling::origin_tile].kind = ads::wall::gate;
        w.tile_info[tiling::origin_tile].gate.phase = 0.5;
        ads::refresh_near(w);
        while (w.ship_pt < 5.0) ads::step(w, {});
        ASSERT_GE(w.events.size(), 5u) << rate;
        // closed in [0.5, 1.5) and [4.5, 5.5): crashes at 0.5, 0.75, 1.0, 1.25, then 4.5
        const double expected[] = {0.5, 0.75, 1.0, 1.25, 4.5};
        for (int i = 0; i < 5; ++i) {
            EXPECT_EQ(w.events[i].what, ads::event::type::wall_crash);
            EXPECT_NEAR(w.events[i].time_a, expected[i], 1e-9) << rate << " " << i;
            EXPECT_NEAR(w.events[i].time_b, expected[i], 1e-9) << rate << " " << i;
            EXPECT_TRUE(w.tile_info[0].gate.closed_at(w.events[i].time_b + 1e-12));
        }
        EXPECT_EQ(w.last_crash, "crashed into a gate");
    }
}

// The earliest ship time at which an edge of the tile, at the tile time t of a closing, lies in
// the hull (F at u = 0, moving by M^u): a gate closing while the hull straddles the tile's edge
// first catches it there. Each edge is sampled at 20000 points along its base geodesic (the
// oracle's membership), and the least ship time found is refined by bisecting towards the
// neighbouring sample outside.
std::optional<double> closing_on_edges(const ads_test::oracle_body& hull, const math::shift_matrix& f,
                                       const math::shift_matrix& frame, double t)
{
    const int n = 20000;
    math::shift_matrix ship_inverse_tile = math::inverse(f) * frame;
    math::mat4 to_hull = math::wrapped(ship_inverse_tile) * math::time_rotation(t);
    const std::vector<math::vec4>& corners = ads::tile_corners();
    std::optional<double> best;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        ads_test::klein_point a = ads_test::base_klein(corners[i]), b = ads_test::base_klein(corners[(i + 1) % 7]);
        auto point = [&](double l) {
            return ads_test::from_base_klein({a.first + l * (b.first - a.first), a.second + l * (b.second - a.second)});
        };
        auto inside = [&](double l) { return hull.holds(to_hull * point(l)); };
        auto time_at = [&](double l) { return math::apply(ship_inverse_tile, math::shift_point{point(l), math::shift::of(t)}).h.value(); };
        int least = -1;
        for (int k = 0; k <= n; ++k)
            if (inside(k / double(n)) && (least < 0 || time_at(k / double(n)) < time_at(least / double(n)))) least = k;
        if (least < 0) continue;
        double l = least / double(n), u = time_at(l);
        for (int side : {-1, 1}) {  // the stretch's end on either side, if the ship time falls there
            int k = least + side;
            if (k < 0 || k > n || inside(k / double(n))) continue;
            double in = l, out = k / double(n);
            for (int r = 0; r < 60; ++r) (inside((in + out) / 2) ? in : out) = (in + out) / 2;
            u = std::fmin(u, time_at(in));
        }
        if (!best || u < *best) best = u;
    }
    return best;
}

// A ship coasting at rapidity 2 through a gate tile next to the start: it crashes on entering
// when the gate is closed then, at the closing time when it closes during the passage, and not
// at all when the gate stays open while its hull is inside. The crash comes where the sampling
// oracle (ads_outline_oracle.h) first finds the hull and the tile overlapping at an event whose
// tile time the gate is closed at, or earlier where a closing catches the hull across the
// tile's edge (closing_on_edges; three phases close while the hull straddles the exit edge, where
// the corners alone were up to 0.014 late).
TEST(AdsTerrain, AShipCrossingAGateCrashesOnlyWhileItIsClosed)
{
    int entering = 0, closing = 0, through = 0, straddling = 0;
    ads_test::oracle_body hull(ads::ship_outline(0.5), 8), tile(ads::outline{ads::tile_corners(), {}}, 64);
    std::vector<double> phases;
    for (int k = 0; k < 24; ++k) phases.push_back(k * 4.0 / 24);
    for (double p : {0.58, 0.61, 0.62}) phases.push_back(p);  // closings while the hull straddles the exit edge
    for (std::size_t k = 0; k < phases.size(); ++k) {
        double phase = phases[k];
        ads::world w;
        ads_test::start(w, {{"ads.invincibility", "0"}, {"game.creature_scale", "0.5"}, {"ads.max_hp", "100"},
                            {"ads.accel", "30"}, {"ads.simspeed", "2tau"}, {"ads.max_fuel", "2"}, {"game.tick_rate", "30"}});
        // The first tick spends the tank: the hull's frame is then F M^u from the start (heading 0).
        math::shift_matrix f = math::lift(math::boost(0, 2, 2));
        tiling::tile_id gate = first_tile_on_path(w, f);
        ASSERT_NE(gate, tiling::origin_tile);
        w.tile_info[gate].kind = ads::wall::gate;
        w.tile_info[gate].gate.phase = phase;
        ads::refresh_near(w);
        ads::step(w, ads_test::command({action::thrust_right}));
        math::shift_matrix frame = tiling::frame_from_origin(w.tiles, gate);
        math::shift_matrix rel = math::inverse(frame) * f;
        math::mat4 tile_inverse = math::wrapped(math::inverse(frame));
        const ads::gate_clock& clock = w.tile_info[gate].gate;
        // The tile time of an event x in the hull's slice at u: the centre's, cover-exact, plus
        // the difference of their angles in the tile's frame.
        auto closed = [&](const math::vec4& x, double u) {
            math::vec4 a = tile_inverse * x, c = tile_inverse * (math::wrapped(f) * (math::time_rotation(u) * math::ads_origin));
            double t = ads::body_time(rel, u) + std::remainder(std::atan2(a[2], a[3]) - std::atan2(c[2], c[3]), 2 * pi);
            return clock.closed_at(t);
        };
        math::mat4 fw = math::wrapped(f), tw = math::wrapped(frame);
        auto enter = ads_test::first_overlap(fw, hull, tw, tile, 0.56, 0, 2.5, 2e-4);
        auto crash = ads_test::first_overlap(fw, hull, tw, tile, 0.56, 0, 2.5, 2e-4, closed);
        ASSERT_TRUE(enter);
        // The sampled overlap finds a closing over the tile's edge late (by its samples' spacing):
        // each closing while the hull is in the tile, against the edges.
        for (double t = clock.next_closed(ads::body_time(rel, 0)); t < ads::body_time(rel, 2.5); t += clock.period)
            if (auto e = closing_on_edges(hull, f, frame, t); e && (!crash || *e < *crash)) crash = e, ++straddling;
        while (w.ship_pt < 2.5 && w.events.empty()) ads::step(w, {});
        ASSERT_EQ(w.events.empty(), !crash) << k;
        if (!crash) {
            ++through;
            continue;
        }
        EXPECT_NEAR(w.events[0].time_a, *crash, 1e-7) << k;
        EXPECT_TRUE(clock.closed_at(w.events[0].time_b + 1e-12)) << k;
        ++(*crash == *enter ? entering : closing);
    }
    EXPECT_GT(entering, 0);
    EXPECT_GT(closing, 0);
    EXPECT_GT(through, 0);
    EXPECT_GE(straddling, 3);
}

// A missile stops in a destructible wall and destroys it from that event on (in the tile's
// time): a second missile fired later along the same line passes, and so does the ship. A solid
// wall stops every missile.
TEST(AdsTerrain, DestructibleWallsAreDestroyedFromTheHitOn)
{
    for (ads::wall kind : {ads::wall::destructible, ads::wall::solid}) {
        ads::world w;
        ads_test::start(w, {{"ads.invincibility", "0"}});
        math::shift_matrix launch = math::lift(ads::spin_to(0.3) * math::boost(0, 2, 3));
        tiling::tile_id target = first_tile_on_path(w, launch);
        w.tile_info[target].kind = kind;
        ads::refresh_near(w);
        w.heading = 0.3;
        ads::step(w, ads_test::command({action::fire}));
        for (int t = 0; t < 200; ++t) ads::step(w, {});
        ASSERT_EQ(w.events.size(), 1u);
        const ads::event& e = w.events[0];
        EXPECT_EQ(e.what, ads::event::type::wall_hit);
        EXPECT_EQ(e.b, target);
        // the stop is where the missile's path enters the tile (the oracle, radius 0)
        math::mat4 b = math::wrapped(math::inverse(tiling::frame_from_origin(w.tiles, target)) * launch);
        auto entry = scanned_entry(b, 0, 0, 1);
        ASSERT_TRUE(entry);
        EXPECT_NEAR(e.time_a, *entry, 1e-9);
        EXPECT_EQ(w.objects[0].life_end, e.time_a);
        if (kind == ads::wall::destructible) {
            EXPECT_EQ(w.tile_info[target].destroyed_at, e.time_b);
            EXPECT_FALSE(ads::wall_stands(w, target, e.time_b));
            EXPECT_TRUE(ads::wall_stands(w, target, e.time_b - 1e-9));
        }
        // the ship is at the origin again at proper time pi: a second missile there, the same way
        while (w.ship_pt < pi - 1e-9) ads::step(w, {});
        ASSERT_EQ(w.ship.tile, tiling::origin_tile);
        w.ship.at = math::time_shift(w.ship_pt);  // the same event, turned back to the map's axes
        w.heading = 0.3;
        ads::step(w, ads_test::command({action::fire}));
        for (int t = 0; t < 200; ++t) ads::step(w, {});
        EXPECT_EQ(w.events.size(), kind == ads::wall::destructible ? 1u : 2u);
    }
}

// Lands and walls as a player meets them: around the start, Space Roads and no wall; Great
// Walls on every border of two other lands (one tile thick, on one side); wall clusters only in
// the Asteroid Field; gates on about half of the Gate Zone.
TEST(AdsTerrain, LandsAndWallsFollowTheReference)
{
    ads::world w;
    ads_test::start(w, {}, 9, false);
    auto tiles = tiling::tiles_around(w.tiles, tiling::origin_tile, 7);
    int gate_zone = 0, gates = 0, field = 0, field_walls = 0, great = 0, other_walls = 0;
    for (const tiling::placed_tile& p : tiles) {
        ads::generate_tile(w, p.tile);
        const ads::tile_state& s = ads::tile_at(w, p.tile);
        if (p.steps <= 1) {
            EXPECT_EQ(s.kind, ads::wall::none);
        }
        if (p.steps <= 2) {
            EXPECT_EQ(s.where, ads::land::space_roads);
        }
        if (s.where == ads::land::gate_zone && s.kind != ads::wall::great_wall) ++gate_zone, gates += s.kind == ads::wall::gate;
        if (s.where == ads::land::asteroid_field && s.kind != ads::wall::great_wall)
            ++field, field_walls += s.kind == ads::wall::solid || s.kind == ads::wall::destructible;
        if (s.kind == ads::wall::great_wall) ++great;
        if ((s.kind == ads::wall::solid || s.kind == ads::wall::destructible) && s.where != ads::land::asteroid_field)
            ++other_walls;
    }
    for (const tiling::placed_tile& p : tiles) {
        if (p.steps >= 7) continue;
        const ads::tile_state& s = ads::tile_at(w, p.tile);
        for (int e = 0; e < 7; ++e) {
            const ads::tile_state& n = ads::tile_at(w, w.tiles.neighbour(p.tile, e));
            bool border = s.where != n.where && s.where != ads::land::space_roads && n.where != ads::land::space_roads;
            if (border) {
                EXPECT_TRUE(s.kind == ads::wall::great_wall || n.kind == ads::wall::great_wall);
            }
        }
    }
    EXPECT_GT(gate_zone, 30);
    EXPECT_NEAR(static_cast<double>(gates) / gate_zone, 0.5, 0.15);
    EXPECT_GT(field, 30);
    EXPECT_GT(field_walls, 0);
    EXPECT_GT(great, 0);
    EXPECT_EQ(other_walls, 0);
}

// The land of a tile by its definition: the chain of draws over the region roots of its
// address (the prefixes of 4, 7, 10... parts "o.a.b.c": the ancestors every 3 rings), each
// picking one of the three lands other than the one before, from Space Roads.
ads::land land_by_address(const ads::world& w, const std::string& address)
{
    int current = static_cast<int>(ads::land::space_roads), parts = 0;
    for (std::size_t i = 0; i <= address.size(); ++i) {
        if (i < address.size() && address[i] != '.') continue;
        if (parts > 0 && parts % 3 == 0) {
            shell::rng g = ads::address_generator(w, address.substr(0, i), ads::roll::land);
            int pick = static_cast<int>(g.below(3));
            current = pick >= current ? pick + 1 : pick;
        }
        ++parts;
    }
    return static_cast<ads::land>(current);
}

// land_of follows the roots up the tree and keeps each root's land: the same lands as the
// definition, asked in any order (outermost first here, so roots are met before their tiles).
TEST(AdsTerrain, LandsAreTheChainOverTheAddressRoots)
{
    int others = 0;
    for (std::uint64_t seed : {3u, 9u, 12u}) {
        ads::world w;
        ads_test::start(w, {}, seed, false);
        auto tiles = tiling::tiles_around(w.tiles, tiling::origin_tile, 8);
        for (auto it = tiles.rbegin(); it != tiles.rend(); ++it) {
            ads::land got = ads::land_of(w, it->tile);
            ASSERT_EQ(got, land_by_address(w, w.tiles.address(it->tile))) << w.tiles.address(it->tile);
            others += got != ads::land::space_roads;
        }
    }
    EXPECT_GT(others, 1000);  // the chain is really walked: most tiles lie beyond the start region
}

// Rocks carve their tunnels: no rock's body ever enters a solid or destructible wall tile.
TEST(AdsTerrain, NoRockEverMeetsAWall)
{
    int rocks = 0, walls = 0;
    for (std::uint64_t seed : {9u, 10u, 11u}) {
        ads::world w;
        ads_test::start(w, {}, seed, false);
        auto tiles = tiling::tiles_around(w.tiles, tiling::origin_tile, 6);
        for (const tiling::placed_tile& p : tiles) ads::generate_tile(w, p.tile);
        for (const tiling::placed_tile& p : tiles) {
            ads::wall k = ads::tile_at(w, p.tile).kind;
            if (k != ads::wall::solid && k != ads::wall::destructible) continue;
            ++walls;
            for (const ads::object& o : w.objects) {
                if (o.what != ads::kind::rock || w.tiles.distance(o.where.tile) > 5) continue;
                math::shift_matrix rel = math::inverse(p.frame) * tiling::frame_from_origin(w.tiles, o.where.tile) * o.where.at;
                EXPECT_FALSE(ads::first_pass(math::wrapped(rel), w.r.rock_radius(), 0, pi)) << seed;
                ++rocks;
            }
        }
    }
    EXPECT_GT(walls, 10);
    EXPECT_GT(rocks, 200);  // (wall, rock) pairs tested
}

// A fast ship: each tick fills at most ads.gen_per_tick tiles, and never one farther than a
// near tile left empty.
TEST(AdsTerrain, GenerationIsBudgetedNearestFirst)
{
    ads::world w;
    ads_test::start(w, {{"ads.gen_per_tick", "2"}, {"ads.accel", "30"}}, 4, false);
    int most = 0;
    for (int t = 0; t < 600; ++t) {
        // Tiles filled so far (tile_info holds only those not forgotten).
        auto before = static_cast<std::size_t>(w.tiles_filled);
        ads::step(w, ads_test::command({action::thrust_up}));
        auto after = static_cast<std::size_t>(w.tiles_filled);
        most = std::max(most, static_cast<int>(after - before));
        ASSERT_LE(after - before, 2u) << t;
        int nearest_empty = 99, farthest_full = 0;
        for (const tiling::placed_tile& p : w.near) {
            if (ads::tile_at(w, p.tile).generated) farthest_full = std::max(farthest_full, p.steps);
            else nearest_empty = std::min(nearest_empty, p.steps);
        }
        if (nearest_empty < 99 && t > 0) {
            EXPECT_LE(nearest_empty, farthest_full + 1) << t;
        }
    }
    EXPECT_EQ(most, 2);
    EXPECT_GT(w.tiles.distance(w.ship.tile), 3);
}

}  // namespace

namespace {

// Whether the disk of `radius` about a rock's centre ever enters the tube of the tile placed at
// `frame` (relative to the origin tile).
bool rock_enters(ads::world& w, const ads::object& rock, const math::shift_matrix& frame, double radius)
{
    math::shift_matrix rel = math::inverse(frame) * tiling::frame_from_origin(w.tiles, rock.where.tile) * rock.where.at;
    return ads::first_pass(math::wrapped(rel), radius, 0, pi).has_value();
}

bool same_placement(const math::shift_matrix& a, const math::shift_matrix& b)
{
    return a.T.m == b.T.m && a.h.half_turns == b.h.half_turns && a.h.rest == b.h.rest;
}

// Rocks stop at Great Walls and gates: a rock whose centre would ever enter a Great Wall is
// never made (so none comes out on the other side), and a gate that a rock's body passes
// through is left open land. Checked on every (wall or gate tile, rock) pair. A rolled rock
// that would have crossed a Great Wall is placed again, so the Asteroid Field keeps nearly all
// of its rolled rocks (dropping them, as the reference does, would keep about a quarter here),
// and a rolled rock clear of the Great Walls is made where it was rolled.
TEST(AdsTerrain, NoRockEverCrossesAGreatWallOrAGate)
{
    int pairs = 0, walls = 0, gates = 0;
    std::int64_t rolled_rocks = 0, made = 0, placed_again = 0;
    for (std::uint64_t seed : {9u, 10u, 11u, 12u}) {
        ads::world w;
        ads_test::start(w, {}, seed, false);
        auto tiles = tiling::tiles_around(w.tiles, tiling::origin_tile, 6);
        for (const tiling::placed_tile& p : tiles) ads::generate_tile(w, p.tile);
        std::vector<ads::object> rocks;
        for (const ads::object& o : w.objects)
            if (o.what == ads::kind::rock && w.tiles.distance(o.where.tile) <= 5) rocks.push_back(o);
        for (const tiling::placed_tile& p : tiles) {
            ads::wall k = ads::tile_at(w, p.tile).kind;
            if (k != ads::wall::great_wall && k != ads::wall::gate) continue;
            k == ads::wall::gate ? ++gates : ++walls;
            for (const ads::object& rock : rocks) {
                double radius = k == ads::wall::gate ? w.r.rock_radius() : 0;
                EXPECT_FALSE(rock_enters(w, rock, p.frame, radius)) << seed << " tile " << w.tiles.address(p.tile);
                ++pairs;
            }
        }
        // The rolled rocks of Asteroid Field tiles within 5 steps (not Great Walls themselves):
        // those whose centre would enter a Great Wall tile within 4 steps of home were placed
        // again; every other one is made as rolled.
        for (const tiling::placed_tile& h : tiles) {
            if (h.steps > 5 || ads::tile_at(w, h.tile).where != ads::land::asteroid_field) continue;
            if (ads::tile_at(w, h.tile).kind == ads::wall::great_wall) continue;
            std::vector<math::shift_matrix> made_at;
            for (std::int32_t i : w.at_tile[h.tile])
                if (w.objects[i].what == ads::kind::rock) made_at.push_back(w.objects[i].where.at);
            made += static_cast<std::int64_t>(made_at.size());
            for (const ads::object& rolled : ads::rocks_of(w, h.tile)) {
                ++rolled_rocks;
                bool crosses = false;
                for (const tiling::placed_tile& p : tiling::tiles_around(w.tiles, h.tile, 4)) {
                    ads::generate_tile(w, p.tile);
                    math::shift_matrix rel = math::inverse(p.frame) * rolled.where.at;
                    if (ads::tile_at(w, p.tile).kind == ads::wall::great_wall &&
                        ads::first_pass(math::wrapped(rel), 0, 0, pi))
                        crosses = true;
                }
                if (crosses) {
                    ++placed_again;
                    continue;
                }
                bool as_rolled = false;
                for (const math::shift_matrix& at : made_at) as_rolled = as_rolled || same_placement(at, rolled.where.at);
                EXPECT_TRUE(as_rolled) << seed << " tile " << w.tiles.address(h.tile);
            }
        }
    }
    EXPECT_GT(walls, 100);
    EXPECT_GT(gates, 50);
    EXPECT_GT(pairs, 10000);
    EXPECT_GT(placed_again, 5);  // rolled rocks that would have crossed a Great Wall
    // Dropping them keeps about a quarter; placing them again, more than three quarters.
    EXPECT_GT(made * 4, rolled_rocks * 3) << made << " of " << rolled_rocks << " rolled rocks made";
}

}  // namespace
