// The AdS game through the shell's interface: determinism, drawing that never changes the
// simulation, and frames that show the map.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

#include "ads/game.h"
#include "ads_support.h"
#include "../platform/png.h"
#include "render/canvas.h"

namespace {

using input::action;

// A scripted minute of play: turning thrust, bursts of fire, view keys pressed now and then.
input::tick_command scripted(int t, bool press_views)
{
    input::tick_command c;
    double a = 0.002 * t;
    if ((t / 60) % 4 == 0) {
        c.stick_x = static_cast<std::int16_t>(32767 * 0.8 * std::cos(a));
        c.stick_y = static_cast<std::int16_t>(32767 * 0.8 * std::sin(a));
    }
    if (t % 45 < 2) c.buttons |= input::bit(action::fire);
    if (press_views && t % 97 == 0) c.buttons |= input::bit(action::projection) | input::bit(action::view);
    return c;
}

struct run {
    std::vector<std::uint64_t> hashes;
    std::vector<ads::event> events;
};

// Runs `ticks` ticks, drawing a frame every `draw_every` ticks (0: never).
run play(std::uint64_t seed, int ticks, int draw_every, bool press_views)
{
    // A small draw budget keeps the test fast; drawing still reads every object near the ship.
    auto settings = ads_test::game_settings({{"ads.rock_density", "1.5"}, {"view.draw_per_frame", "30"},
                                             {"view.draw_per_frame_equal", "0"}});
    ads::game g;
    g.reset(settings, seed);
    render::canvas frame(160, 120);
    render::painter p(frame.view());
    run r;
    for (int t = 0; t < ticks; ++t) {
        g.step(scripted(t, press_views));
        if (draw_every > 0 && t % draw_every == 0) g.draw(p);
        if (t % 60 == 0) r.hashes.push_back(g.state_hash());
    }
    r.hashes.push_back(g.state_hash());
    r.events = g.state().events;
    return r;
}

void expect_same_events(const run& a, const run& b)
{
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
        EXPECT_EQ(a.events[i].a, b.events[i].a);
        EXPECT_EQ(a.events[i].b, b.events[i].b);
        EXPECT_EQ(a.events[i].time_a, b.events[i].time_a);
        EXPECT_EQ(a.events[i].time_b, b.events[i].time_b);
    }
}

TEST(AdsGame, ASeededScriptedRunIsBitIdenticalTwice)
{
    run a = play(11, 1500, 0, false), b = play(11, 1500, 0, false), c = play(12, 1500, 0, false);
    EXPECT_EQ(a.hashes, b.hashes);
    expect_same_events(a, b);
    EXPECT_NE(a.hashes.back(), c.hashes.back());
    EXPECT_FALSE(a.events.empty());  // the script does hit rocks (or crash): collisions are compared
}

// Drawing at the rate of a 30, 60 or 240 Hz display (every 4th, 2nd, or every tick at 120
// ticks per second), or never, and switching views, leaves the same simulation.
TEST(AdsGame, TheSameCollisionsWhateverTheDrawRateAndView)
{
    run never = play(21, 240, 0, false);
    ASSERT_FALSE(never.events.empty());
    for (int every : {1, 2, 4}) {
        run drawn = play(21, 240, every, every == 2);
        EXPECT_EQ(drawn.hashes, never.hashes) << every;
        expect_same_events(drawn, never);
    }
}

// Ten minutes of play at 60 ticks per second (36000 ticks) from a seed and a script that
// thrusts, turns and fires: the same hashes all along, twice; the game really went places.
TEST(AdsGame, ATenMinuteHeadlessGameIsBitIdenticalTwice)
{
    auto once = [](std::vector<std::uint64_t>& hashes) {
        ads::game g;
        g.reset(ads_test::game_settings({{"game.tick_rate", "60"}}), 2026);
        for (int t = 0; t < 36000; ++t) {
            input::tick_command c;
            int phase = (t / 90) % 8;
            if (phase < 2) c.buttons |= input::bit(phase == 0 ? action::thrust_up : action::thrust_left);
            if (phase == 4) c.stick_x = 20000, c.stick_y = -12000;
            if (t % 40 < 2) c.buttons |= input::bit(action::fire);
            g.step(c);
            if (t % 600 == 0) hashes.push_back(g.state_hash());
        }
        hashes.push_back(g.state_hash());
        const ads::world& w = g.state();
        std::printf("10 minutes: %zu events, %lld tiles filled, %zu objects, ship at tile distance %d, %s\n",
                    w.events.size(), static_cast<long long>(w.tiles_filled), w.objects.size(),
                    w.tiles.distance(w.ship.tile), w.game_over ? w.reason.c_str() : "still playing");
        return std::pair{w.events.size(), w.tiles_filled};
    };
    std::vector<std::uint64_t> a, b;
    auto ra = once(a);
    auto rb = once(b);
    EXPECT_EQ(a, b);
    EXPECT_EQ(ra, rb);
    EXPECT_GT(ra.first, 5u);
    EXPECT_GT(ra.second, 200);
}

TEST(AdsGame, TraceRecordReportsTheShip)
{
    auto g = ads::make_game();
    g->reset(ads_test::game_settings(), 3);
    for (int t = 0; t < 120; ++t) g->step({});
    shell::trace_record r;
    g->trace(r);
    EXPECT_EQ(r.game, "ads");
    EXPECT_NEAR(r.ship_pt, 120 * (2 * std::numbers::pi / 10) / 120, 1e-12);
    EXPECT_NEAR(r.oxygen, 20 * 2 * std::numbers::pi - r.ship_pt, 1e-12);
    EXPECT_EQ(r.score.size(), 3u);
    ASSERT_TRUE(r.tile.has_value());
    EXPECT_EQ(*r.tile, "o");
    EXPECT_FALSE(r.game_over);
}

std::size_t pixels_of(const render::canvas& c, std::uint32_t rgb)
{
    std::size_t n = 0;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) n += c.row(y)[x] == rgb;
    return n;
}

std::size_t colours_in(const render::canvas& c)
{
    std::set<std::uint32_t> seen;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) seen.insert(c.row(y)[x]);
    return seen.size();
}

// A frame shows the tiles (fills and outlines), rocks and the HUD; the Klein frame differs.
// Set ADS_FRAMES_DIR to keep the two frames as PNG files.
TEST(AdsGame, FramesShowTheMapInBothProjections)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"ads.rock_density", "1"}}), 4);
    // The ship at rest fires once and coasts: the missile is on its way out.
    for (int t = 0; t < 40; ++t) g.step(t == 10 ? ads_test::command({action::fire}) : input::tick_command{});
    render::canvas poincare(640, 480), klein(640, 480);
    render::painter pp(poincare.view()), pk(klein.view());
    g.draw(pp);
    g.view().model = ads::projection::klein;
    g.draw(pk);
    const std::uint32_t roads_fill = 0x101030;
    EXPECT_GT(pixels_of(poincare, roads_fill), 20000u);  // the start region's tiles
    EXPECT_GT(colours_in(poincare), 50u);                // outlines, other lands, rocks, HUD, anti-aliasing
    std::size_t differing = 0;
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 640; ++x) differing += poincare.row(y)[x] != klein.row(y)[x];
    EXPECT_GT(differing, 10000u);
    // At rest on the tiles the Klein view shows the origin tile as a regular heptagon.
    math::shift_matrix ship_inverse = math::inverse(g.state().ship.at);
    std::vector<double> radii;
    for (const math::vec4& corner : ads::tile_corners()) {
        auto [u, v] = ads::disk_point(ads::tile_point_on_slice(ship_inverse, math::shift_matrix{}, corner), ads::projection::klein);
        radii.push_back(std::hypot(u, v));
    }
    for (double r : radii) EXPECT_NEAR(r, std::tanh(std::acosh(1 / std::tan(std::numbers::pi / 7) / std::sqrt(3.0)) / 2), 1e-9);
    if (const char* dir = std::getenv("ADS_FRAMES_DIR")) {
        std::string error;
        EXPECT_TRUE(platform::write_png(std::string(dir) + "/ads_poincare.png", poincare.view(), error)) << error;
        EXPECT_TRUE(platform::write_png(std::string(dir) + "/ads_klein.png", klein.view(), error)) << error;
    }
}

}  // namespace
