// The screens: title to either game and back, the pause menu, game over
// with and without name entry, help pages, and the kiosk's reduced menus.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "shell/flow.h"

namespace {

using shell::flow_event;
using shell::menu_key;
using shell::screen;

// Moves the cursor to the item starting with `label` and presses ok.
flow_event pick(shell::flow& f, const std::string& label)
{
    for (std::size_t i = 0; i < f.items().size(); ++i, f.press(menu_key::down))
        if (f.items()[f.cursor()].rfind(label, 0) == 0) return f.press(menu_key::ok);
    ADD_FAILURE() << "no item " << label;
    return flow_event::none;
}

TEST(ShellFlow, TitleIntoEitherGameAndBack)
{
    for (const char* game : {"Anti-de Sitter", "De Sitter"}) {
        shell::flow f;
        EXPECT_EQ(f.current(), screen::title);
        EXPECT_EQ(pick(f, "Play"), flow_event::none);
        EXPECT_EQ(f.current(), screen::choose_game);
        EXPECT_EQ(pick(f, game), flow_event::start_game);
        EXPECT_EQ(f.game(), std::string(game) == "De Sitter" ? "ds" : "ads");
        EXPECT_EQ(f.current(), screen::playing);
        EXPECT_EQ(f.press(menu_key::ok), flow_event::none);  // the game has the keys
        f.open_pause_menu();
        EXPECT_EQ(f.current(), screen::pause_menu);
        EXPECT_EQ(f.press(menu_key::back), flow_event::resume);
        EXPECT_EQ(f.current(), screen::playing);
        f.open_pause_menu();
        EXPECT_EQ(pick(f, "End this game"), flow_event::end_game);
        f.game_over(false);
        EXPECT_EQ(f.current(), screen::game_over);
        EXPECT_EQ(f.press(menu_key::ok), flow_event::none);
        EXPECT_EQ(f.current(), screen::scores);
        f.press(menu_key::back);
        EXPECT_EQ(f.current(), screen::title);
    }
}

TEST(ShellFlow, AQualifyingScoreAsksForTheName)
{
    shell::flow f;
    pick(f, "Play");
    pick(f, "Anti");
    f.game_over(true);
    EXPECT_EQ(f.press(menu_key::ok), flow_event::enter_name);
    EXPECT_EQ(f.current(), screen::name_entry);
    EXPECT_EQ(f.press(menu_key::back), flow_event::none);  // the picker has the keys
    f.name_entered();
    EXPECT_EQ(f.current(), screen::scores);
}

TEST(ShellFlow, HelpAndSettingsReturnWhereTheyWereOpened)
{
    shell::flow f;
    pick(f, "Play");
    pick(f, "De Sitter");
    f.open_pause_menu();
    EXPECT_EQ(pick(f, "Help"), flow_event::none);
    EXPECT_EQ(f.current(), screen::help);
    f.press(menu_key::left);  // wraps to the last page
    EXPECT_EQ(f.help_page(), shell::help_pages().size() - 1);
    f.press(menu_key::right);
    EXPECT_EQ(f.help_page(), 0u);
    f.press(menu_key::back);
    EXPECT_EQ(f.current(), screen::pause_menu);
    EXPECT_EQ(pick(f, "Settings"), flow_event::open_settings);
    EXPECT_EQ(f.current(), screen::settings);
    f.settings_closed();
    EXPECT_EQ(f.current(), screen::pause_menu);
    EXPECT_EQ(pick(f, "Quit"), flow_event::quit);
}

TEST(ShellFlow, KioskOffersNeitherQuitNorSettings)
{
    shell::flow f(true);
    auto has = [&](const char* item) { return std::find(f.items().begin(), f.items().end(), item) != f.items().end(); };
    EXPECT_FALSE(has("Quit"));
    EXPECT_FALSE(has("Settings"));
    EXPECT_TRUE(has("Play"));
    pick(f, "Play");
    pick(f, "Anti");
    f.open_pause_menu();
    EXPECT_FALSE(has("Quit"));
    EXPECT_FALSE(has("Settings"));
    EXPECT_TRUE(has("End this game"));
    for (int i = 0; i < 20; ++i) EXPECT_NE(f.press(menu_key::ok), flow_event::quit);
}

// The help names every control of play (README, "In the game") with its key.
TEST(ShellFlow, HelpPagesNameEveryControl)
{
    std::string all;
    for (const auto& p : shell::help_pages()) all += std::string(p.text) + " ";
    for (const char* control : {"Thrust: arrows", "Fire: Space", "Rotate: Q", "View (V", "Projection (Tab", "Pause (P",
                                "Review", "back is Esc"})
        EXPECT_NE(all.find(control), std::string::npos) << control;
}

TEST(ShellFlow, HelpPagesExplainEachSpacetime)
{
    const auto& pages = shell::help_pages();
    ASSERT_GE(pages.size(), 3u);
    bool ads = false, ds = false;
    for (const auto& p : pages) {
        ads |= std::string(p.title) == "Anti-de Sitter space";
        ds |= std::string(p.title) == "De Sitter space";
        EXPECT_GT(std::string(p.text).size(), 40u);
    }
    EXPECT_TRUE(ads);
    EXPECT_TRUE(ds);
}

}  // namespace
