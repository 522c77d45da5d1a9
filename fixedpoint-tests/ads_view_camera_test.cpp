// Observers other than the ship (the paused camera, an object), the ghosts, the light-cone
// circle and the HUD, through the game's drawable interface.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "ads/game.h"
#include "app/application.h"
#include "app/games.h"
#include "host/files.h"
#include "ads/hud.h"
#include "ads_support.h"
#include "math/crossing.h"
#include "render/canvas.h"
#include "shell/game_settings.h"

namespace {

using input::action;

std::size_t count_of(const render::canvas& c, std::uint32_t rgb)
{
    std::size_t n = 0;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) n += c.row(y)[x] == rgb;
    return n;
}

std::size_t differing(const render::canvas& a, const render::canvas& b)
{
    std::size_t n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) n += a.row(y)[x] != b.row(y)[x];
    return n;
}

// A ship that sits still and coasts for `ticks` ticks.
void coast(ads::game& g, int ticks)
{
    for (int t = 0; t < ticks; ++t) g.step({});
}

TEST(AdsViewCamera, TheShipAsAnExplicitObserverDrawsTheGamesFrame)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"ads.rock_density", "1"}}), 5);
    coast(g, 30);
    render::canvas a(320, 240), b(320, 240);
    render::painter pa(a.view()), pb(b.view());
    g.draw(pa);
    ads::draw_view(pb, g.state(), g.view(), ads::ship_observer(g.state(), g.view()), {});
    EXPECT_EQ(differing(a, b), 0u);
}

TEST(AdsViewCamera, MovingTheCameraNeverChangesTheSimulation)
{
    ads::game g;
    g.reset(ads_test::game_settings(), 6);
    coast(g, 60);
    std::uint64_t before = g.state_hash();
    for (int t = 0; t < 50; ++t) g.camera_tick(ads_test::command({action::thrust_up, action::rotate_right}));
    EXPECT_TRUE(g.free_camera().active());
    EXPECT_EQ(g.state_hash(), before);
    g.camera_end();
    EXPECT_FALSE(g.free_camera().active());
}

// The paused camera takes over from the picture on screen: under view.auto_angle that is the
// ship's turned view, so the first camera frame neither jumps nor turns.
TEST(AdsViewCamera, TheCameraStartsFromTheTurnedView)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"ads.rock_density", "0"}, {"view.auto_angle", "true"}}), 5);
    g.step(ads_test::command({action::thrust_up, action::thrust_left}));  // heading 3 pi / 4
    coast(g, 10);
    ads::observer on_screen = ads::ship_observer(g.state(), g.view());
    ads::observer unturned = ads::ship_observer(g.state());
    double turn = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) turn = std::max(turn, std::abs(on_screen.frame.T[i][j] - unturned.frame.T[i][j]));
    ASSERT_GT(turn, 0.1);  // the two differ, so the check below can tell them apart
    g.camera_tick({});
    const ads::observer& eye = g.free_camera().eye();
    EXPECT_EQ(eye.tile, on_screen.tile);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(eye.frame.T[i][j], on_screen.frame.T[i][j], 1e-12) << i << "," << j;
}

// Time moves are the camera's own clock R_34: forwards then back by as much is no move.
TEST(AdsViewCamera, TheCameraMovesInItsOwnTimeAndBack)
{
    ads::game g;
    g.reset(ads_test::game_settings(), 1);
    coast(g, 10);
    for (int t = 0; t < 90; ++t) g.camera_tick(ads_test::command({action::rotate_right}));
    const ads::observer& eye = g.free_camera().eye();
    double dt = 2 * std::numbers::pi / 10 / 120;
    EXPECT_NEAR(eye.proper_time - g.state().ship_pt, 90 * dt, 1e-12);
    // The camera's event is 90 dt later on the ship's own worldline.
    math::shift_point e = math::inverse(g.state().ship.at) * math::worldline_event(eye.frame, {});
    EXPECT_NEAR(e.h.value(), 90 * dt, 1e-12);
    EXPECT_NEAR(std::hypot(e.y[0], e.y[1]), 0, 1e-12);
    for (int t = 0; t < 90; ++t) g.camera_tick(ads_test::command({action::rotate_left}));
    // Back where it started: the ship's view on screen (turned under view.auto_angle).
    math::shift_matrix start = ads::ship_observer(g.state(), g.view()).frame;
    math::mat4 d = math::wrapped(math::inverse(start) * g.free_camera().eye().frame);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(d[i][j], i == j ? 1 : 0, 1e-12);
}

// A camera that moved forward in time by s sees on its slice the circle that light from the
// ship's event has reached: slice radius r with cosh r = 1 / cos s (a light ray from O is the
// line (t, 0, t, 1); the camera's slice is at angle s), drawn at Poincare radius tanh(r / 2).
TEST(AdsViewCamera, TheLightConeCircleIsWhereLightFromTheShipHasGot)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"ads.rock_density", "0"}}), 2);
    coast(g, 4);
    int ticks = 120;
    for (int t = 0; t < ticks; ++t) g.camera_tick(ads_test::command({action::rotate_right}));
    double s = ticks * 2 * std::numbers::pi / 10 / 120;
    double expected = std::tanh(std::acosh(1 / std::cos(s)) / 2);
    render::canvas c(480, 480);
    render::painter p(c.view());
    g.draw(p);
    double disk = 0.95 * 240, within = 0, outside = 0;
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 480; ++x) {
            if (c.row(y)[x] != 0xFF2020) continue;
            double r = std::hypot(x + 0.5 - 240, y + 0.5 - 240) / disk;
            (std::fabs(r - expected) < 2.5 / disk ? within : outside) += 1;
        }
    EXPECT_GT(within, std::numbers::pi * expected * disk);  // all round (fully covered pixels)
    EXPECT_EQ(outside, 0);
}

// The ghost: with the camera moved back in time, the ship's recorded past meets its slice at
// the ship's place (it sat still); before the recorded past began, there is no ghost.
TEST(AdsViewCamera, GhostsShowTheShipsRecordedPast)
{
    auto centre_after = [](int back) {
        ads::game g;
        g.reset(ads_test::game_settings({{"ads.rock_density", "0"}}), 3);
        coast(g, 240);
        for (int t = 0; t < back; ++t) g.camera_tick(ads_test::command({action::rotate_left}));
        render::canvas c(600, 600);
        render::painter p(c.view());
        g.draw(p);
        int grey = 0;  // the ghost's colour near the centre
        for (int y = 288; y < 312; ++y)
            for (int x = 288; x < 312; ++x) grey += c.row(y)[x] == 0x808080u;
        return grey;
    };
    EXPECT_GT(centre_after(1), 10);
    EXPECT_GT(centre_after(120), 10);
    EXPECT_EQ(centre_after(300), 0);
}

// A boosted camera sees the map Lorentz-contracted: the picture changes, the simulation not.
TEST(AdsViewCamera, ABoostedCameraSeesAnotherSlice)
{
    ads::game g;
    g.reset(ads_test::game_settings(), 4);
    coast(g, 10);
    render::canvas still(320, 240), boosted(320, 240);
    render::painter ps(still.view()), pb(boosted.view());
    g.camera_tick({});
    g.draw(ps);
    for (int t = 0; t < 60; ++t) g.camera_tick(ads_test::command({action::thrust_right}));
    g.draw(pb);
    EXPECT_GT(differing(still, boosted), 5000u);
    char boosts[32];
    std::snprintf(boosts, sizeof boosts, "boosts %.2f", 60 * 6 * 2 * std::numbers::pi / 10 * (2 * std::numbers::pi / 10 / 120));
    EXPECT_NE(g.free_camera().status({0, 0, 0, 0, 1}).find(boosts), std::string::npos) << g.free_camera().status({0, 0, 0, 0, 1});
}

// Riding a missile: the observer is the missile where it meets the ship's present slice.
TEST(AdsViewCamera, WatchingFromAMissile)
{
    ads::game g;
    g.reset(ads_test::game_settings(), 8);
    g.step(ads_test::command({action::fire}));
    coast(g, 60);
    std::int32_t missile = -1;
    for (std::size_t i = 0; i < g.state().objects.size(); ++i)
        if (g.state().objects[i].what == ads::kind::missile) missile = static_cast<std::int32_t>(i);
    ASSERT_GE(missile, 0);
    auto eye = ads::object_observer(g.state(), missile);
    ASSERT_TRUE(eye.has_value());
    const math::shift_matrix* tile = ads::near_frame(g.state(), eye->tile);
    ASSERT_NE(tile, nullptr);
    math::shift_point e = math::inverse(g.state().ship.at) * math::worldline_event(*tile * eye->frame, {});
    EXPECT_NEAR(e.h.value(), 0, 1e-9);                         // on the ship's present slice
    EXPECT_GT(std::acosh(e.y[3]), 0.05);                        // away from the ship
    // Fired at the ship's event at rest with rapidity 3: x2 = sin s cosh 3, x3 = cos s along the
    // missile, so the ship's slice at angle T meets it at tan s = tan T / cosh 3.
    double ship_time = 61 * 2 * std::numbers::pi / 10 / 120;
    EXPECT_NEAR(eye->proper_time, std::atan(std::tan(ship_time) / std::cosh(3.0)), 1e-9);
    render::canvas a(240, 240), b(240, 240);
    render::painter pa(a.view()), pb(b.view());
    g.draw(pa);
    g.watch(missile);
    g.draw(pb);
    EXPECT_GT(differing(a, b), 1000u);
    EXPECT_FALSE(ads::object_observer(g.state(), 1 << 30).has_value());
}

TEST(AdsViewCamera, TheHudScalesFrom320x240To4K)
{
    EXPECT_EQ(ads::hud_scale({nullptr, 320, 240, 320}), 1);
    EXPECT_EQ(ads::hud_scale({nullptr, 640, 480, 640}), 1);
    EXPECT_EQ(ads::hud_scale({nullptr, 1280, 720, 1280}), 2);
    EXPECT_EQ(ads::hud_scale({nullptr, 1920, 1080, 1920}), 3);
    EXPECT_EQ(ads::hud_scale({nullptr, 3840, 2160, 3840}), 6);
    ads::game g;
    g.reset(ads_test::game_settings(), 9);
    for (auto [w, h] : {std::pair{320, 240}, {3840, 2160}}) {
        render::canvas c(w, h);
        render::painter p(c.view());
        g.draw(p);
        // Each bar's full colour, in the top part of the screen.
        for (std::uint32_t rgb : {0x40C0C0u, 0xFF0000u, 0x00FF00u, 0x4060FFu}) {
            std::size_t n = 0;
            for (int y = 0; y < h / 3; ++y)
                for (int x = 0; x < w / 2; ++x) n += c.row(y)[x] == rgb;
            EXPECT_GT(n, static_cast<std::size_t>(w * h) / 2000) << w << " " << std::hex << rgb;
        }
        EXPECT_GT(count_of(c, 0xFFD500), 20u) << w;  // "Pt"
    }
}

}  // namespace

namespace {

// Through the application: in the pause menu `view` hands the controls to the game's camera,
// which moves without moving the game; `pause` gives them back to the menu.
TEST(AdsViewCamera, ThePauseMenuHandsTheControlsToTheCamera)
{
    shell::settings settings;
    shell::define_game_settings(settings);
    host::memory_files files;
    app::app_options o;
    o.seed = 5;
    o.data_dir = "/data";
    o.games = {"ads"};
    app::application a(settings, files, app::built_in_games(), o);
    auto press = [&](action act) {
        a.tick(ads_test::command({act}));
        a.tick({});
    };
    press(action::menu_ok);  // Play
    press(action::menu_ok);  // the AdS game
    ASSERT_NE(a.running(), nullptr);
    for (int t = 0; t < 20; ++t) a.tick({});
    press(action::pause);
    ASSERT_EQ(a.flow().current(), shell::screen::pause_menu);
    const auto* g = dynamic_cast<const ads::game*>(a.running());
    ASSERT_NE(g, nullptr);
    std::uint64_t hash = g->state_hash();
    press(action::view);
    for (int t = 0; t < 30; ++t) a.tick(ads_test::command({action::rotate_right}));
    ASSERT_TRUE(g->free_camera().active());
    EXPECT_GT(g->free_camera().eye().proper_time, g->state().ship_pt + 0.1);
    EXPECT_EQ(g->view().mode, ads::view_mode::present);  // the handing-over press switched nothing
    EXPECT_EQ(g->state_hash(), hash);
    press(action::pause);
    EXPECT_FALSE(g->free_camera().active());
    EXPECT_EQ(a.flow().current(), shell::screen::pause_menu);
    EXPECT_EQ(g->state_hash(), hash);
}

}  // namespace
