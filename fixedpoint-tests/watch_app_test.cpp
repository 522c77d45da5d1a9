// The built-in games watched through the application: the pause menu's Review of a game just
// played, Tab to the first object, the picture seen by it, and the game left unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "app/application.h"
#include "ads/game.h"
#include "app/games.h"
#include "host/files.h"
#include "render/canvas.h"
#include "shell/game_settings.h"

namespace {

using input::action;
using kind = shell::observer::kind;

struct reviewed_game {
    shell::settings settings;
    host::memory_files files;
    std::unique_ptr<app::application> app;

    explicit reviewed_game(const std::string& id, int menu_downs)
    {
        shell::define_game_settings(settings);
        app::app_options o;
        o.seed = 7;
        o.data_dir = "/data";
        o.games = app::built_in_game_ids();
        app = std::make_unique<app::application>(settings, files, app::built_in_games(), o);
        press(action::menu_ok);  // Play
        for (int i = 0; i < menu_downs; ++i) press(action::menu_down);
        press(action::menu_ok);  // the game
        EXPECT_EQ(app->running()->id(), id);
        for (int t = 0; t < 240; ++t) {
            input::tick_command c;
            c.stick_x = 9000;
            if (t % 60 == 0) c.buttons = input::bit(action::fire);
            app->tick(c);
        }
        press(action::pause);
        press(action::menu_down);  // Review
        press(action::menu_ok);
    }
    void press(action a)
    {
        input::tick_command c;
        c.buttons = input::bit(a);
        app->tick(c);
        app->tick({});
    }
    std::vector<std::uint32_t> picture() const
    {
        render::canvas c(320, 240);
        render::painter p(c.view());
        app->draw(p);
        std::vector<std::uint32_t> out;
        for (int y = 0; y < 240; ++y)
            for (int x = 0; x < 320; ++x) out.push_back(c.row(y)[x]);
        return out;
    }
};

void tab_to_an_object(const std::string& id, int menu_downs)
{
    reviewed_game g(id, menu_downs);
    ASSERT_NE(g.app->watching(), nullptr) << id;
    const shell::game& game = g.app->watching()->line->current();
    auto w = dynamic_cast<const shell::watchable*>(&game);
    ASSERT_NE(w, nullptr) << id << " is watchable";
    ASSERT_GT(w->object_count(), 0u);
    std::uint64_t hash = game.state_hash();
    auto from_ship = g.picture();
    g.press(action::projection);  // Tab
    EXPECT_EQ(g.app->watching()->seen_by.what, kind::object);
    EXPECT_EQ(g.app->watching()->seen_by.object, w->object_ids().front()) << "the lowest id first";
    EXPECT_NE(g.picture(), from_ship);
    EXPECT_EQ(g.app->watching()->line->current().state_hash(), hash);
}

TEST(AdsWatch, TabInTheReviewOfAGameRidesAnObject) { tab_to_an_object("ads", 0); }
TEST(DsWatch, TabInTheReviewOfAGameRidesTheStar) { tab_to_an_object("ds", 1); }

}  // namespace

namespace {

// Riding an object that is gone by the end of the game, tick by tick to its end: the observer
// still names it, and the picture stays at the last event of it that was seen.
TEST(WatchGone, AnObjectGoneKeepsTheCameraAtItsLastEvent)
{
    reviewed_game g("ads", 0);
    ASSERT_NE(g.app->watching(), nullptr);
    shell::timeline& line = *g.app->watching()->line;
    auto ids_now = [&] { return dynamic_cast<const shell::watchable&>(line.current()).object_ids(); };
    std::int64_t end = line.tick();
    std::vector<std::size_t> at_end = ids_now();
    const ads::world end_state = dynamic_cast<const ads::game&>(line.current()).state();
    line.seek(120);
    g.app->tick({});
    std::vector<std::size_t> earlier = ids_now();
    // One destroyed meanwhile (not one whose tile merely left the tiles simulated around the
    // ship: a camera there cannot be drawn, and the picture falls back to the ship's).
    std::size_t id = 0;
    bool found = false;
    for (std::size_t k : earlier) {
        const ads::object& o = end_state.objects[k];
        if (!std::binary_search(at_end.begin(), at_end.end(), k) && o.life_end < ads::forever &&
            ads::near_frame(end_state, o.where.tile))
            id = k, found = true;
    }
    ASSERT_TRUE(found) << "an object rideable at tick 120 and destroyed by the end";
    for (int i = 0; i < 200 && g.app->watching()->seen_by.object != id; ++i) g.press(action::projection);
    ASSERT_EQ(g.app->watching()->seen_by.what, kind::object);
    ASSERT_EQ(g.app->watching()->seen_by.object, id);
    std::string name = g.app->watching()->seen_name;
    EXPECT_NE(name.find(std::to_string(id)), std::string::npos) << name;
    while (line.tick() < end) {
        line.forward();
        g.app->tick({});
    }
    std::vector<std::size_t> now = ids_now();
    ASSERT_FALSE(std::binary_search(now.begin(), now.end(), id));
    EXPECT_EQ(g.app->watching()->seen_by.object, id) << "still the same object";
    EXPECT_EQ(g.app->watching()->seen_name, name);
    ASSERT_NE(g.app->watching()->last_seen, nullptr);
    // The picture is the world seen from that held camera (under the replay's own lines).
    const auto& w = dynamic_cast<const shell::watchable&>(line.current());
    render::canvas held(320, 240), ship(320, 240);
    render::painter ph(held.view()), ps(ship.view());
    ph.clear(shell::frame_background), ps.clear(shell::frame_background);  // as the app clears behind each present
    w.draw_from(ph, {kind::free_camera, 0}, g.app->watching()->last_seen.get());
    dynamic_cast<const shell::drawable&>(line.current()).draw(ps);
    auto shown = g.picture();
    std::size_t like_held = 0, like_ship = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) {
            std::uint32_t px = shown[static_cast<std::size_t>(y) * 320 + x];
            like_held += px == held.row(y)[x];
            like_ship += px == ship.row(y)[x];
        }
    EXPECT_GT(like_held, shown.size() * 8 / 10);
    EXPECT_GT(like_held, like_ship) << "the held view, not the ship's";
}

}  // namespace
