// Restoration on every way out: a child process runs the terminal sink on a
// pseudo-terminal and is killed by each signal in turn; the parent checks
// that the child died of that very signal and that the pty's termios and
// screen modes were put back first. Also the fatal path, and normal exit.
#include <gtest/gtest.h>

#include <signal.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <termios.h>

#include <cstring>

#include "../platform/restore.h"
#include "../platform/term.h"
#include "host/system.h"
#include "output_pty.h"

namespace {

using output_test::pty_pair;

enum class ending { signal, fatal, normal_exit };

// In the child: open the sink, draw frames until something ends us.
[[noreturn]] void child_main(const pty_pair& p, int ready_fd, ending how)
{
    rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    int quiet = open("/dev/null", O_WRONLY);
    dup2(quiet, STDERR_FILENO);  // the fatal path's message is expected, not news
    platform::install_exit_handlers();
    platform::term_options o;
    o.out_fd = o.in_fd = p.slave;
    std::string error;
    auto sink = platform::open_term(o, error);
    if (!sink)
        _exit(100);
    render::canvas frame(sink->mode().width, sink->mode().height);
    sink->present(frame.view());
    if (how == ending::fatal)
        host::fatal("test fatal path", 7);
    if (how == ending::normal_exit) {
        // Without closing the sink: the atexit hook restores. The sink stays
        // reachable from a global, so the leak checker has nothing to say.
        static platform::term_sink* kept = sink.release();
        (void)kept;
        std::exit(5);
    }
    char ok = 'r';
    if (write(ready_fd, &ok, 1) != 1)
        _exit(101);
    for (std::uint32_t n = 0;; ++n) {
        frame.row(0)[0] = n;
        sink->present(frame.view());
        usleep(1000);
    }
}

struct outcome {
    int status = 0;
    bool finished = false;
    termios before{}, after{};
    std::string written;
};

outcome run_child(ending how, int sig)
{
    outcome r;
    pty_pair p(12, 5);
    if (!p.ok || tcgetattr(p.slave, &r.before) != 0)
        return r;
    int ready[2];
    if (pipe(ready) != 0)
        return r;
    pid_t pid = fork();
    if (pid == 0) {
        close(ready[0]);
        child_main(p, ready[1], how);
    }
    close(ready[1]);
    p.start_reading();
    if (how == ending::signal) {
        char c = 0;
        if (read(ready[0], &c, 1) == 1)
            kill(pid, sig);
    }
    close(ready[0]);
    for (int i = 0; i < 3000 && !r.finished; ++i) {  // 30 s at most: a loaded machine is slow, not broken
        r.finished = waitpid(pid, &r.status, WNOHANG) == pid;
        if (!r.finished)
            usleep(10000);
    }
    if (!r.finished) {
        kill(pid, SIGKILL);
        waitpid(pid, &r.status, 0);
    }
    tcgetattr(p.slave, &r.after);
    r.written = p.take();
    return r;
}

void expect_restored(const outcome& r)
{
    EXPECT_EQ(r.after.c_lflag, r.before.c_lflag);
    EXPECT_EQ(r.after.c_iflag, r.before.c_iflag);
    EXPECT_EQ(r.after.c_oflag, r.before.c_oflag);
    EXPECT_EQ(std::memcmp(r.after.c_cc, r.before.c_cc, sizeof r.before.c_cc), 0);
    EXPECT_NE(r.before.c_lflag & ICANON, 0u);
    // The screen modes are switched back after the last frame.
    std::size_t leave = r.written.rfind("\x1b[?1049l");
    ASSERT_NE(leave, std::string::npos);
    EXPECT_GT(leave, r.written.rfind("\x1b[?1049h"));
    EXPECT_NE(r.written.find("\x1b[?25h", r.written.rfind("\x1b[?25l")), std::string::npos);
}

class OutputSignal : public ::testing::TestWithParam<int> {};

TEST_P(OutputSignal, TerminalRestoredAndChildDiesOfTheSignal)
{
    int sig = GetParam();
    outcome r = run_child(ending::signal, sig);
    ASSERT_TRUE(r.finished) << "child did not die of signal " << sig;
    ASSERT_TRUE(WIFSIGNALED(r.status)) << "status " << r.status;
    EXPECT_EQ(WTERMSIG(r.status), sig);
    expect_restored(r);
}

INSTANTIATE_TEST_SUITE_P(OutputEvery, OutputSignal,
                         ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGSEGV, SIGBUS, SIGFPE, SIGABRT),
                         [](const ::testing::TestParamInfo<int>& info) {
                             return std::string(sigabbrev_np(info.param));
                         });

TEST(OutputRestore, FatalPathRestoresAndExitsWithItsStatus)
{
    outcome r = run_child(ending::fatal, 0);
    ASSERT_TRUE(r.finished);
    ASSERT_TRUE(WIFEXITED(r.status));
    EXPECT_EQ(WEXITSTATUS(r.status), 7);
    expect_restored(r);
}

TEST(OutputRestore, ExitWithoutClosingRestores)
{
    outcome r = run_child(ending::normal_exit, 0);
    ASSERT_TRUE(r.finished);
    ASSERT_TRUE(WIFEXITED(r.status));
    EXPECT_EQ(WEXITSTATUS(r.status), 5);
    expect_restored(r);
}

TEST(OutputRestore, UndoActionsRunNewestFirstAndOnce)
{
    static std::string order;
    order.clear();
    auto add = [](void* c) { order += *static_cast<const char*>(c); };
    static const char a = 'a', b = 'b', c = 'c';
    int ha = platform::push_undo(add, const_cast<char*>(&a));
    int hb = platform::push_undo(add, const_cast<char*>(&b));
    platform::push_undo(add, const_cast<char*>(&c));
    platform::drop_undo(hb);
    platform::run_undos();
    platform::run_undos();
    EXPECT_EQ(order, "ca");
    platform::drop_undo(ha);  // already run: harmless
}

}  // namespace
