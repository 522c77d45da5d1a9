// Menu keys from tick commands (edges and auto-repeat) and the settings
// menu's edits.
#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "shell/game_settings.h"
#include "shell/menu_input.h"
#include "shell/settings_menu.h"

namespace {

using input::action;
using shell::menu_key;

input::tick_command holding(std::initializer_list<action> actions)
{
    input::tick_command c;
    for (action a : actions) c.buttons |= input::bit(a);
    return c;
}

TEST(ShellMenuInput, PressFiresOnceThenRepeatsWhileHeld)
{
    shell::menu_input in(40, 10);
    std::vector<int> fired_at;
    for (int t = 0; t < 100; ++t)
        if (!in.keys(holding({action::menu_down})).empty()) fired_at.push_back(t);
    EXPECT_EQ(fired_at, (std::vector<int>{0, 40, 50, 60, 70, 80, 90}));
    EXPECT_TRUE(in.keys({}).empty());
    EXPECT_EQ(in.keys(holding({action::menu_down})), std::vector<menu_key>{menu_key::down});  // pressed again
}

TEST(ShellMenuInput, OkAndBackDoNotRepeat)
{
    shell::menu_input in(5, 1);
    int oks = 0;
    for (int t = 0; t < 50; ++t) oks += static_cast<int>(in.keys(holding({action::menu_ok, action::menu_back})).size());
    EXPECT_EQ(oks, 2);  // one ok and one back
}

shell::settings defaults()
{
    shell::settings s;
    shell::define_game_settings(s);
    return s;
}

TEST(ShellSettingsMenu, StepsClampResetAndReturnToTheExactDefault)
{
    shell::settings s = defaults();
    shell::settings_menu m(s, {"ads."});
    auto rows = m.rows();
    ASSERT_GT(rows.size(), 10u);
    EXPECT_EQ(rows[0].key, "ads.simspeed");
    for (const auto& r : rows) EXPECT_EQ(r.key.rfind("ads.", 0), 0u);
    m.press(menu_key::down);  // ads.accel, step 1
    m.press(menu_key::right);
    EXPECT_DOUBLE_EQ(s.real("ads.accel"), 6 * std::numbers::pi / 5 + 1);
    EXPECT_TRUE(m.rows()[1].changed);
    m.press(menu_key::left);
    EXPECT_EQ(s.real("ads.accel"), 6 * std::numbers::pi / 5);  // exactly the default again
    EXPECT_FALSE(m.rows()[1].changed);
    EXPECT_EQ(s.variant("ads"), "");
    for (int i = 0; i < 100; ++i) m.press(menu_key::right);
    EXPECT_EQ(s.real("ads.accel"), 30);  // clamped at the top of the range
    m.press(menu_key::ok);
    EXPECT_TRUE(s.is_default("ads.accel"));
    EXPECT_TRUE(m.dirty());
    m.press(menu_key::up);
    m.press(menu_key::up);  // wraps to the last row
    EXPECT_EQ(m.cursor(), m.size() - 1);
    m.press(menu_key::back);
    EXPECT_TRUE(m.done());
}

TEST(ShellSettingsMenu, BooleansToggleChoicesCycleIntegersStayWhole)
{
    shell::settings s = defaults();
    shell::settings_menu m(s, {"view.auto_angle", "scores.", "view.spacetime_copies"});
    ASSERT_EQ(m.size(), 3u);
    m.press(menu_key::left);
    EXPECT_FALSE(s.flag("view.auto_angle"));
    m.press(menu_key::left);
    EXPECT_TRUE(s.flag("view.auto_angle"));
    m.press(menu_key::down);  // view.spacetime_copies, step 5
    m.press(menu_key::right);
    EXPECT_EQ(s.integer("view.spacetime_copies"), 35);
    m.press(menu_key::down);  // scores.sort_by
    m.press(menu_key::right);
    EXPECT_EQ(s.choice("scores.sort_by"), "platinum");  // wraps after total
    m.press(menu_key::left);
    EXPECT_EQ(s.choice("scores.sort_by"), "total");
    auto rows = m.rows();
    EXPECT_EQ(rows[2].range, "platinum/plasteel/uranium/total");
    EXPECT_EQ(rows[0].range, "true/false");
    EXPECT_EQ(rows[1].range, "0..100");
    EXPECT_EQ(rows[1].default_value, "30");
    EXPECT_EQ(rows[1].value, "35");
}

}  // namespace
