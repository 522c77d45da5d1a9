// The undo registry and the signal handlers that run it; also host::fatal.
//
// Drives: nothing itself. Depends on: POSIX signals. Restores: whatever the
// sinks registered, on every way out that a process can catch (SIGKILL
// cannot be caught: tools/relhell-restore-console is for that).
#include "restore.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "host/system.h"

namespace platform {
namespace {

struct undo_slot {
    std::atomic<undo_fn> fn{nullptr};
    void* context = nullptr;
};

constexpr int max_undos = 16;
undo_slot undos[max_undos];
std::atomic<int> undo_count{0};

constexpr int caught_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGSEGV, SIGBUS, SIGFPE, SIGABRT};

// A separate stack, so a stack overflow (SIGSEGV at the guard page) can
// still run the undo actions.
alignas(16) char signal_stack[64 * 1024];

void on_signal(int sig)
{
    // SA_RESETHAND has already put the default action back; the re-raised
    // signal is blocked until this handler returns, then takes its course.
    int saved_errno = errno;
    run_undos();
    raise(sig);
    errno = saved_errno;
}

void run_undos_at_exit() { run_undos(); }

}  // namespace

int push_undo(undo_fn fn, void* context)
{
    int handle = undo_count.load();
    if (handle >= max_undos) {
        std::fputs("relhell: too many console undo actions\n", stderr);
        std::abort();
    }
    undos[handle].context = context;
    undos[handle].fn.store(fn);
    undo_count.store(handle + 1);
    return handle;
}

void drop_undo(int handle)
{
    if (handle < 0 || handle >= max_undos)
        return;
    undos[handle].fn.store(nullptr);
    // Shrink the stack past slots that are already empty.
    int n = undo_count.load();
    while (n > 0 && undos[n - 1].fn.load() == nullptr)
        --n;
    undo_count.store(n);
}

void run_undos()
{
    for (int i = undo_count.load() - 1; i >= 0; --i) {
        // exchange: an action interrupted by a second signal never runs twice.
        undo_fn fn = undos[i].fn.exchange(nullptr);
        if (fn != nullptr)
            fn(undos[i].context);
    }
    undo_count.store(0);
}

void install_exit_handlers()
{
    static bool installed = false;
    if (installed)
        return;
    installed = true;

    stack_t stack{};
    stack.ss_sp = signal_stack;
    stack.ss_size = sizeof signal_stack;
    sigaltstack(&stack, nullptr);

    struct sigaction action {};
    action.sa_handler = on_signal;
    action.sa_flags = SA_RESETHAND | SA_ONSTACK;
    sigemptyset(&action.sa_mask);
    for (int sig : caught_signals)
        sigaction(sig, &action, nullptr);
    std::atexit(run_undos_at_exit);
}

}  // namespace platform

namespace host {

void fatal(const char* message, int status)
{
    platform::run_undos();
    std::fflush(stdout);
    std::fprintf(stderr, "relhell: %s\n", message);
    std::fflush(stderr);
    _exit(status);
}

}  // namespace host
