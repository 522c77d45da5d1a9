// The --trace lines of a game on a real screen (platform/live_trace.h), which the device suite
// reads to see what the input backends made of the devices.
#include <gtest/gtest.h>

#include "app_driver.h"
#include "live_trace.h"
#include "shell/trace.h"

namespace {

using input::action;

TEST(DeviceLiveTrace, MenuLineNamesTheHeldActionsAndTheStick)
{
    app_fixture f;
    input::tick_command c;
    c.buttons = input::bit(action::fire) | input::bit(action::menu_ok);
    c.stick_x = -32767;
    c.stick_y = 120;
    EXPECT_EQ(platform::live_trace_line(7, c, false, *f.app),
              "{\"tick\":7,\"view\":\"menu\",\"hold\":false,\"actions\":[\"fire\",\"menu_ok\"],\"stick\":[-32767,120]}\n");
}

TEST(DeviceLiveTrace, HoldAndNoActions)
{
    app_fixture f;
    EXPECT_EQ(platform::live_trace_line(1, {}, true, *f.app),
              "{\"tick\":1,\"view\":\"menu\",\"hold\":true,\"actions\":[],\"stick\":[0,0]}\n");
}

TEST(DeviceLiveTrace, PlayingLineCarriesTheGamesHeadlessRecord)
{
    app_fixture f;
    f.press(action::menu_ok);  // Play
    f.press(action::menu_ok);  // the AdS game
    ASSERT_EQ(f.app->current_view(), app::view::playing);
    shell::trace_record r;
    f.app->running()->trace(r);
    r.tick = 42;
    std::string record = shell::trace_line(r);
    record.pop_back();  // its newline
    EXPECT_EQ(platform::live_trace_line(42, {}, false, *f.app),
              "{\"tick\":42,\"view\":\"playing\",\"hold\":false,\"actions\":[],\"stick\":[0,0],\"game\":" + record + "}\n");
}

}  // namespace
