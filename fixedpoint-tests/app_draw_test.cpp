// Every screen of the application drawn at 320x240 and 1920x1080 (and the
// 120x80 of a 40-line terminal): nothing lands outside the picture and
// each shows something besides the background.
#include <gtest/gtest.h>

#include <functional>

#include "app_driver.h"
#include "render/font.h"
#include "shell/flow.h"

namespace {

using input::action;

struct screen_case {
    const char* name;
    std::function<void(app_fixture&)> reach;
};

void start_game(app_fixture& f)
{
    f.press(action::menu_ok);
    f.press(action::menu_ok);
    f.idle(3);
}

void finish_short_game(app_fixture& f)
{
    f.settings.set("ads.max_oxygen", "1");
    start_game(f);
    f.idle(200);
}

const std::vector<screen_case>& cases()
{
    static const std::vector<screen_case> all = {
        {"title", [](app_fixture&) {}},
        {"game choice", [](app_fixture& f) { f.press(action::menu_ok); }},
        {"playing", start_game},
        {"pause menu", [](app_fixture& f) { start_game(f); f.press(action::pause); }},
        {"game over", finish_short_game},
        {"name entry", [](app_fixture& f) { finish_short_game(f); f.press(action::menu_ok); f.press(action::menu_ok); }},
        {"high scores", [](app_fixture& f) {
             finish_short_game(f);
             f.press(action::menu_ok);
             f.press(action::menu_ok);
             f.press(action::menu_down);
             f.press(action::menu_ok);
         }},
        {"settings", [](app_fixture& f) { f.press(action::menu_down); f.press(action::menu_down); f.press(action::menu_ok); }},
        {"help page 3", [](app_fixture& f) {
             for (int i = 0; i < 3; ++i) f.press(action::menu_down);
             f.press(action::menu_ok);
             f.press(action::menu_right);
             f.press(action::menu_right);
         }},
        {"credits", [](app_fixture& f) { for (int i = 0; i < 4; ++i) f.press(action::menu_down); f.press(action::menu_ok); }},
        {"pad disconnected", [](app_fixture& f) { start_game(f); f.app->tick({}, "player 1's pad is disconnected"); }},
    };
    return all;
}

void check_all(bool kiosk_extra, int w, int h)
{
    for (const screen_case& c : cases()) {
        app_fixture f;
        c.reach(f);
        guarded_canvas g(w, h);
        render::painter p(g.picture());
        f.app->draw(p);
        EXPECT_TRUE(g.guard_intact()) << c.name << " at " << w << "x" << h << " drew outside the picture";
        EXPECT_GT(g.drawn(), static_cast<long>(w) * h / 400) << c.name << " at " << w << "x" << h << " shows nothing";
    }
    if (!kiosk_extra) return;
    // The kiosk's service screen (start and back held three seconds) and an attract score page.
    app_fixture k(true);
    input::tick_command combo;
    combo.buttons = input::bit(action::start) | input::bit(action::menu_back);
    for (int i = 0; i < 3 * 120 + 1; ++i) k.app->tick(combo);
    k.idle();
    ASSERT_EQ(k.app->current_view(), app::view::service);
    guarded_canvas g(w, h);
    render::painter p(g.picture());
    k.app->draw(p);
    EXPECT_TRUE(g.guard_intact()) << "service at " << w << "x" << h;
    EXPECT_GT(g.drawn(), static_cast<long>(w) * h / 400) << "service at " << w << "x" << h;
}

// Every screen drawn on a canvas the sink left cleared to the frame
// background (draw(p, true): no clear of its own) is the screen drawn on a
// canvas holding the last frame.
TEST(AppDraw, OnACanvasClearedBehindThePresentEveryScreenIsTheSame)
{
    for (const screen_case& c : cases()) {
        app_fixture f;
        c.reach(f);
        render::canvas dirty(160, 120), cleared(160, 120);
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 160; ++x) {
                dirty.row(y)[x] = static_cast<std::uint32_t>(x * 7919 + y * 104729) & 0xffffff;
                cleared.row(y)[x] = app::application::frame_background();
            }
        render::painter pd(dirty.view()), pc(cleared.view());
        f.app->draw(pd);
        f.app->draw(pc, true);
        long differ = 0;
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 160; ++x) differ += dirty.row(y)[x] != cleared.row(y)[x];
        EXPECT_EQ(differ, 0) << c.name;
    }
}

TEST(AppDraw, EveryScreenAt320x240) { check_all(true, 320, 240); }
TEST(AppDraw, EveryScreenAt1920x1080) { check_all(true, 1920, 1080); }
TEST(AppDraw, EveryScreenInAFortyLineTerminal) { check_all(false, 120, 80); }

TEST(AppDraw, TextScalesWithTheScreenHeight)
{
    app_fixture f;
    guarded_canvas small(320, 240), big(1920, 1080);
    render::painter ps(small.picture()), pb(big.picture());
    f.app->draw(ps);
    f.app->draw(pb);
    // The same screen covers about the same share of the picture at both sizes.
    double share_small = static_cast<double>(small.drawn()) / (320 * 240);
    double share_big = static_cast<double>(big.drawn()) / (1920 * 1080);
    EXPECT_GT(share_big, share_small * 0.4);
    EXPECT_LT(share_big, share_small * 2.5);
}

TEST(AppDraw, LongTextIsWrappedAndCutToTheWidth)
{
    std::vector<std::string> lines = app::layout::wrap("one two three four five six", 9);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0], "one two");
    EXPECT_EQ(lines[1], "three");
    EXPECT_EQ(lines[2], "four five");
    EXPECT_EQ(lines[3], "six");
    EXPECT_EQ(app::layout::wrap("abcdefghijkl", 5).size(), 3u);
    EXPECT_EQ(app::layout::fit("abcdefghij", 6), "abc...");
    EXPECT_EQ(app::layout::fit("abc", 6), "abc");
    // The tail always shows, after as much of the text as leaves it room.
    std::vector<std::string> note = app::layout::wrap_with_tail("one two three four five six", "tail end", 9, 3);
    ASSERT_EQ(note.size(), 3u);
    EXPECT_EQ(note[0], "one two");
    EXPECT_EQ(note[1], "three...");
    EXPECT_EQ(note[2], "tail end");
    note = app::layout::wrap_with_tail("one two", "a tail too long", 9, 3);
    ASSERT_EQ(note.size(), 2u);
    EXPECT_EQ(note[1], "a tail...");
    EXPECT_EQ(app::layout::wrap_with_tail("abcdefghi jklmnopqr", "t", 9, 2), (std::vector<std::string>{"abcdef...", "t"}));
}

}  // namespace

namespace help_fit {

// A layout of a w x h screen without pixels: only its sizes are read.
struct sized {
    render::painter p;
    app::layout l;
    sized(int w, int h) : p(render::image_view{nullptr, w, h, w}), l(p) {}
};

// Every help page, wrapped at 320x240, keeps all its lines between the
// heading and the footer (none is cut at the bottom, none is shortened
// with "..."), and drawn there leaves nothing outside the picture.
TEST(AppDraw, EveryHelpPageFitsAt320x240)
{
    const std::size_t pages = shell::help_pages().size();
    for (std::size_t page = 0; page < pages; ++page) {
        sized s(320, 240);
        app::text_block body = app::help_body(s.l, page);
        EXPECT_TRUE(body.fits(s.l.line_height()))
            << "page " << page + 1 << " needs " << body.lines.size() << " lines, room for "
            << (body.bottom - body.top) / s.l.line_height();
        for (const std::string& line : body.lines)
            EXPECT_LE(static_cast<int>(line.size()), s.l.columns(0)) << "page " << page + 1 << ": " << line;

        app_fixture f;
        for (int i = 0; i < 3; ++i) f.press(action::menu_down);
        f.press(action::menu_ok);
        for (std::size_t i = 0; i < page; ++i) f.press(action::menu_right);
        ASSERT_EQ(f.app->current_view(), app::view::menu);
        guarded_canvas g(320, 240);
        render::painter p(g.picture());
        f.app->draw(p);
        EXPECT_TRUE(g.guard_intact()) << "help page " << page + 1;
        EXPECT_GT(g.drawn(), 320L * 240 / 400) << "help page " << page + 1;
    }
}

// The same on every screen from 320x240 up to 3840x2160, in steps of 32
// columns and 24 rows (the text scale changes along the way).
TEST(AppDraw, EveryHelpPageFitsEverySizeFrom320x240)
{
    const std::size_t pages = shell::help_pages().size();
    int misses = 0;
    for (int w = 320; w <= 3840; w += 32)
        for (int h = 240; h <= 2160; h += 24) {
            sized s(w, h);
            for (std::size_t page = 0; page < pages; ++page)
                if (!app::help_body(s.l, page).fits(s.l.line_height()) && ++misses <= 5)
                    ADD_FAILURE() << "help page " << page + 1 << " is cut at " << w << "x" << h;
        }
    EXPECT_EQ(misses, 0);
}

}  // namespace help_fit
