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
    auto ghost = find_ghost(w, g->parameters(), g->eye(), slice::present);
    ASSERT_TRUE(ghost);
    EXPECT_NEAR(ghost->ship_time, ship_time - 120 * g->parameters().tick_time(), 1e-9);
    // Boosted and moved sideways the camera still finds one crossing.
    for (int t = 0; t < 60; ++t) {
        input::tick_command c;
        c.stick_x = 32767;
        c.buttons = t < 30 ? input::bit(input::action::fire) : 0u;
        g->step(c);
    }
    EXPECT_TRUE(find_ghost(w, g->parameters(), g->eye(), slice::present));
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
