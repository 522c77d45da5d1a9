// The paused camera (and a replay's free camera) beyond the ship's neighbourhood: it
// sees the tiles the map already holds out there, found through known links only, and drawing
// them never makes a tile or changes the simulation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <deque>
#include <string>
#include <unordered_map>

#include "ads/draw_scene.h"
#include "ads/game.h"
#include "ads_support.h"
#include "render/canvas.h"
#include "../platform/png.h"
#include "tiling/frames.h"

namespace {

using input::action;

struct found_tile {
    tiling::tile_id tile = -1;
    math::shift_matrix frame;  // relative to the ship's tile
};

// A filled tile without a wall `want` steps from the ship's tile (by known links), with its
// frame composed along the way.
found_tile filled_tile_at_steps(const ads::world& w, int want)
{
    std::unordered_map<tiling::tile_id, int> steps{{w.ship.tile, 0}};
    std::deque<std::pair<tiling::tile_id, math::shift_matrix>> queue{{w.ship.tile, {}}};
    while (!queue.empty()) {
        auto [t, f] = queue.front();
        queue.pop_front();
        int d = steps[t];
        const ads::tile_state& st = ads::tile_at(w, t);
        if (d == want && st.generated && st.kind == ads::wall::none) return {t, f};
        if (d == want) continue;
        for (int e = 0; e < tiling::sides; ++e) {
            auto link = w.tiles.known_neighbour(t, e);
            if (link.tile < 0 || !steps.emplace(link.tile, d + 1).second) continue;
            math::shift_matrix a = tiling::edge_transform(e, link.back);
            a.h = a.h + tiling::level_shift(link.level);
            queue.push_back({link.tile, f * a});
        }
    }
    return {};
}

std::uint32_t land_fill(ads::land l)
{
    switch (l) {
    case ads::land::asteroid_field: return 0x303010;
    case ads::land::war_zone: return 0x301010;
    case ads::land::gate_zone: return 0x103010;
    case ads::land::space_roads: break;
    }
    return 0x101030;
}

TEST(AdsViewBeyond, ACameraSixStepsAwayDrawsTheTilesThere)
{
    ads::game g;
    g.reset(ads_test::game_settings({{"ads.rock_density", "0"}}), 3);
    // A run out across the map: thrust for a second, then coast on, filling tiles on the way.
    for (int t = 0; t < 1200; ++t) g.step(t < 120 ? ads_test::command({action::thrust_up}) : input::tick_command{});
    const ads::world& w = g.state();
    found_tile far = filled_tile_at_steps(w, 6);
    ASSERT_GE(far.tile, 0) << "no filled tile 6 steps from the ship";
    ASSERT_EQ(ads::near_frame(w, far.tile), nullptr);  // beyond the simulated tiles

    std::uint64_t hash = g.state_hash();
    std::size_t tiles = w.tiles.size(), states = w.tile_info.size();
    ads::beyond_tiles beyond;
    ads::find_tiles_beyond(w, far.frame, beyond);
    ASSERT_TRUE(beyond.index.count(far.tile)) << "the camera's own tile";
    for (const tiling::placed_tile& p : beyond.tiles) EXPECT_EQ(ads::near_frame(w, p.tile), nullptr);
    EXPECT_GT(beyond.tiles.size(), 100u);
    // The frame found by the walk is the one composed along the breadth-first path.
    const math::shift_matrix& walked = beyond.tiles[beyond.index.at(far.tile)].frame;
    math::mat4 a = math::wrapped(walked), b = math::wrapped(far.frame);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[r][c], b[r][c], 1e-9);

    // The camera at that tile's centre sees it filled around the middle of the screen.
    render::canvas c(320, 240);
    render::painter p(c.view());
    ads::observer eye{w.ship.tile, far.frame, 0};
    ads::view_stats st = ads::draw_view(p, w, g.view(), eye, {false, false, false, false, {}, "the camera", true});
    EXPECT_GT(st.tiles, 100u);
    std::uint32_t fill = land_fill(ads::tile_at(w, far.tile).where);
    int inside = 0;
    for (int y = 110; y < 130; ++y)
        for (int x = 150; x < 170; ++x) inside += c.row(y)[x] == fill;
    EXPECT_GT(inside, 300) << "the camera's tile is not drawn around the centre";
    if (const char* dir = std::getenv("ADS_FRAMES_DIR")) {
        std::string error;
        EXPECT_TRUE(platform::write_png(std::string(dir) + "/ads_camera_beyond.png", c.view(), error)) << error;
    }

    // Nothing made, nothing changed.
    EXPECT_EQ(w.tiles.size(), tiles);
    EXPECT_EQ(w.tile_info.size(), states);
    EXPECT_EQ(g.state_hash(), hash);
}

// The paused camera flown out through the game's own controls ends up drawing tiles beyond the
// ship's neighbourhood too, and the game goes on as if it had never flown.
TEST(AdsViewBeyond, ThePausedCameraFlownOutSeesBeyondTheShip)
{
    ads::game g, twin;
    for (ads::game* x : {&g, &twin}) {
        x->reset(ads_test::game_settings({{"ads.rock_density", "1"}}), 3);
        for (int t = 0; t < 1200; ++t) x->step(t < 120 ? ads_test::command({action::thrust_up}) : input::tick_command{});
    }
    std::size_t tiles = g.state().tiles.size();
    // Fly the camera along its slice (fire held: translate) for a while.
    for (int t = 0; t < 2400; ++t) g.camera_tick(ads_test::command({action::thrust_down, action::fire}));
    ASSERT_TRUE(g.free_camera().active());
    ads::beyond_tiles beyond;
    const ads::observer& eye = g.free_camera().eye();
    ads::find_tiles_beyond(g.state(), *ads::near_frame(g.state(), eye.tile) * eye.frame, beyond);
    EXPECT_GT(beyond.tiles.size(), 50u);
    render::canvas c(320, 240);
    render::painter p(c.view());
    g.draw(p);
    EXPECT_EQ(g.state().tiles.size(), tiles);
    g.camera_end();
    for (int t = 0; t < 200; ++t) g.step({}), twin.step({});
    EXPECT_EQ(g.state_hash(), twin.state_hash());
}

}  // namespace
