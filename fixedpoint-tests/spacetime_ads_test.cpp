// The AdS spacetime view: its projection against the math core's log map, and golden frames of a
// fixed seeded scene in the three pictures (ship's eye, outside, dual).
#include <gtest/gtest.h>

#include <cmath>

#include "ads/game.h"
#include "ads/spacetime_view.h"
#include "ads_support.h"
#include "math/crossing.h"
#include "spacetime_support.h"

namespace {

constexpr double pi = 3.141592653589793116;

// Five rocks around the ship with different speeds, and a missile on its way out.
void fixed_scene(ads::world& w)
{
    ads_test::start(w, {{"ads.invincibility", "6"}}, 3);
    double spots[][4] = {{0.5, 0.3, 0.0, 0.0}, {0.8, 1.9, 0.6, 1.0}, {0.35, 3.3, 0.3, 0.2},
                         {1.2, 4.4, 1.2, 2.5}, {0.9, 5.5, 0.0, 4.0}};
    for (auto [d, a, rapidity, phase] : spots) {
        math::shift_matrix at = math::lift(math::left_translation(ads_test::slice_point(d, a))) *
                                math::time_shift(phase) * math::lift(ads::spin_to(a + 1.2) * math::boost(0, 2, rapidity));
        ads_test::place_rock(w, at);
    }
    // A solid wall and a gate on two neighbours of the ship's tile.
    ads::refresh_near(w);
    for (auto [k, kind] : {std::pair{std::size_t{1}, ads::wall::solid}, {std::size_t{3}, ads::wall::gate}}) {
        ads::tile_state& t = w.tile_info[static_cast<std::size_t>(w.near[k].tile)];
        t.generated = true;
        t.kind = kind;
    }
    ads::refresh_near(w);
    w.heading = 0.7;
    ads::fire(w);
    input::tick_command none;
    for (int i = 0; i < 40; ++i) ads::step(w, none);
}

}  // namespace

// Every copy's centre is the log of its event: exp takes it back to the event, and its
// Minkowski length is the proper time between the ship and the event (cos tau = x3 in the first
// sheet); copies are spaced by the step along the rock's own clock.
TEST(SpacetimeAds, StackCentresAreTheLogMapOfTheirEvents)
{
    ads::world w;
    fixed_scene(w);
    spacetime::options o;
    o.copies = 10, o.step = 0.1;
    math::shift_matrix ship_inverse = math::inverse(w.ship.at);
    int checked = 0, unreachable = 0;
    int rocks = 0;
    for (const ads::world::near_body& n : w.bodies_near) {
        if (w.objects[n.index].what != ads::kind::rock || w.objects[n.index].life_end < 1e9) continue;
        ++rocks;
        auto stack = ads::object_stack(w, n.index, o, false);
        ASSERT_EQ(stack.size(), 21u);
        math::shift_matrix rel = ship_inverse * n.frame;
        for (std::size_t k = 0; k < stack.size(); ++k) {
            const ads::stack_copy& c = stack[k];
            if (k > 0) {
                EXPECT_NEAR(c.proper_time - stack[k - 1].proper_time, 0.1, 1e-12);
            }
            math::shift_point e = math::worldline_event(rel, math::shift::of(c.proper_time));
            if (!c.centre) {
                // Reached by no geodesic: spacelike (|x3| > 1) and not on the sheet of the present.
                math::vec4 x = math::wrapped(e);
                EXPECT_TRUE(std::fabs(x[3]) > 1 && (x[3] < 0 || e.h.half_turns != 0)) << k;
                ++unreachable;
                continue;
            }
            math::vec4 want = math::wrapped(e), got = math::wrapped(math::ads_exp(*c.centre));
            for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], 1e-9);
            double q = c.centre->t * c.centre->t - c.centre->x * c.centre->x - c.centre->y * c.centre->y;
            if (q > 0 && std::fabs(e.h.value()) < pi) {
                EXPECT_NEAR(std::sqrt(q), std::acos(want[3]), 1e-9);
            }
            if (q < 0) {
                EXPECT_NEAR(std::sqrt(-q), std::acosh(want[3]), 1e-9);
            }
            ++checked;
        }
        // The middle copy is the present: on the slice, t = 0.
        EXPECT_NEAR(stack[10].centre->t, 0, 1e-9);
    }
    EXPECT_EQ(checked + unreachable, rocks * 21);
    EXPECT_GT(checked, 80);
}

// From the ship's eye an event (x, y, t) of the future is seen at (x/t, y/t) times the focal
// length: the timelike ones inside the unit circle.
TEST(SpacetimeAds, ShipEyeIsTheCentralProjectionOfTheLog)
{
    ads::world w;
    fixed_scene(w);
    spacetime::options o;
    auto cam = spacetime::make_camera(spacetime::eye::ship, 640, 480);
    int inside = 0, seen = 0;
    for (const ads::world::near_body& n : w.bodies_near)
        for (const ads::stack_copy& c : ads::object_stack(w, n.index, o, false)) {
            auto s = cam.project(spacetime::point_of(*c.centre));
            if (c.centre->t <= cam.near) {
                EXPECT_FALSE(s);
                continue;
            }
            ASSERT_TRUE(s);
            ++seen;
            EXPECT_NEAR(s->x, 320 + 216 * c.centre->x / c.centre->t, 1e-9);
            EXPECT_NEAR(s->y, 240 - 216 * c.centre->y / c.centre->t, 1e-9);
            bool timelike = c.centre->t * c.centre->t > c.centre->x * c.centre->x + c.centre->y * c.centre->y;
            bool in_circle = std::hypot(s->x - 320, s->y - 240) < 216;
            EXPECT_EQ(timelike, in_circle);
            inside += in_circle;
        }
    EXPECT_GT(seen, 50);
    EXPECT_GT(inside, 10);
}

// A boost of the ship moves the map's rest direction off the centre of the Klein disk by
// tanh(rapidity), in the direction opposite to the thrust.
TEST(SpacetimeAds, ThrustMovesTheRestFrameAsAKleinIsometry)
{
    ads::world w;
    ads_test::start(w, {}, 1);
    math::tangent u0 = ads::map_rest_direction(w);
    EXPECT_NEAR(u0.t, 1, 1e-12);
    w.ship.at = w.ship.at * math::lift(math::boost(0, 2, 0.8));
    math::tangent u = ads::map_rest_direction(w);
    EXPECT_NEAR(u.x / u.t, -std::tanh(0.8), 1e-12);
    EXPECT_NEAR(u.y / u.t, 0, 1e-12);
    EXPECT_NEAR(u.t * u.t - u.x * u.x - u.y * u.y, 1, 1e-12);
}

// The wall tiles are drawn as blocks: the frame differs from one without walls.
TEST(SpacetimeAds, WallsAreDrawnAsBlocks)
{
    ads::world w;
    fixed_scene(w);
    ASSERT_GE(w.walls_near.size(), 2u);
    spacetime::options o;
    o.camera = spacetime::eye::outside;
    render::canvas with(320, 240), without(320, 240);
    render::painter p(with.view()), q(without.view());
    ads::draw_spacetime(p, w, o, false);
    w.walls_near.clear();
    ads::draw_spacetime(q, w, o, false);
    int differ = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) differ += with.row(y)[x] != without.row(y)[x];
    EXPECT_GT(differ, 500);
}

TEST(SpacetimeAds, GoldenFrames)
{
    ads::world w;
    fixed_scene(w);
    spacetime::options o;
    render::canvas c(640, 480);
    render::painter p(c.view());
    ads::draw_spacetime(p, w, o, false);
    spacetime_test::compare_with_golden(c, "spacetime_ads_eye");
    o.camera = spacetime::eye::outside;
    ads::draw_spacetime(p, w, o, false);
    spacetime_test::compare_with_golden(c, "spacetime_ads_outside");
    ads::draw_spacetime(p, w, o, true);
    spacetime_test::compare_with_golden(c, "spacetime_ads_dual");
}

// Another viewer (the paused camera, a watched object): with the ship's own frame the picture is
// the ship's; with a boosted frame the rest frame moves off the centre and the picture changes.
TEST(SpacetimeAds, AnyViewerFrame)
{
    ads::world w;
    fixed_scene(w);
    spacetime::options o;
    render::canvas a(320, 240), b(320, 240), c(320, 240);
    render::painter pa(a.view()), pb(b.view()), pc(c.view());
    ads::draw_spacetime(pa, w, o, false);
    ads::draw_spacetime(pb, w, o, false, w.ship.at, true);
    math::shift_matrix boosted = w.ship.at * math::lift(math::boost(1, 2, 0.5));
    ads::draw_spacetime(pc, w, o, false, boosted, false);
    int same = 0, differ = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) same += a.row(y)[x] == b.row(y)[x], differ += a.row(y)[x] != c.row(y)[x];
    EXPECT_EQ(same, 320 * 240);
    EXPECT_GT(differ, 1000);
    math::tangent u = ads::map_rest_direction(boosted);
    EXPECT_NEAR(u.y / u.t, -std::tanh(0.5), 1e-12);
}

// The ship's past is drawn as a stack of outlines from its recorded worldline: without the
// record the picture loses them; with no copies asked for, the record changes nothing.
TEST(SpacetimeAds, TheShipsHistoryIsAStackOfOutlines)
{
    ads::world w;
    fixed_scene(w);
    input::tick_command none;
    for (int i = 0; i < 600; ++i) ads::step(w, none);
    ads::world forgotten = w;
    forgotten.history.clear();
    spacetime::options o;
    o.camera = spacetime::eye::outside;
    render::canvas with(640, 480), without(640, 480);
    render::painter pw(with.view()), po(without.view());
    auto differing = [&] {
        std::size_t n = 0;
        for (int y = 0; y < 480; ++y)
            for (int x = 0; x < 640; ++x) n += with.row(y)[x] != without.row(y)[x];
        return n;
    };
    ads::draw_spacetime(pw, w, o, false);
    ads::draw_spacetime(po, forgotten, o, false);
    EXPECT_GT(differing(), 200u);
    o.copies = 0;
    ads::draw_spacetime(pw, w, o, false);
    ads::draw_spacetime(po, forgotten, o, false);
    EXPECT_EQ(differing(), 0u);
}
