// The application driven by scripted per-tick commands: through the menus
// into a game and back, a finished game into the high-score table, the
// game choice limited to the games built in, replays, the kiosk.
#include <gtest/gtest.h>

#include "app_driver.h"
#include "shell/highscore.h"
#include "shell/replay.h"

namespace {

using input::action;
using shell::screen;

TEST(AppFlow, TitleToGameToPauseAndBackToTheTitle)
{
    app_fixture f;
    EXPECT_EQ(f.app->flow().current(), screen::title);
    f.press(action::menu_ok);  // Play
    ASSERT_EQ(f.app->flow().current(), screen::choose_game);
    f.press(action::menu_ok);  // the AdS game
    ASSERT_EQ(f.app->current_view(), app::view::playing);
    ASSERT_NE(f.app->running(), nullptr);
    input::tick_command thrust;
    thrust.stick_x = 20000;
    for (int i = 0; i < 50; ++i) f.app->tick(thrust);
    std::uint64_t hash = f.app->running()->state_hash();
    f.press(action::pause);
    ASSERT_EQ(f.app->flow().current(), screen::pause_menu);
    f.idle(30);
    EXPECT_EQ(f.app->running()->state_hash(), hash) << "a paused game must not move";
    for (int i = 0; i < 6 && f.app->flow().items()[f.app->flow().cursor()] != "End this game"; ++i)
        f.press(action::menu_down);
    ASSERT_EQ(f.app->flow().items()[f.app->flow().cursor()], "End this game");
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->flow().current(), screen::game_over);
    ASSERT_NE(f.app->last_replay(), nullptr);
    EXPECT_EQ(f.app->last_replay()->ticks, 51u);  // the release tick of the start press, then 50 of thrust
    f.press(action::menu_ok);  // Continue: an empty table takes any score
    ASSERT_EQ(f.app->flow().current(), screen::name_entry);
    f.press(action::menu_ok);    // A
    f.press(action::menu_down);  // '>' ends
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->flow().current(), screen::scores);
    f.press(action::menu_back);
    EXPECT_EQ(f.app->flow().current(), screen::title);
    EXPECT_FALSE(f.app->quit());
}

TEST(AppFlow, GameOverEntersTheNameAndSavesTheTable)
{
    app_fixture f;
    ASSERT_EQ(f.settings.set("ads.max_oxygen", "1"), "");  // 128 ticks of oxygen
    f.press(action::menu_ok);
    f.press(action::menu_ok);
    f.idle(200);
    ASSERT_EQ(f.app->flow().current(), screen::game_over);
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->flow().current(), screen::name_entry);
    f.press(action::menu_ok);    // A
    f.press(action::menu_up);    // B
    f.press(action::menu_ok);
    f.press(action::menu_down);  // A
    f.press(action::menu_down);  // '>'
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->flow().current(), screen::scores);

    auto file = f.files.files.find("/data/ads.scores");
    ASSERT_NE(file, f.files.files.end());
    shell::score_table t;
    ASSERT_EQ(shell::parse_scores(file->second, "ads.scores", t), "");
    ASSERT_EQ(t.entries().size(), 1u);
    EXPECT_EQ(t.entries()[0].name, "AB");
    EXPECT_EQ(t.entries()[0].reason, "oxygen ran out");
    EXPECT_EQ(t.entries()[0].ticks, 128);
    EXPECT_EQ(t.entries()[0].variant, "ads.max_oxygen=1");
    EXPECT_EQ(f.app->scores("ads").entries().size(), 1u);

    // The game's replay was kept beside the table and plays back to the same hashes.
    auto rec = f.files.files.find("/data/ads-last.rhr");
    ASSERT_NE(rec, f.files.files.end());
    shell::decoded_replay d = shell::decode_replay(rec->second, "ads-last.rhr");
    ASSERT_TRUE(d.value) << d.error;
    EXPECT_EQ(d.value->ticks, 128u);
    EXPECT_EQ(d.value->header.seed, 5u);
    app_fixture viewer;
    ASSERT_EQ(viewer.app->watch(*d.value, "ads-last.rhr"), "");
    viewer.idle(200);
    EXPECT_FALSE(viewer.app->diverged());
    std::vector<std::string> m = viewer.app->take_messages();
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0], "ads-last.rhr: 128 ticks replayed, every hash matches");
    // It waits at its end (to be stepped back) until back leaves it.
    EXPECT_FALSE(viewer.app->quit());
    viewer.press(action::menu_back);
    EXPECT_TRUE(viewer.app->quit());
}

TEST(AppFlow, AReplayWithAWrongHashStopsWithAMessage)
{
    app_fixture f;
    ASSERT_EQ(f.settings.set("ads.max_oxygen", "1"), "");
    f.press(action::menu_ok);
    f.press(action::menu_ok);
    f.idle(200);
    shell::replay r = *f.app->last_replay();
    r.hashes[1] ^= 1;
    app_fixture viewer;
    ASSERT_EQ(viewer.app->watch(r, "bad.rhr"), "");
    viewer.idle(200);
    EXPECT_TRUE(viewer.app->diverged());
    std::vector<std::string> m = viewer.app->take_messages();
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].rfind("bad.rhr: ", 0), 0u) << m[0];
}

TEST(AppFlow, TheGameChoiceOffersOnlyTheGamesBuiltIn)
{
    app_fixture f;  // "ads" only
    f.press(action::menu_ok);
    f.press(action::menu_down);  // would be the dS game: skipped
    EXPECT_EQ(f.app->flow().cursor(), 0u);
    f.press(action::menu_up);
    EXPECT_EQ(f.app->flow().cursor(), 0u);

    app_fixture none(false, {});
    none.press(action::menu_ok);  // Play, with no game at all
    EXPECT_EQ(none.app->flow().current(), screen::title);
    EXPECT_EQ(none.app->running(), nullptr);
}

TEST(AppFlow, OnlyGameSkipsTheChoice)
{
    shell::settings s;
    shell::define_game_settings(s);
    host::memory_files files;
    app::app_options o;
    o.games = {"ads"};
    o.only_game = "ads";
    app::application a(s, files, toy_factory(), o);
    input::tick_command ok;
    ok.buttons = input::bit(action::menu_ok);
    a.tick(ok);
    EXPECT_EQ(a.current_view(), app::view::playing);
}

TEST(AppFlow, SettingsMenuChangesAndSavesTheFile)
{
    app_fixture f;
    f.press(action::menu_down);
    f.press(action::menu_down);  // Settings
    f.press(action::menu_ok);
    ASSERT_EQ(f.app->flow().current(), screen::settings);
    double before = f.settings.real("ads.simspeed");
    f.press(action::menu_right);
    EXPECT_GT(f.settings.real("ads.simspeed"), before);
    f.press(action::menu_back);
    EXPECT_EQ(f.app->flow().current(), screen::title);
    ASSERT_EQ(f.files.files.count("/config/relhell.conf"), 1u);
    EXPECT_NE(f.files.files["/config/relhell.conf"].find("simspeed"), std::string::npos);
}

TEST(AppFlow, AMissingPadHoldsTheGame)
{
    app_fixture f;
    f.press(action::menu_ok);
    f.press(action::menu_ok);
    f.idle(10);
    std::uint64_t hash = f.app->running()->state_hash();
    input::tick_command c;
    c.stick_x = 30000;
    for (int i = 0; i < 20; ++i) f.app->tick(c, "player 1's pad is disconnected");
    EXPECT_EQ(f.app->running()->state_hash(), hash);
    f.app->tick(c);
    EXPECT_NE(f.app->running()->state_hash(), hash);
}

TEST(AppFlow, QuitActionLeavesExceptInTheKiosk)
{
    app_fixture f;
    f.press(action::quit);
    EXPECT_TRUE(f.app->quit());
    app_fixture k(true);
    k.press(action::quit);
    EXPECT_FALSE(k.app->quit());
}

TEST(AppFlow, KioskPlaysTheLastGameAsAttractDemoAndWakesOnInput)
{
    app_fixture k(true);
    ASSERT_EQ(k.settings.set("kiosk.attract_after", "5"), "");
    k.app.reset();  // again, with a short game to record and show
    ASSERT_EQ(k.settings.set("ads.max_oxygen", "1"), "");
    app::app_options o;
    o.kiosk = true;
    o.data_dir = "/data";
    o.games = {"ads"};
    k.app = std::make_unique<app::application>(k.settings, k.files, toy_factory(), o);
    k.press(action::menu_ok);
    k.press(action::menu_ok);
    k.idle(200);  // the game ends
    ASSERT_EQ(k.app->flow().current(), screen::game_over);
    k.press(action::menu_ok);
    k.press(action::menu_ok);    // A
    k.press(action::menu_down);  // '>'
    k.press(action::menu_ok);
    k.press(action::menu_back);
    ASSERT_EQ(k.app->flow().current(), screen::title);
    k.idle(5 * 120 + 2);
    EXPECT_EQ(k.app->current_view(), app::view::demo);
    k.press(action::fire);
    EXPECT_EQ(k.app->current_view(), app::view::menu);
    EXPECT_EQ(k.app->flow().current(), screen::title);
}

// The service screen, even with its settings menu open, gives way to the
// title after kiosk.idle_timeout seconds without input, and the attract
// mode follows: a cabinet left in service mode recovers on its own.
TEST(AppFlow, KioskServiceScreenLeftAloneReturnsToTheTitleAndAttract)
{
    app_fixture k(true);
    ASSERT_EQ(k.settings.set("kiosk.attract_after", "5"), "");
    ASSERT_EQ(k.settings.set("kiosk.idle_timeout", "10"), "");
    k.app.reset();
    app::app_options o;
    o.kiosk = true;
    k.app = std::make_unique<app::application>(k.settings, k.files, toy_factory(), o);
    input::tick_command combo;
    combo.buttons = input::bit(action::start) | input::bit(action::menu_back);
    for (int i = 0; i < 3 * 120 + 1; ++i) k.app->tick(combo);
    k.idle();
    ASSERT_EQ(k.app->current_view(), app::view::service);
    k.press(action::menu_down);
    k.press(action::menu_ok);  // Settings
    ASSERT_TRUE(k.app->settings_menu_open());
    k.idle(10 * 120 - 10);
    EXPECT_EQ(k.app->current_view(), app::view::service);
    k.idle(20);
    EXPECT_EQ(k.app->current_view(), app::view::menu);
    EXPECT_FALSE(k.app->settings_menu_open());
    EXPECT_EQ(k.app->flow().current(), screen::title);
    EXPECT_FALSE(k.app->quit());
    k.idle(5 * 120 + 2);
    EXPECT_EQ(k.app->cabinet_screen(), shell::kiosk_screen::attract);
}

}  // namespace
