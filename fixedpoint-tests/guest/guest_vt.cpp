// Device test of a virtual terminal under a real kernel: KD_GRAPHICS and keyboard modes set by
// a console program, and what the kernel does (and does not) give back when it dies.
//
//   guest-vt selftest [TTY]               the checks below, on /dev/tty1 by default
//   guest-vt save FILE [TTY]              records mode, keyboard mode and termios
//   guest-vt expect-same FILE NAME [TTY]  PASS/FAIL NAME: the VT is as recorded
// save and expect-same bracket a run of the game, so its restore-on-signal paths are checked
// with the same code.
#include <fcntl.h>
#include <linux/kd.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "lib/console.h"
#include "lib/report.h"
#include "lib/vt_state.h"

namespace {

// What a full-screen console game does to its VT: graphics mode, keyboard off (no keys reach
// the VT), no echo, no line editing, no signal keys. Not cfmakeraw: a VT has no hardware
// settings, so the kernel keeps its old c_cflag (CS8, parity) whatever is asked.
guest::vt_state game_state(const guest::vt_state& before) {
    guest::vt_state s = before;
    s.display_mode = KD_GRAPHICS;
    s.keyboard_mode = K_OFF;
    s.tio.c_iflag &= ~static_cast<tcflag_t>(ICRNL | IXON | BRKINT | ISTRIP | INPCK);
    s.tio.c_lflag &= ~static_cast<tcflag_t>(ECHO | ICANON | ISIG | IEXTEN);
    s.tio.c_cc[VMIN] = 0;
    s.tio.c_cc[VTIME] = 0;
    return s;
}

// A child takes the VT over as a game would, then is killed with sig before it can restore.
// Returns the VT state found after its death.
bool state_after_killed_child(const std::string& tty, const guest::vt_state& before, int sig,
                              guest::vt_state& after, std::string& why) {
    int ready[2];
    if (pipe(ready) != 0) return why = guest::errno_text("pipe"), false;
    const pid_t pid = fork();
    if (pid < 0) return why = guest::errno_text("fork"), false;
    if (pid == 0) {
        std::string ignored;
        const char ok = guest::write_vt_state(tty, game_state(before), ignored) ? 1 : 0;
        if (write(ready[1], &ok, 1) != 1) _exit(1);
        pause();
        _exit(0);
    }
    close(ready[1]);
    char ok = 0;
    const bool child_ready = read(ready[0], &ok, 1) == 1 && ok == 1;
    close(ready[0]);
    kill(pid, sig);
    waitpid(pid, nullptr, 0);
    if (!child_ready) return why = "the child could not take over the VT", false;
    return guest::read_vt_state(tty, after, why);
}

// Sets the VT to `wanted` and checks that it reads back so.
void expect_state(const std::string& tty, const guest::vt_state& wanted, const std::string& name) {
    guest::vt_state now;
    std::string why;
    if (guest::write_vt_state(tty, wanted, why) && guest::read_vt_state(tty, now, why))
        why = guest::vt_difference(wanted, now);
    guest::check(why.empty(), name, why);
}

int selftest(const std::string& tty) {
    // The VT resets termios when its last file is closed (TTY_DRIVER_RESET_TERMIOS); a shell
    // normally keeps it open, and so does this holder, so termios changes persist as they
    // would under a login shell.
    const int holder = open(tty.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC);
    if (!guest::check(holder >= 0, "vt.open", guest::errno_text(tty))) return 1;
    guest::vt_state before, after;
    std::string why;
    if (!guest::check(guest::read_vt_state(tty, before, why), "vt.read-state", why)) return 1;
    std::printf("vt: %s mode %d kbmode %d\n", tty.c_str(), before.display_mode, before.keyboard_mode);
    guest::check(before.display_mode == KD_TEXT, "vt.text-at-start", "not KD_TEXT");
    guest::check(before.keyboard_mode == K_XLATE || before.keyboard_mode == K_UNICODE, "vt.keyboard-at-start",
                 "keyboard mode " + std::to_string(before.keyboard_mode));

    const auto game = game_state(before);
    expect_state(tty, game, "vt.graphics-k-off");
    expect_state(tty, before, "vt.restore");

    // The kernel keeps KD_GRAPHICS and K_OFF after the owner dies (only termios of a tty
    // nobody has open is reset on the last close): SIGKILL needs an outside restore.
    const bool got = state_after_killed_child(tty, before, SIGKILL, after, why);
    guest::check(got && after.display_mode == KD_GRAPHICS && after.keyboard_mode == K_OFF, "vt.sigkill-keeps-modes",
                 got ? "state after SIGKILL: " + guest::vt_difference(game, after) : why);
    expect_state(tty, before, "vt.restore-after-sigkill");
    close(holder);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "selftest" && argc <= 3) {
        selftest(argc == 3 ? argv[2] : guest::test_vt);
        return guest::exit_status();
    }
    if (cmd == "save" && (argc == 3 || argc == 4)) {
        guest::vt_state s;
        std::string why;
        if (guest::read_vt_state(argc == 4 ? argv[3] : guest::test_vt, s, why) && guest::save_vt_state(argv[2], s))
            return 0;
        std::fprintf(stderr, "guest-vt: cannot save the VT state to %s: %s\n", argv[2], why.c_str());
        return 1;
    }
    if (cmd == "expect-same" && (argc == 4 || argc == 5)) {
        guest::vt_state before, after;
        std::string why;
        if (!guest::load_vt_state(argv[2], before)) why = std::string("cannot read ") + argv[2];
        const bool ok = why.empty() && guest::read_vt_state(argc == 5 ? argv[4] : guest::test_vt, after, why);
        guest::check(ok && guest::vt_difference(before, after).empty(), argv[3],
                     ok ? guest::vt_difference(before, after) : why);
        return guest::exit_status();
    }
    std::fprintf(stderr,
                 "usage: guest-vt selftest [TTY] | save FILE [TTY] | expect-same FILE NAME [TTY]\n");
    return 2;
}
