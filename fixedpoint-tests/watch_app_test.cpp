// The built-in games watched through the application: the pause menu's Review of a game just
// played, Tab to the first object, the picture seen by it, and the game left unchanged.
#include <gtest/gtest.h>

#include <vector>

#include "app/application.h"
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
