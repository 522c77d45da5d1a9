// The dS spacetime view and the H^3 dual view: stacks against the log map, the {4,3,5}
// honeycomb's geometry, the dual camera, and golden frames of a fixed seeded game.
#include <gtest/gtest.h>

#include <cmath>

#include "ds/dual_view.h"
#include "ds/game.h"
#include "math/ds.h"
#include "shell/game_settings.h"
#include "spacetime/honeycomb.h"
#include "spacetime_support.h"

namespace {

double h3_distance(const math::vec4& a, const math::vec4& b) { return std::acosh(-math::inner(math::ds_signature, a, b)); }

bool near_point(const math::vec4& a, const math::vec4& b)
{
    for (int i = 0; i < 4; ++i)
        if (std::fabs(a[i] - b[i]) > 1e-8 * std::fmax(1, std::fabs(b[i]))) return false;
    return true;
}

ds::game seeded_game(int ticks)
{
    shell::settings s;
    shell::define_game_settings(s);
    ds::game g;
    g.reset(s, 7);
    input::tick_command c;
    for (int i = 0; i < ticks; ++i) {
        c.stick_x = i < 60 ? 12000 : 0;
        g.step(c);
    }
    return g;
}

}  // namespace

// Every edge of {4,3,5} has the same length, and twelve edges meet at each vertex (its vertex
// figure is the icosahedron {3,5}): checked at the eight vertices of the central cube.
TEST(SpacetimeDs, HoneycombEdgesAndVertexFigure)
{
    const auto& h = spacetime::honeycomb::around_origin();
    ASSERT_GT(h.edges.size(), 500u);
    double length = h3_distance(h.edges[0][0], h.edges[0][1]);
    for (const auto& e : h.edges) ASSERT_NEAR(h3_distance(e[0], e[1]), length, 1e-9);
    for (int v = 0; v < 8; ++v) {
        double k[3] = {v & 1 ? h.b : -h.b, v & 2 ? h.b : -h.b, v & 4 ? h.b : -h.b};
        double n = 1 / std::sqrt(1 - 3 * h.b * h.b);
        math::vec4 corner{{k[0] * n, k[1] * n, k[2] * n, n}};
        int meeting = 0;
        for (const auto& e : h.edges) meeting += near_point(e[0], corner) || near_point(e[1], corner);
        EXPECT_EQ(meeting, 12) << v;
    }
    std::printf("{4,3,5}: %zu edges listed, edge length %.6f\n", h.edges.size(), length);
}

// The dual camera: the reduced view differs from the ship's view isometry W by a symmetry of
// the honeycomb (it maps the vertices of C0 to vertices), and puts the camera inside C0. With the
// ship at the star, ship time moves the camera along +x2 (forward) by exactly that time.
TEST(SpacetimeDs, DualViewIsTheShipsViewUpToHoneycombSymmetry)
{
    const auto& h = spacetime::honeycomb::around_origin();
    ds::game g = seeded_game(200);
    const ds::world& w = g.state();
    ASSERT_LT(w.ship.tb, 8);
    math::mat4 full = math::isometry_inverse(math::ds_signature, w.ship.T) * math::ds_time(-w.ship.tb);
    math::mat4 reduced = ds::dual_view(w.ship);
    math::mat4 symmetry = math::isometry_inverse(math::ds_signature, full) * reduced;
    math::vec4 camera = math::isometry_inverse(math::ds_signature, reduced).column(3);
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::fabs(camera[i]), h.b * camera[3] + 1e-12);
    for (int v = 0; v < 8; ++v) {
        double n = 1 / std::sqrt(1 - 3 * h.b * h.b);
        math::vec4 corner{{(v & 1 ? h.b : -h.b) * n, (v & 2 ? h.b : -h.b) * n, (v & 4 ? h.b : -h.b) * n, n}};
        math::vec4 image = symmetry * corner;
        bool found = false;
        for (const auto& e : h.edges) found |= near_point(e[0], image) || near_point(e[1], image);
        EXPECT_TRUE(found) << v;
    }
    math::mat4 at_star = math::ds_time(-1.25);  // W for a ship at the star at star time 1.25
    math::vec4 position = math::isometry_inverse(math::ds_signature, at_star).column(3);
    EXPECT_NEAR(position[2], std::sinh(1.25), 1e-12);
    EXPECT_NEAR(h3_distance(position, {{0, 0, 0, 1}}), 1.25, 1e-12);
}

// The stacks' centres are the log map of the object's events: exp takes them back; the middle
// copy lies in the present (t = 0).
TEST(SpacetimeDs, StackCentresAreTheLogMapOfTheirEvents)
{
    ds::game g = seeded_game(240);
    const ds::world& w = g.state();
    spacetime::options o;
    o.copies = 8;
    int checked = 0;
    for (const ds::object& obj : w.objects) {
        if (!ds::in_window(obj, w.ship.tb)) continue;
        math::mat4 a = ds::relative_to_ship(w, obj.T, obj.tb);
        // Objects far from the ship's star time have entries like e^{|tb - ship.tb|}; there the
        // events themselves lose their digits, so only moderate frames serve as an oracle.
        double largest = 0;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) largest = std::fmax(largest, std::fabs(a[i][j]));
        if (largest > 100) continue;
        auto stack = ds::object_stack(a, 0.1, 12, o);
        if (stack.empty()) continue;
        ASSERT_EQ(stack.size(), 17u);
        if (stack[8].centre) {
            EXPECT_NEAR(stack[8].centre->t, 0, 1e-9);
        }
        for (const ds::stack_copy& c : stack) {
            if (!c.centre) continue;
            math::vec4 want = (a * math::ds_time(c.proper_time)).column(2), got = math::ds_exp(*c.centre);
            for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], 1e-8 * std::fmax(1, std::fabs(want[i])));
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
}

TEST(SpacetimeDs, GoldenFrames)
{
    ds::game g = seeded_game(240);
    render::canvas c(640, 480);
    render::painter p(c.view());
    spacetime::options o;
    ds::draw_spacetime(p, g.state(), g.parameters(), o, g.state().ship);
    spacetime_test::compare_with_golden(c, "spacetime_ds_eye");
    o.camera = spacetime::eye::outside;
    ds::draw_spacetime(p, g.state(), g.parameters(), o, g.state().ship);
    spacetime_test::compare_with_golden(c, "spacetime_ds_outside");
    ds::draw_dual(p, g.state(), g.parameters(), {false, 0x800080FF}, g.state().ship);
    spacetime_test::compare_with_golden(c, "spacetime_ds_dual");
    ds::draw_dual(p, g.state(), g.parameters(), {true, 0x800080FF}, g.state().ship);
    spacetime_test::compare_with_golden(c, "spacetime_ds_dual_ball");
}

namespace {

std::size_t differing_pixels(const render::canvas& a, const render::canvas& b)
{
    std::size_t n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) n += a.row(y)[x] != b.row(y)[x];
    return n;
}

}  // namespace

// The ship's past is drawn as a stack of outlines from its recorded worldline: without the
// record the picture loses them (and only them: the present ship is drawn either way).
TEST(SpacetimeDs, TheShipsHistoryIsAStackOfOutlines)
{
    ds::game g = seeded_game(240);
    spacetime::options o;
    o.camera = spacetime::eye::outside;
    render::canvas with(640, 480), without(640, 480);
    render::painter pw(with.view()), po(without.view());
    ds::draw_spacetime(pw, g.state(), g.parameters(), o, g.state().ship);
    ds::world forgotten = g.state();
    forgotten.history.clear();
    ds::draw_spacetime(po, forgotten, g.parameters(), o, g.state().ship);
    EXPECT_GT(differing_pixels(with, without), 50u);
    o.copies = 0;  // no copies asked for: none drawn
    ds::draw_spacetime(pw, g.state(), g.parameters(), o, g.state().ship);
    ds::draw_spacetime(po, forgotten, g.parameters(), o, g.state().ship);
    EXPECT_EQ(differing_pixels(with, without), 0u);
}
