// build/relhell and build/relhell-restore-console as a user runs them: exit
// statuses, one-line errors, the automatic choice without a terminal, and
// frames that are a pure function of the options.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "demo/scene.h"

#include "run_program.h"

namespace {

using test_run::beside_tests;
using test_run::result;
using test_run::run;

TEST(OutputMain, ForcedSinkThatCannotStartIsOneLineAndStatus2)
{
    std::string relhell = beside_tests("relhell");
    result fb = run(relhell + " --output fb --fb /nonexistent/fb9");
    EXPECT_EQ(fb.status, 2);
    EXPECT_EQ(fb.out, "relhell: fb: cannot open /nonexistent/fb9: No such file or directory\n");
    result term = run(relhell + " --output term > /dev/null");
    EXPECT_EQ(term.status, 2);
    result drm = run(relhell + " --output drm --drm /nonexistent/card9");
    EXPECT_EQ(drm.status, 2);
    EXPECT_EQ(drm.out, "relhell: drm: cannot open /nonexistent/card9: No such file or directory\n");
    result bad = run(relhell + " --rotate 45");
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(bad.out, "relhell: option --rotate: bad value '45' (see --help)\n");
}

TEST(OutputMain, WithoutTerminalItChoosesPngDumps)
{
    char dir[] = "/tmp/relhell-auto-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    result r = run("cd " + std::string(dir) + " && { " + beside_tests("relhell") + " --frames 2 --size 32x24 > log; }");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("relhell: png relhell-frames/: 32x24"), std::string::npos) << r.out;
    EXPECT_EQ(access((std::string(dir) + "/relhell-frames/frame-000001.png").c_str(), R_OK), 0);
    std::system(("rm -rf '" + std::string(dir) + "'").c_str());
}

TEST(OutputMain, FramesArePureFunctionsOfSeedAndSize)
{
    result r = run(beside_tests("relhell") + " --demo --output null --size 48x32 --frames 3 --seed 7 --hash");
    ASSERT_EQ(r.status, 0) << r.out;
    // The same scene computed here, one tick per frame.
    std::string want = "relhell: null: 48x32, frames dropped\n";
    demo::state s = demo::start(7);
    render::canvas c(48, 32);
    for (int f = 0; f < 3; ++f) {
        demo::step(s, {});
        demo::draw(s, c.view());
        char line[64];
        std::snprintf(line, sizeof line, "frame %d hash %08x\n", f, demo::frame_hash(c.view()));
        want += line;
    }
    EXPECT_EQ(r.out, want);
}

TEST(OutputMain, RestoreToolRefusesWhatIsNoConsole)
{
    result r = run(beside_tests("relhell-restore-console") + " /dev/null");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.out, "relhell-restore-console: /dev/null is not a Linux virtual console\n");
}

}  // namespace
