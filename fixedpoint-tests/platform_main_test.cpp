// build/relhell's platform glue as a user runs it: the input mapping comes
// from the same configuration file as the settings (--config FILE too), and
// a run on a sink that shows nothing (null, png, raw) opens no input device.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "run_program.h"

namespace {

using test_run::result;

result run(const std::string& args) { return test_run::run_relhell(args, "/tmp/relhell-platform-test-data"); }

// A configuration file with a binding and a bad line in the input's own
// sections: the binding shows in --list-inputs, the bad line is reported by
// whoever reads the input mapping.
std::string write_config(const char* name)
{
    std::string path = "/tmp/relhell-platform-" + std::to_string(getpid()) + name;
    std::ofstream(path) << "[ads]\naccel = 4\n[keys]\nfire = x\nview = nosuchkey\n";
    return path;
}

}  // namespace

TEST(PlatformMain, ListInputsReadsTheBindingsOfConfigFile)
{
    std::string conf = write_config("-list.conf");
    result r = run("--list-inputs --config " + conf);
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("configuration: /etc/relhell.conf, " + conf), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" x=fire"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(conf + ":5:"), std::string::npos) << r.out;  // the bad key name, with file and line
    std::remove(conf.c_str());
}

// An arcade panel bound as README's example binds it (directions, fire,
// start, coin) works the menus as a pad does; a [gpio] section that binds
// menu actions itself keeps exactly those.
TEST(PlatformMain, ArcadeLinesWorkTheMenusUnlessTheConfigurationBindsThem)
{
    std::string conf = "/tmp/relhell-platform-" + std::to_string(getpid()) + "-gpio.conf";
    std::ofstream(conf) << "[gpio]\nthrust_up = 17\nthrust_left = 22\nfire = 24\nview = 26\nstart = 25\ncoin = 5\n";
    result r = run("--list-inputs --config " + conf);
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("line 17 -> chip not found: thrust_up, menu_up\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("line 22 -> chip not found: thrust_left, menu_left\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("line 24 -> chip not found: fire, menu_ok\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("line 26 -> chip not found: view, menu_back\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("line 25 -> chip not found: start\n"), std::string::npos) << r.out;
    std::ofstream(conf) << "[gpio]\nthrust_up = 17\nfire = 24\nmenu_ok = 23\n";
    r = run("--list-inputs --config " + conf);
    EXPECT_NE(r.out.find("line 17 -> chip not found: thrust_up\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("line 24 -> chip not found: fire\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("line 23 -> chip not found: menu_ok\n"), std::string::npos) << r.out;
    std::remove(conf.c_str());
}

// Every complaint about the configuration file, the shell's (settings) and
// the input layer's (bindings) alike, is one line in one format:
// "relhell: FILE:LINE: SECTION.KEY: problem" for a bad value and
// "relhell: FILE:LINE: unknown key 'SECTION.KEY'" for a key nobody reads.
TEST(PlatformMain, ConfigurationMessagesShareOnePrefixAndFormat)
{
    std::string conf = "/tmp/relhell-platform-" + std::to_string(getpid()) + "-format.conf";
    std::ofstream(conf) << "[ads]\naccel = 400\nnosuch = 1\n[keys]\nfire = x\nview = nosuchkey\nwarp = x\n"
                           "[input]\ngrab = sometimes\n";
    std::string out = run("--list-inputs --config " + conf).out + run("--headless --game ads --ticks 1 --config " + conf).out;
    const std::regex format("relhell: " + conf + ":[0-9]+: ([a-z_]+\\.[a-z_]+: .+|unknown key '[a-z_]+\\.[a-z_]+')");
    std::istringstream lines(out);
    int reported = 0;
    for (std::string line; std::getline(lines, line);) {
        if (line.find(conf + ":") == std::string::npos) continue;
        ++reported;
        EXPECT_TRUE(std::regex_match(line, format)) << line;
    }
    for (const char* at : {":2: ads.accel: ", ":3: unknown key 'ads.nosuch'", ":6: keys.view: no key named 'nosuchkey'",
                           ":7: unknown key 'keys.warp'", ":9: input.grab: expected yes or no"})
        EXPECT_NE(out.find("relhell: " + conf + at), std::string::npos) << at << "\n" << out;
    // Five lines from the headless run (it checks the input mapping too),
    // the input layer's three from --list-inputs.
    EXPECT_EQ(reported, 8) << out;
    std::remove(conf.c_str());
}

// A headless run reads the input mapping as an interactive one does, so a
// bad binding in the configuration file is reported there too.
TEST(PlatformMain, HeadlessRunsReportBadBindings)
{
    std::string conf = write_config("-headless.conf");
    result r = run("--headless --game ads --ticks 1 --config " + conf);
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("relhell: " + conf + ":5: keys.view: no key named 'nosuchkey'"), std::string::npos) << r.out;
    std::remove(conf.c_str());
}

TEST(PlatformMain, NullAndDumpRunsOpenNoInputDevice)
{
    std::string conf = write_config("-null.conf");
    char dir[] = "/tmp/relhell-platform-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    std::string d(dir);
    for (const std::string& sink : {std::string("--output null"), "--output png --dump-dir " + d, "--output raw --dump-dir " + d}) {
        for (const char* mode : {"", " --demo"}) {
            result r = run(sink + mode + " --frames 2 --size 32x24 --config " + conf);
            EXPECT_EQ(r.status, 0) << sink << mode << ": " << r.out;
            // The input layer would report every source it opens or fails to
            // open (evdev, hid, usb, gpio); the bad [keys] line is still
            // reported, once, since the mapping is read without opening anything.
            for (const char* source : {"evdev:", "hid", "usb", "gpio"})
                EXPECT_EQ(r.out.find(source), std::string::npos) << sink << mode << ": " << r.out;
            const std::string bad = "relhell: " + conf + ":5: keys.view: no key named 'nosuchkey'\n";
            const std::size_t at = r.out.find(bad);
            EXPECT_NE(at, std::string::npos) << sink << mode << ": " << r.out;
            if (at != std::string::npos) {
                EXPECT_EQ(r.out.find(bad, at + 1), std::string::npos) << r.out;
            }
        }
    }
    std::system(("rm -rf '" + std::string(dir) + "'").c_str());
    std::remove(conf.c_str());
}
