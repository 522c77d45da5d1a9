// The settings registry and the configuration file: value parsing and
// canonical text, INI sections and comments, file:line diagnostics that
// keep the default, --set, the search order, and the variant key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "host/files.h"
#include "input/ini.h"
#include "shell/config.h"
#include "shell/game_settings.h"
#include "shell/settings.h"

namespace {

constexpr double tau = 2 * std::numbers::pi;

shell::settings game_settings()
{
    shell::settings s;
    shell::define_game_settings(s);
    return s;
}

TEST(ShellSettings, ReferenceDefaultsAreDefined)
{
    shell::settings s = game_settings();
    EXPECT_DOUBLE_EQ(s.real("ads.simspeed"), tau / 10);
    EXPECT_DOUBLE_EQ(s.real("ds.simspeed"), std::numbers::pi / 10);
    EXPECT_DOUBLE_EQ(s.real("ads.accel"), 6 * tau / 10);
    EXPECT_DOUBLE_EQ(s.real("ds.accel"), 1.5 * std::numbers::pi);
    EXPECT_DOUBLE_EQ(s.real("ads.invincibility"), tau / 4);
    EXPECT_DOUBLE_EQ(s.real("ds.invincibility"), tau / 8);
    EXPECT_DOUBLE_EQ(s.real("ads.max_fuel"), 12 * tau);
    EXPECT_DOUBLE_EQ(s.real("ds.tank_oxygen"), 15 * tau);
    EXPECT_EQ(s.real("ads.rock_density"), 0.25);
    EXPECT_EQ(s.integer("view.draw_per_frame"), 200);
    EXPECT_EQ(s.integer("game.tick_rate"), 120);
    EXPECT_TRUE(s.flag("view.auto_angle"));
    EXPECT_EQ(s.choice("scores.sort_by"), "total");
    // Every default lies in its range and has help.
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto& d = s.def(i);
        EXPECT_LE(d.min, d.default_value) << d.key;
        EXPECT_LE(d.default_value, d.max) << d.key;
        EXPECT_FALSE(d.help.empty()) << d.key;
    }
}

TEST(ShellSettings, ValuesParseInEveryFormAndRefuseBadText)
{
    shell::settings s = game_settings();
    EXPECT_EQ(s.set("ads.simspeed", "tau/4"), "");
    EXPECT_DOUBLE_EQ(s.real("ads.simspeed"), tau / 4);
    EXPECT_EQ(s.set("ads.max_fuel", "12tau"), "");
    EXPECT_DOUBLE_EQ(s.real("ads.max_fuel"), 12 * tau);
    EXPECT_EQ(s.set("ads.max_fuel", "3*pi/10"), "");
    EXPECT_DOUBLE_EQ(s.real("ads.max_fuel"), 0.3 * std::numbers::pi);
    EXPECT_EQ(s.set("ads.accel", "2.5e1"), "");
    EXPECT_EQ(s.real("ads.accel"), 25);
    EXPECT_EQ(s.set("view.ghost_color", "0xFF0000FF"), "");
    EXPECT_EQ(s.integer("view.ghost_color"), 0xFF0000FF);
    EXPECT_EQ(s.set("view.auto_angle", "off"), "");
    EXPECT_FALSE(s.flag("view.auto_angle"));
    EXPECT_EQ(s.set("scores.sort_by", "uranium"), "");
    EXPECT_EQ(s.choice("scores.sort_by"), "uranium");

    EXPECT_EQ(s.set("ads.accel", "31"), "ads.accel: '31' is outside 0..30");
    EXPECT_EQ(s.real("ads.accel"), 25);  // unchanged
    EXPECT_EQ(s.set("ads.accel", "fast"), "ads.accel: 'fast' is not a number (write e.g. 0.5, 12tau, tau/4)");
    EXPECT_EQ(s.set("ads.accel", "nan"), "ads.accel: 'nan' is not a number (write e.g. 0.5, 12tau, tau/4)");
    EXPECT_NE(s.set("ads.accel", "tau/0"), "");
    EXPECT_NE(s.set("ads.accel", "1 2"), "");
    EXPECT_EQ(s.set("view.draw_per_frame", "2.5"), "view.draw_per_frame: '2.5' is not an integer");
    EXPECT_EQ(s.set("view.auto_angle", "maybe"), "view.auto_angle: 'maybe' is not true or false");
    EXPECT_EQ(s.set("scores.sort_by", "gold"), "scores.sort_by: 'gold' is not one of platinum, plasteel, uranium, total");
    EXPECT_EQ(s.set("ads.warp", "1"), "unknown key 'ads.warp'");
}

TEST(ShellSettings, CanonicalTextReadsBackExactly)
{
    shell::settings s = game_settings();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto& d = s.def(i);
        std::string text = s.text(d.key);
        double v = -1;
        ASSERT_EQ(shell::parse_value(d, text, v), "") << d.key << " " << text;
        EXPECT_EQ(v, d.default_value) << d.key << " " << text;
    }
    EXPECT_EQ(s.text("ads.rock_density"), "0.25");
    EXPECT_EQ(s.text("view.auto_angle"), "true");
}

TEST(ShellSettings, VariantListsChangedGameplaySettingsOfThatGameOnly)
{
    shell::settings s = game_settings();
    EXPECT_EQ(s.variant("ads"), "");
    s.set("view.auto_angle", "false");  // a view setting: not a variant
    s.set("ds.accel", "2");             // the other game's
    EXPECT_EQ(s.variant("ads"), "");
    s.set("ads.rock_density", "0.5");
    s.set("ads.accel", "4");
    s.set("game.tick_rate", "240");
    EXPECT_EQ(s.variant("ads"), "ads.accel=4;ads.rock_density=0.5;game.tick_rate=240");
    EXPECT_EQ(s.variant("ds"), "ds.accel=2;game.tick_rate=240");
    s.reset_all();
    EXPECT_EQ(s.variant("ads"), "");
}

TEST(ShellConfig, IniSectionsCommentsAndDiagnosticsWithLineNumbers)
{
    shell::settings s = game_settings();
    std::string text = "; a comment\n"
                       "# another\n"
                       "\n"
                       "ads.rock_density = 0.75   ; dotted key before any section\n"
                       "[ads]\n"
                       "accel = 5\r\n"
                       "simspeed = lots\n"
                       "warp = 9\n"
                       "[view]\n"
                       "auto_angle=false # trailing comment\n"
                       "draw_per_frame\n"
                       "[bad section\n"
                       "x = 1\n"
                       "[particles]\n"
                       "crash_count = 200\n";
    auto diagnostics = shell::apply_ini(s, text, "/etc/relhell.conf");
    std::vector<std::string> expected = {
        "/etc/relhell.conf:7: ads.simspeed: 'lots' is not a number (write e.g. 0.5, 12tau, tau/4); keeping "
        "0.6283185307179586",
        "/etc/relhell.conf:8: unknown key 'ads.warp'",
        "/etc/relhell.conf:11: expected key = value",
        "/etc/relhell.conf:12: malformed section header",
        "/etc/relhell.conf:15: particles.crash_count: '200' is outside 0..100; keeping 8",
    };
    EXPECT_EQ(diagnostics.size(), expected.size());
    for (std::size_t i = 0; i < std::min(diagnostics.size(), expected.size()); ++i) EXPECT_EQ(diagnostics[i], expected[i]);
    EXPECT_EQ(s.real("ads.rock_density"), 0.75);
    EXPECT_EQ(s.real("ads.accel"), 5);
    EXPECT_DOUBLE_EQ(s.real("ads.simspeed"), tau / 10);
    EXPECT_FALSE(s.flag("view.auto_angle"));
    EXPECT_EQ(s.integer("particles.crash_count"), 8);
}

TEST(ShellConfig, InputSectionsAreLeftToTheInputMappingAndUnknownOnesReportedOnce)
{
    shell::settings s = game_settings();
    auto d = shell::apply_ini(s,
                              "[keys]\n"
                              "fire = space\n"
                              "this line is the input parser's business\n"
                              "[gpio]\n"
                              "fire = 17\n"
                              "[adss]\n"
                              "accel = 4\n"
                              "simspeed = 1\n"
                              "[ads]\n"
                              "accel = 5\n",
                              "c.conf");
    EXPECT_EQ(d, std::vector<std::string>{"c.conf:7: unknown section [adss]"});
    EXPECT_EQ(s.real("ads.accel"), 5);
}

// One reader for the whole file: each malformed line is reported once, by
// the part whose section it is in.
TEST(ShellConfig, EachMalformedLineIsReportedOnceByItsOwner)
{
    const char* text = "[ads]\n"
                       "accel 4\n"
                       "[keys]\n"
                       "fire space\n"
                       "[ads\n"
                       "simspeed = 1\n";
    shell::settings s = game_settings();
    std::vector<std::string> shell_says = shell::apply_ini(s, text, "c.conf");
    EXPECT_EQ(shell_says, (std::vector<std::string>{"c.conf:2: expected key = value", "c.conf:5: malformed section header"}));
    EXPECT_NE(s.real("ads.simspeed"), 1);  // after a malformed header: no entry
    std::vector<std::string> input_says;
    auto mapping = [](std::string_view sec) { return sec == "input" || sec == "keys" || sec == "pad" || sec == "gpio"; };
    input::parse_ini(text, "c.conf", input_says, mapping);
    EXPECT_EQ(input_says, std::vector<std::string>{"c.conf:4: expected key = value"});
}

TEST(ShellConfig, SavingKeepsTheInputSectionsOfTheFile)
{
    host::memory_files files;
    files.files["/u/relhell.conf"] = "[ads]\naccel = 2\n[keys]\nfire = space ; the big one\n\n[view]\nauto_angle = false\n"
                                     "[pad]\nfire = a\n";
    shell::settings s = game_settings();
    EXPECT_TRUE(shell::load_config(files, {"/u/relhell.conf"}, s).empty());
    s.set("ads.accel", "7");
    ASSERT_EQ(shell::save_config(files, "/u/relhell.conf", s), "");
    const std::string& saved = files.files["/u/relhell.conf"];
    EXPECT_NE(saved.find("\n[keys]\nfire = space ; the big one\n\n[pad]\nfire = a\n"), std::string::npos) << saved;
    EXPECT_NE(saved.find("\naccel = 7\n"), std::string::npos);
    EXPECT_NE(saved.find("\nauto_angle = false\n"), std::string::npos);
    shell::settings back = game_settings();
    EXPECT_TRUE(shell::load_config(files, {"/u/relhell.conf"}, back).empty());
    EXPECT_EQ(back.real("ads.accel"), 7);
    EXPECT_FALSE(back.flag("view.auto_angle"));
}

TEST(ShellConfig, SavedFileReadsBackToTheSameSettings)
{
    shell::settings s = game_settings();
    s.set("ads.simspeed", "tau/3");
    s.set("view.auto_rotate", "true");
    s.set("scores.sort_by", "plasteel");
    std::string text = shell::format_ini(s);
    shell::settings back = game_settings();
    EXPECT_TRUE(shell::apply_ini(back, text, "saved").empty());
    for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(back.text(s.def(i).key), s.text(s.def(i).key)) << s.def(i).key;
    EXPECT_NE(text.find("\n[ads]\n"), std::string::npos);
    EXPECT_NE(text.find("\nsimspeed = 2.0943951023931953\n"), std::string::npos);
    EXPECT_NE(text.find("\n;accel = "), std::string::npos);  // defaults commented out
}

TEST(ShellConfig, SearchOrderSystemThenUserThenCommandLine)
{
    host::memory_files files;
    files.files["/etc/relhell.conf"] = "[ads]\naccel = 1\nrock_density = 1\nsimspeed = 1\n";
    files.files["/home/p/.config/relhell/relhell.conf"] = "[ads]\naccel = 2\nrock_density = 2\n";
    shell::environment env{"/home/p", "", ""};
    std::vector<std::string> paths = {shell::system_config_file, shell::user_config_file(env)};
    shell::settings s = game_settings();
    EXPECT_TRUE(shell::load_config(files, paths, s).empty());
    EXPECT_EQ(shell::apply_override(s, "ads.accel=3"), "");
    EXPECT_EQ(s.real("ads.simspeed"), 1);
    EXPECT_EQ(s.real("ads.rock_density"), 2);
    EXPECT_EQ(s.real("ads.accel"), 3);
    EXPECT_EQ(shell::apply_override(s, "ads.accel"), "--set ads.accel: expected KEY=VALUE");
    EXPECT_EQ(shell::apply_override(s, "ads.accel=99"), "--set ads.accel=99: ads.accel: '99' is outside 0..30");
}

TEST(ShellConfig, XdgPathsAndDataDirectory)
{
    EXPECT_EQ(shell::user_config_file({"/home/p", "/cfg", ""}), "/cfg/relhell/relhell.conf");
    EXPECT_EQ(shell::user_config_file({"/home/p", "", ""}), "/home/p/.config/relhell/relhell.conf");
    EXPECT_EQ(shell::user_config_file({"", "", ""}), "");
    EXPECT_EQ(shell::data_dir({"/home/p", "", "/data"}, ""), "/data/relhell");
    EXPECT_EQ(shell::data_dir({"/home/p", "", ""}, ""), "/home/p/.local/share/relhell");
    EXPECT_EQ(shell::data_dir({"/home/p", "", "/data"}, "/srv/scores"), "/srv/scores");
    // The XDG Base Directory rule: a relative path in these variables is invalid and ignored.
    EXPECT_EQ(shell::user_config_file({"/home/p", "cfg", ""}), "/home/p/.config/relhell/relhell.conf");
    EXPECT_EQ(shell::data_dir({"/home/p", "", "data"}, ""), "/home/p/.local/share/relhell");
}

TEST(ShellConfig, UnreadableFileIsReportedAndTheRestStillLoads)
{
    host::memory_files files;
    files.files["/u/relhell.conf"] = "[ads]\naccel = 7\n";
    shell::settings s = game_settings();
    auto d = shell::load_config(files, {"/missing.conf", "/u/relhell.conf"}, s);
    EXPECT_TRUE(d.empty());
    EXPECT_EQ(s.real("ads.accel"), 7);
    EXPECT_EQ(shell::save_config(files, "/u/relhell.conf", s), "");
    EXPECT_NE(files.files["/u/relhell.conf"].find("\naccel = 7\n"), std::string::npos);
}

}  // namespace
