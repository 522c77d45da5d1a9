// The high-score file against a writer killed at random moments: a child
// process saves two different tables in turn, as fast as it can, and is
// sent SIGKILL after a random delay, a thousand times. After every kill the
// file must read back as exactly one of the two tables, never a broken one.
// This exercises platform/files.cpp (temporary file, fsync, rename) on
// /dev/shm when there is one, else TMPDIR or /tmp. A killed process loses
// nothing already written (the page cache survives it), so what is tested
// is that no reader ever sees a partly written table; tmpfs keeps that
// fast, where a disk's fsync (which a kill cannot interrupt) can take tens
// of milliseconds per round on a loaded machine.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "host/files.h"
#include "shell/highscore.h"
#include "shell/random.h"

namespace {

struct temp_dir {
    temp_dir()
    {
        const char* tmp = std::getenv("TMPDIR");
        std::string base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : tmp && *tmp ? tmp : "/tmp";
        std::string pattern = base + "/relhell-scores-XXXXXX";
        path = mkdtemp(pattern.data()) ? pattern : std::string();
    }
    ~temp_dir()
    {
        if (!path.empty()) std::system(("rm -rf '" + path + "'").c_str());
    }
    std::string path;
};

shell::score_table sample(int which)
{
    shell::score_table t("ads");
    for (int i = 0; i < 10; ++i)
        t.insert({"PLAYER" + std::to_string(i), 1000 * i + which, {1.0 * i + which, 2.0, 3.5}, which ? "ads.accel=4" : "",
                  "hull destroyed " + std::string(200, 'x')});
    return t;
}

[[noreturn]] void write_forever(const std::string& dir, const shell::score_table& a, const shell::score_table& b)
{
    host::file_store& files = host::system_files();
    for (;;) {
        shell::save_scores(files, dir, b);
        shell::save_scores(files, dir, a);
    }
}

TEST(ShellAtomicWrite, TableSurvivesAThousandKilledWriters)
{
    temp_dir dir;
    ASSERT_FALSE(dir.path.empty());
    host::file_store& files = host::system_files();
    const shell::score_table a = sample(0), b = sample(1);
    ASSERT_EQ(shell::save_scores(files, dir.path, a), "");

    // Delays span a few whole saves, so kills land before, inside and
    // after the rename.
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 10; ++i) shell::save_scores(files, dir.path, a);
    auto save_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count() / 10;
    std::uint64_t max_delay_us = static_cast<std::uint64_t>(std::max<long long>(50, 4 * save_us));

    shell::rng random(2026);
    int saw_a = 0, saw_b = 0;
    for (int round = 0; round < 1000; ++round) {
        pid_t child = fork();
        ASSERT_GE(child, 0);
        if (child == 0) write_forever(dir.path, a, b);
        usleep(static_cast<useconds_t>(random.below(max_delay_us)));
        kill(child, SIGKILL);
        int status = 0;
        waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status));

        host::read_result r = files.read(shell::scores_path(dir.path, "ads"));
        ASSERT_EQ(r.status, host::read_status::ok) << r.error;
        shell::score_table got;
        std::string error = shell::parse_scores(r.data, "ads.scores", got);
        ASSERT_EQ(error, "") << "round " << round;
        ASSERT_TRUE(got == a || got == b) << "round " << round;
        (got == a ? saw_a : saw_b)++;
        unlink((shell::scores_path(dir.path, "ads") + ".tmp." + std::to_string(child)).c_str());
    }
    // Both tables were seen, so the kills did land while files were replaced.
    EXPECT_GT(saw_a, 0);
    EXPECT_GT(saw_b, 0);
    std::printf("atomic write: save %lld us, kills within %llu us: %d old, %d new\n", static_cast<long long>(save_us),
                static_cast<unsigned long long>(max_delay_us), saw_a, saw_b);
}

}  // namespace
