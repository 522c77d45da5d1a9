// The guided tour: every page is a live scene of a real game with its caption, the pages turn
// with the menu keys, the attract mode turns them itself and ends, the tour is reached from the
// title and from the kiosk's attract mode, and a golden frame of one page.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <numbers>
#include <string>

#include "app/application.h"
#include "app/games.h"
#include "ads/game.h"
#include "ads/turret.h"
#include "app/tour.h"
#include "host/files.h"
#include "shell/game_settings.h"
#include "spacetime_support.h"

namespace {

using shell::menu_key;

shell::settings tour_settings(int tick_rate)
{
    shell::settings s;
    shell::define_game_settings(s);
    EXPECT_EQ(s.set("game.tick_rate", std::to_string(tick_rate)), "");
    return s;
}

// Pixels that are not black (the views' background).
int lit(render::canvas& c, int y0, int y1)
{
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < c.width(); ++x) n += (c.row(y)[x] & 0xFFFFFF) > 0x101010;
    return n;
}

}  // namespace

TEST(TourPages, EveryPageIsALiveSceneWithACaption)
{
    shell::settings s = tour_settings(30);
    ASSERT_GE(app::tour_pages().size(), 12u);
    app::tour t(s, app::built_in_games(), 30, false);
    render::canvas c(480, 360);
    render::painter p(c.view());
    for (std::size_t page = 0; page < app::tour_pages().size(); ++page) {
        ASSERT_EQ(t.page(), page);
        ASSERT_NE(t.scene(), nullptr);
        std::uint64_t before = t.scene()->state_hash();
        for (int i = 0; i < 20; ++i) t.tick({});
        EXPECT_NE(t.scene()->state_hash(), before) << page << ": the scene does not move";
        t.draw(p);
        // RH_TOUR_FRAMES=DIR writes each page's frame as DIR/tour-NN.png, to look at them.
        if (const char* dir = std::getenv("RH_TOUR_FRAMES")) {
            std::string error, name = std::string(dir) + "/tour-" + (page < 9 ? "0" : "") + std::to_string(page + 1) + ".png";
            EXPECT_TRUE(platform::write_png(name, c.view(), error)) << error;
        }
        EXPECT_GT(lit(c, 0, 150), 480 * 3) << page << ": the scene is (nearly) empty";
        EXPECT_GT(lit(c, 250, 360), 500) << page << ": no caption";
        t.tick({menu_key::right});
    }
    EXPECT_FALSE(t.done());
    t.tick({menu_key::ok});  // ok on the last page leaves
    EXPECT_TRUE(t.done());
}

TEST(TourPages, KeysTurnPagesAndBackLeaves)
{
    shell::settings s = tour_settings(30);
    app::tour t(s, app::built_in_games(), 30, false);
    t.tick({menu_key::left});
    EXPECT_EQ(t.page(), 0u);
    t.tick({menu_key::right, menu_key::right});
    EXPECT_EQ(t.page(), 2u);
    t.tick({menu_key::left});
    EXPECT_EQ(t.page(), 1u);
    std::uint64_t h = t.scene()->state_hash();
    for (int i = 0; i < 30 * app::tour::attract_seconds; ++i) t.tick({});
    EXPECT_EQ(t.page(), 1u);  // without the attract mode pages wait for the player
    EXPECT_NE(t.scene()->state_hash(), h);
    t.tick({menu_key::back});
    EXPECT_TRUE(t.done());
}

// The scenes are pure functions of the page: two tours show the same state after the same ticks.
TEST(TourPages, ScenesAreReproducible)
{
    shell::settings s = tour_settings(30);
    app::tour a(s, app::built_in_games(), 30, false), b(s, app::built_in_games(), 30, false);
    for (int page = 0; page < 5; ++page) {
        for (int i = 0; i < 45; ++i) a.tick({}), b.tick({});
        EXPECT_EQ(a.scene()->state_hash(), b.scene()->state_hash()) << page;
        a.tick({menu_key::right}), b.tick({menu_key::right});
    }
}

TEST(TourAttract, PagesTurnThemselvesAndTheTourEnds)
{
    shell::settings s = tour_settings(30);
    app::tour t(s, app::built_in_games(), 30, true);
    const std::int64_t per_page = 30 * app::tour::attract_seconds;
    for (std::size_t page = 0; page < app::tour_pages().size(); ++page) {
        EXPECT_EQ(t.page(), page);
        for (std::int64_t i = 0; i < per_page && !t.done(); ++i) t.tick({});
    }
    EXPECT_TRUE(t.done());
}

TEST(TourApp, FromTheTitleAndBack)
{
    shell::settings s = tour_settings(120);
    host::memory_files files;
    app::app_options o;
    o.games = app::built_in_game_ids();
    app::application a(s, files, app::built_in_games(), o);
    auto press = [&](input::action act) {
        input::tick_command c;
        c.buttons = input::bit(act);
        a.tick(c);
        a.tick({});
    };
    for (int i = 0; i < 5; ++i) press(input::action::menu_down);
    ASSERT_EQ(a.flow().items()[a.flow().cursor()], "Guided tour");
    press(input::action::menu_ok);
    EXPECT_EQ(a.current_view(), app::view::tour);
    render::canvas c(320, 240);
    render::painter p(c.view());
    a.draw(p);
    EXPECT_GT(lit(c, 0, 240), 1000);
    press(input::action::menu_back);
    EXPECT_EQ(a.current_view(), app::view::menu);
    EXPECT_EQ(a.flow().current(), shell::screen::title);
}

// The kiosk's attract mode: AdS demo (none recorded: skipped), AdS scores, dS demo (skipped), dS
// scores, then the tour; any button ends it and returns to the title.
TEST(TourApp, KioskAttractModeRunsTheTour)
{
    shell::settings s = tour_settings(30);
    ASSERT_EQ(s.set("kiosk.attract_after", "5"), "");
    ASSERT_EQ(s.set("kiosk.scores_page", "2"), "");
    host::memory_files files;
    app::app_options o;
    o.kiosk = true;
    o.games = app::built_in_game_ids();
    app::application a(s, files, app::built_in_games(), o);
    int t = 0;
    while (a.current_view() != app::view::tour && t < 30 * 20) a.tick({}), ++t;
    ASSERT_EQ(a.current_view(), app::view::tour) << "after " << t << " ticks";
    EXPECT_GE(t, 30 * 9);  // 5 s on the title and two score pages of 2 s
    for (int i = 0; i < 60; ++i) a.tick({});
    EXPECT_EQ(a.current_view(), app::view::tour);
    input::tick_command any;
    any.buttons = input::bit(input::action::fire);
    a.tick(any);
    a.tick({});
    EXPECT_EQ(a.current_view(), app::view::menu);
    EXPECT_EQ(a.flow().current(), shell::screen::title);
}

TEST(TourPages, GoldenFrame)
{
    shell::settings s = tour_settings(120);
    app::tour t(s, app::built_in_games(), 120, false);
    for (int i = 0; i < 5; ++i) t.tick({menu_key::right});  // page 6, the spacetime view
    for (int i = 0; i < 240; ++i) t.tick({});
    render::canvas c(640, 480);
    render::painter p(c.view());
    t.draw(p);
    spacetime_test::compare_with_golden(c, "tour_spacetime");
}

namespace {

std::size_t page_seen_by_a_turret()
{
    const auto& pages = app::tour_pages();
    for (std::size_t i = 0; i < pages.size(); ++i)
        if (pages[i].turret.seen_by) return i;
    return pages.size();
}

}  // namespace

// The page "turrets see the past" holds a real turret of the simulation that has fired: the ship
// state it aimed from lies on the past light cone of its firing event, before the ship's present,
// and its last missile leaves on the intercept computed from that sighting alone.
TEST(TourTurret, TheTurretAimsAtWhatItSawOnItsPastLightCone)
{
    shell::settings s = tour_settings(30);
    std::size_t page = page_seen_by_a_turret();
    ASSERT_LT(page, app::tour_pages().size()) << "no page is seen by a turret";
    app::tour t(s, app::built_in_games(), 30, false);
    for (std::size_t i = 0; i < page; ++i) t.tick({menu_key::right});
    ASSERT_EQ(t.page(), page);
    const auto* g = dynamic_cast<const ads::game*>(t.scene());
    ASSERT_NE(g, nullptr);
    ASSERT_TRUE(t.turret().has_value());
    // Run the scene up to the tick in which the turret fires its first shot, and look at it then.
    auto last_shot = [&] {
        return dynamic_cast<const ads::game&>(*t.scene()).state().objects.at(*t.turret()).last_shot;
    };
    double first_shot = last_shot();
    for (int i = 0; i < 30 * 8 && last_shot() == first_shot; ++i) t.tick({});
    g = dynamic_cast<const ads::game*>(t.scene());
    const ads::world& w = g->state();
    const ads::object& turret = w.objects.at(*t.turret());
    ASSERT_EQ(turret.what, ads::kind::turret);
    ASSERT_NE(turret.last_shot, first_shot) << "the turret has not fired";
    const math::shift_matrix* home = ads::near_frame(w, turret.where.tile);
    ASSERT_NE(home, nullptr);
    math::shift_matrix eye = *home * turret.where.at * math::time_shift(turret.last_shot);
    auto seen = ads::latest_seen(w, eye);
    ASSERT_TRUE(seen);
    math::shift_point y = math::apply(math::inverse(eye), math::apply(seen->frame, math::shift_point{}));
    EXPECT_NEAR(math::wrapped(y)[3], 1, 1e-9);  // null: on the turret's light cone
    EXPECT_LT(y.h.value(), 0);                  // its past sheet
    EXPECT_GT(y.h.value(), -std::numbers::pi / 2);
    EXPECT_LT(seen->pt, w.ship_pt);  // the ship as it was, not as it is now
    // The missile of that shot: its frame is the intercept's, from the sighting.
    auto aim = ads::solve_intercept(eye, seen->frame, w.r.missile_rapidity);
    ASSERT_TRUE(aim);
    const ads::object* shot = nullptr;
    for (const ads::object& o : w.objects)
        if (o.what == ads::kind::turret_missile) shot = &o;
    ASSERT_NE(shot, nullptr);
    math::mat4 want = math::wrapped(eye * math::lift(ads::spin_to(aim->direction) * math::boost(0, 2, w.r.missile_rapidity)));
    math::mat4 got = math::wrapped(*ads::near_frame(w, shot->where.tile) * shot->where.at);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[r][c], want[r][c], 1e-9) << r << "," << c;
}

TEST(TourTurret, GoldenFrame)
{
    shell::settings s = tour_settings(120);
    app::tour t(s, app::built_in_games(), 120, false);
    for (std::size_t i = 0; i < page_seen_by_a_turret(); ++i) t.tick({menu_key::right});
    for (int i = 0; i < 480; ++i) t.tick({});
    render::canvas c(640, 480);
    render::painter p(c.view());
    t.draw(p);
    spacetime_test::compare_with_golden(c, "tour_turret");
}
