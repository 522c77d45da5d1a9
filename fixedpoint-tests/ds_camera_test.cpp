// dS views from an explicit observer: light-cone slices, the paused camera and its ghosts, and
// views that never change the simulation.
#include <gtest/gtest.h>

#include <cmath>

#include "ds/draw.h"
#include "ds/game.h"
#include "ds/view.h"
#include "render/canvas.h"
#include "shell/game_settings.h"

using namespace ds;

namespace {

std::unique_ptr<game> new_game(std::uint64_t seed, shell::settings* out = nullptr)
{
    shell::settings s;
    shell::define_game_settings(s);
    auto g = std::make_unique<game>();
    g->reset(s, seed);
    if (out) *out = s;
    return g;
}

input::tick_command press(input::action a)
{
    input::tick_command c;
    c.buttons = input::bit(a);
    return c;
}

}  // namespace

// An object at rest beside the observer at distance d (its worldline R_13(d) L^t O): the past
// cone meets it where cos d cosh t = 1, t < 0, the future cone at t > 0, and both are carried
// to the sphere at the present position (sin d, 0, cos d).
TEST(DsCamera, LightConesMeetARestingObjectAtTheLightTravelTime)
{
    for (double d : {0.1, 0.5, 1.2}) {
        worldline w = worldline_of(math::rotation(0, 2, d));
        auto now = meet(w, slice::present), past = meet(w, slice::past), future = meet(w, slice::future);
        ASSERT_TRUE(now && past && future);
        EXPECT_NEAR(now->t, 0, 1e-15);
        EXPECT_NEAR(past->t, -std::acosh(1 / std::cos(d)), 1e-9);
        EXPECT_NEAR(future->t, std::acosh(1 / std::cos(d)), 1e-9);
        for (const auto& m : {*past, *future}) {
            EXPECT_NEAR(m.event[0], std::sin(d), 1e-12);
            EXPECT_NEAR(m.event[1], 0, 1e-12);
            EXPECT_NEAR(m.event[2], std::cos(d), 1e-12);
        }
    }
    // Beyond the horizon of O there is no past light cone: a receding object whose light will
    // never reach O. R_13(2) is farther than pi/2: the present slice still meets it.
    worldline far = worldline_of(math::rotation(0, 2, 2.0));
    EXPECT_TRUE(meet(far, slice::present));
    EXPECT_FALSE(meet(far, slice::past));
}

// The view key cycles present -> past -> future -> present, and the frames differ; drawing in
// any view, with labels, and with a moved camera, never changes the simulation.
TEST(DsCamera, ViewsNeverChangeTheSimulation)
{
    auto plain = new_game(21), viewed = new_game(21);
    viewed->view().labels = true;
    render::canvas frame(320, 240);
    render::painter p(frame.view());
    int crashes = 0;
    for (int t = 0; t < 1500; ++t) {
        input::tick_command c;
        c.stick_x = static_cast<std::int16_t>((t / 200) % 2 ? 15000 : -15000);
        c.buttons = (t % 50 == 0 ? input::bit(input::action::fire) : 0u);
        input::tick_command v = c;
        if (t % 300 == 0) v.buttons |= input::bit(input::action::view);
        plain->step(c);
        viewed->step(v);
        if (t % 13 == 0) viewed->draw(p);
        if (t % 500 == 250) {
            viewed->move_camera({0.3, 0.2, 0, 0.1, 0});
            viewed->draw(p);
            viewed->follow_player();
        }
        ASSERT_EQ(plain->state_hash(), viewed->state_hash()) << t;
        crashes = static_cast<int>(plain->state().crashes);
    }
    EXPECT_GT(crashes + plain->state().shots, 0);  // something happened in the run
    EXPECT_EQ(plain->state().last_crash_time, viewed->state().last_crash_time);

    auto g = new_game(3);
    std::vector<std::uint64_t> sums;
    for (int k = 0; k < 4; ++k) {
        g->draw(p);
        std::uint64_t sum = 0;
        for (int y = 0; y < 240; ++y)
            for (int x = 0; x < 320; ++x) sum = sum * 31 + frame.row(y)[x];
        sums.push_back(sum);
        if (k == 3) break;
        g->step(press(input::action::view));
        g->step({});
    }
    EXPECT_NE(sums[0], sums[1]);
    EXPECT_NE(sums[1], sums[2]);
    EXPECT_NE(sums[2], sums[3]);
    EXPECT_EQ(g->view().which, slice::present);  // three presses: back to the present
}

// The paused camera: the projection action freezes the simulation and the controls move the
// camera; the ship's ghost is where its recorded worldline meets the camera's slice, with the
// ship's proper time there.
TEST(DsCamera, PausedCameraFreezesTheGameAndShowsTheGhost)
{
    shell::settings s;
    auto g = new_game(5, &s);
    ASSERT_EQ(s.set("ds.waves", "off"), "");
    g->reset(s, 5);
    for (int t = 0; t < 600; ++t) g->step({});
    const world& w = g->state();
    double ship_time = w.ship_time;
    std::uint64_t before = g->state_hash();
    g->step(press(input::action::projection));
    EXPECT_TRUE(g->looking());
    // Camera back in its own time by 120 ticks' worth (rotate_left), ship frozen.
    for (int t = 0; t < 120; ++t) g->step(press(input::action::rotate_left));
    EXPECT_EQ(w.ship_time, ship_time);
    EXPECT_FALSE(g->follows_player());
    // The ship coasted on one geodesic, so the camera that went back along it sees the ghost
    // 120 ticks earlier in the ship's proper time.
    auto ghost = find_ghost(w, g->eye(), slice::present);
    ASSERT_TRUE(ghost);
    EXPECT_NEAR(ghost->ship_time, ship_time - 120 * g->parameters().tick_time(), 1e-9);
    // Boosted and moved sideways the camera still finds one crossing.
    for (int t = 0; t < 60; ++t) {
        input::tick_command c;
        c.stick_x = 32767;
        c.buttons = t < 30 ? input::bit(input::action::fire) : 0u;
        g->step(c);
    }
    EXPECT_TRUE(find_ghost(w, g->eye(), slice::present));
    EXPECT_EQ(w.ship_time, ship_time);
    EXPECT_EQ(w.shots, 0);  // fire moved the camera, it fired nothing
    g->step({});
    g->step(press(input::action::projection));
    EXPECT_FALSE(g->looking());
    EXPECT_TRUE(g->follows_player());
    g->step({});
    EXPECT_GT(w.ship_time, ship_time);
    EXPECT_NE(g->state_hash(), before);
}

// A coasting ship in the waves: its crashes come at the same proper times (1e-9) at 30, 120
// and 240 ticks per second, and drawing every 5th tick in the present, past or future view
// changes none of them.
TEST(DsCamera, CrashesTheSameInEveryViewAtEveryTickRate)
{
    std::vector<double> reference;
    for (int rate : {30, 120, 240})
        for (int view = 0; view < slice_count; ++view) {
            shell::settings s;
            shell::define_game_settings(s);
            ASSERT_EQ(s.set("game.tick_rate", std::to_string(rate)), "");
            ASSERT_EQ(s.set("ds.max_hp", "100"), "");
            game g;
            g.reset(s, 11);
            for (int k = 0; k < view; ++k) g.next_view();
            render::canvas frame(96, 72);
            render::painter p(frame.view());
            std::vector<double> crashes;
            std::int64_t seen = 0;
            for (int t = 0; t < 8 * rate && !g.over(); ++t) {
                g.step({});
                if (t % 5 == 0) g.draw(p);
                if (g.state().crashes != seen) crashes.push_back(g.state().last_crash_time), seen = g.state().crashes;
            }
            if (reference.empty()) {
                reference = crashes;
                ASSERT_GE(reference.size(), 2u);  // the waves reach the ship
                continue;
            }
            ASSERT_EQ(crashes.size(), reference.size()) << rate << " " << view;
            for (std::size_t i = 0; i < crashes.size(); ++i) EXPECT_NEAR(crashes[i], reference[i], 1e-9) << rate << " " << view;
        }
}

// The light-cone circle of the paused view: light from the ship's event, seen on the slice of
// a camera that went on along the ship's worldline by s, is at distance atan(sinh s) all round
// (the null line e2 + t (1, 0, 0, 1) meets that slice at t = tanh s); a camera gone back sees
// the circle of the light that will arrive, on the other side of the event.
TEST(DsCamera, LightCircleIsWhereTheShipsLightHasGone)
{
    for (double s : {0.3, 1.0}) {
        auto front = light_circle(math::ds_time(-s), 90);
        ASSERT_TRUE(front);
        EXPECT_TRUE(front->future);
        for (const math::vec4& x : front->points) {
            EXPECT_NEAR(std::atan2(std::hypot(x[0], x[1]), x[2]), std::atan(std::sinh(s)), 1e-12);
            EXPECT_NEAR(x[0] * x[0] + x[1] * x[1] + x[2] * x[2], 1, 1e-12);
        }
    }
    auto back = light_circle(math::ds_time(0.5), 90);
    ASSERT_TRUE(back);
    EXPECT_FALSE(back->future);
}

// The history covers the whole game, as the reference's: a ship riding with the star coasts
// 30,000 ticks (250 s at 120 ticks/s, beyond the 24,000 ticks kept before), and an observer
// placed at the ship's own event of any earlier tick, the second included, finds the ghost
// there at that tick's proper time. Coasting costs one state per unit of proper time; each
// tick of thrust adds one.
TEST(DsCamera, GhostsCoverTheWholeGameAtOneStatePerCoastingUnit)
{
    params p;
    p.waves = false;
    p.start_offset = 0;  // on the star's own geodesic: it never drifts out of reach
    p.max_oxygen = 1e9;
    world w = new_world(p, 9);
    w.objects.clear();
    w.pickup_cursor = 1e9;
    struct seen_at {
        math::ds_frame frame;
        double ship_time;
    };
    std::vector<seen_at> marks;
    const int ticks = 30000;
    for (int t = 0; t < ticks; ++t) {
        if (t == 1 || t == 777 || t == 5000 || t == 29000) marks.push_back({w.ship, w.ship_time});
        step(w, p, {});
    }
    ASSERT_TRUE(w.reason.empty());
    double dt = p.tick_time();
    EXPECT_LE(w.history.size(), static_cast<std::size_t>(std::ceil(ticks * dt / segment_length)) + 1);
    EXPECT_GE(w.history.size(), static_cast<std::size_t>(ticks * dt / segment_length));
    for (const seen_at& m : marks) {
        auto g = find_ghost(w, {m.frame, false}, slice::present);
        ASSERT_TRUE(g) << m.ship_time;
        EXPECT_NEAR(g->ship_time, m.ship_time, 1e-9);
        for (int i = 0; i < 4; ++i)  // the observer is the ship at that event
            for (int j = 0; j < 4; ++j) EXPECT_NEAR(g->seen[i][j], i == j ? 1 : 0, 1e-9) << i << j;
    }
    std::size_t states = w.history.size();
    for (int t = 0; t < 50; ++t) step(w, p, {0.3, 0, false});
    EXPECT_EQ(w.history.size(), states + 50);
    // Coasting after the last boost continues its state's geodesic, up to a unit of proper time.
    for (int t = 0; t < 300; ++t) step(w, p, {});
    EXPECT_EQ(w.history.size(), states + 50);
    EXPECT_NEAR(w.history.back().duration, 301 * dt, 1e-12);
    for (int t = 0; t < 300; ++t) step(w, p, {});
    EXPECT_EQ(w.history.size(), states + 51);
}
