// The game (/tests/relhell) on a VT under a real kernel: what it does to the console and what
// it must give back, and who may run it.
//
//   guest-gameconsole signals   for SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGSEGV, SIGBUS, SIGFPE,
//                                SIGABRT: the game in graphics mode with the keyboard off,
//                                then the signal; display mode (KDGETMODE), keyboard mode
//                                (KDGKBMODE) and termios must be as before. After SIGKILL,
//                                tools/relhell-restore-console must bring them back.
//   guest-gameconsole keys      a uinput keyboard typed on while the game runs: its keys
//                                reach the game (trace) and never the VT's input queue
//   guest-gameconsole perm      a plain user in the video and input groups plays (fb, evdev,
//                                GPIO); without them the game names the missing permission
// This program holds /dev/tty1 open throughout, as a login shell on it would: a VT resets
// its termios when its last user closes it.
#include <fcntl.h>
#include <linux/input.h>
#include <linux/kd.h>
#include <linux/uinput.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "lib/game_process.h"
#include "lib/gpio_sim.h"
#include "lib/report.h"
#include "lib/sysfs.h"
#include "lib/vt_state.h"

namespace {

using guest::check;
constexpr const char* tty = "/dev/tty1";
constexpr const char* restore_tool = "/tests/relhell-restore-console";

bool vt_taken(const std::string& path) {
    guest::vt_state s;
    std::string why;
    return guest::read_vt_state(path, s, why) && s.display_mode == KD_GRAPHICS && s.keyboard_mode == K_OFF;
}

// The game on tty1 (title screen), once it has the VT in graphics mode with the keyboard off.
bool start_on_vt(guest::game_process& g, const std::string& name, std::vector<std::string> extra = {},
                 const std::string& conf = "") {
    guest::game_launch l;
    l.args = {"--output", "fb", "--seed", "2"};
    l.args.insert(l.args.end(), extra.begin(), extra.end());
    l.env = guest::game_env("/tmp/" + name, conf);
    l.log_path = "/out/" + name + ".log";
    std::string why;
    if (!check(g.start(l, why), name + ".game-starts", why)) return false;
    const long long end = guest::now_ms() + 60000;
    while (!vt_taken(tty) && g.running() && guest::now_ms() < end) guest::sleep_ms(20);
    return check(vt_taken(tty), name + ".vt-graphics-keyboard-off-while-running",
                 g.running() ? "not in 60 s" : "the game ended: " + guest::read_all_text(l.log_path));
}

std::string status_text(int st) {
    if (st == -1) return "still running";
    if (WIFEXITED(st)) return "exit " + std::to_string(WEXITSTATUS(st));
    if (WIFSIGNALED(st)) return std::string("killed by ") + strsignal(WTERMSIG(st));
    return "status " + std::to_string(st);
}

int test_signals() {
    const int fd = open(tty, O_RDWR | O_NOCTTY);
    if (!check(fd >= 0, "console.tty1-open", guest::errno_text(tty))) return 1;
    guest::vt_state before;
    std::string why;
    if (!check(guest::read_vt_state(tty, before, why), "console.state-before", why)) return 1;
    std::printf("INFO console: before kd=%d kb=%d\n", before.display_mode, before.keyboard_mode);
    const struct {
        int sig;
        const char* name;
        bool dies_of_it;  // the fatal ones are re-raised after restoring
    } signals[] = {{SIGINT, "SIGINT", false},   {SIGTERM, "SIGTERM", false}, {SIGHUP, "SIGHUP", false},
                   {SIGQUIT, "SIGQUIT", false}, {SIGSEGV, "SIGSEGV", true},  {SIGBUS, "SIGBUS", true},
                   {SIGFPE, "SIGFPE", true},    {SIGABRT, "SIGABRT", true}};
    for (const auto& s : signals) {
        const std::string name = std::string("console.") + s.name;
        guest::game_process g;
        if (!start_on_vt(g, name)) continue;
        const int st = g.stop(s.sig, 15000);
        check(st != -1 && (!s.dies_of_it || (WIFSIGNALED(st) && WTERMSIG(st) == s.sig)), name + ".game-ends",
              status_text(st));
        guest::vt_state after;
        const bool read = guest::read_vt_state(tty, after, why);
        check(read && guest::vt_difference(before, after).empty(), name + ".kd-kb-termios-restored",
              read ? guest::vt_difference(before, after) : why);
    }
    // SIGKILL cannot be caught: the VT stays taken until the restore tool gives it back.
    {
        guest::game_process g;
        if (start_on_vt(g, "console.SIGKILL")) {
            const int st = g.stop(SIGKILL, 15000);
            check(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL, "console.SIGKILL.game-ends", status_text(st));
            check(vt_taken(tty), "console.SIGKILL.vt-left-taken", "the VT was given back without the tool");
            std::string cmd = std::string(restore_tool) + (before.keyboard_mode == K_XLATE ? " --xlate " : " ") + tty +
                              " > /out/restore-console.log 2>&1";
            check(std::system(cmd.c_str()) == 0, "console.SIGKILL.restore-tool-runs",
                  guest::read_all_text("/out/restore-console.log"));
            guest::vt_state after;
            const bool read = guest::read_vt_state(tty, after, why);
            check(read && after.display_mode == before.display_mode && after.keyboard_mode == before.keyboard_mode,
                  "console.SIGKILL.restore-tool-gives-kd-kb-back",
                  read ? "kd " + std::to_string(after.display_mode) + " kb " + std::to_string(after.keyboard_mode) : why);
            check(read && (after.tio.c_lflag & (ICANON | ECHO | ISIG)) == (ICANON | ECHO | ISIG),
                  "console.SIGKILL.restore-tool-gives-line-mode-back", "c_lflag " + std::to_string(after.tio.c_lflag));
            guest::write_vt_state(tty, before, why);  // the exact termios, for the tests after this
        }
    }
    close(fd);
    return guest::exit_status();
}

// ---- no key leaks ----

class uinput_keyboard {
public:
    bool create(std::string& why) {
        fd_ = open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd_ < 0) return why = guest::errno_text("/dev/uinput"), false;
        ioctl(fd_, UI_SET_EVBIT, EV_KEY);
        ioctl(fd_, UI_SET_EVBIT, EV_REP);
        for (int k = KEY_ESC; k <= KEY_SPACE; ++k) ioctl(fd_, UI_SET_KEYBIT, k);
        uinput_setup s{};
        s.id = {BUS_USB, 0x1209, 0x0004, 1};
        std::snprintf(s.name, sizeof s.name, "rh test keyboard for the game");
        if (ioctl(fd_, UI_DEV_SETUP, &s) != 0 || ioctl(fd_, UI_DEV_CREATE) != 0)
            return why = guest::errno_text("UI_DEV_CREATE"), false;
        return true;
    }
    ~uinput_keyboard() {
        if (fd_ < 0) return;
        ioctl(fd_, UI_DEV_DESTROY);
        close(fd_);
    }
    void key(int code, int value) {
        emit(EV_KEY, code, value);
        emit(EV_SYN, SYN_REPORT, 0);
    }

private:
    void emit(int type, int code, int value) {
        input_event e{};
        e.type = static_cast<__u16>(type);
        e.code = static_cast<__u16>(code);
        e.value = value;
        if (write(fd_, &e, sizeof e) != sizeof e) std::perror("uinput write");
    }
    int fd_ = -1;
};

int queued(int fd) {
    int n = -1;
    return ioctl(fd, FIONREAD, &n) == 0 ? n : -1;
}

int test_keys() {
    const int fd = open(tty, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (!check(fd >= 0, "keys.tty1-open", guest::errno_text(tty))) return 1;
    uinput_keyboard kb;
    std::string why;
    if (!check(kb.create(why), "keys.keyboard-created", why)) return 1;
    guest::sleep_ms(300);
    tcflush(fd, TCIFLUSH);
    guest::game_process g;
    const std::string dir = "/tmp/keys";
    if (!start_on_vt(g, "keys", {"--trace", dir + "/trace.json"})) return 1;
    guest::trace_reader trace(dir + "/trace.json");
    auto alive = [&] { return g.running(); };
    // q and e are rotate_left and rotate_right, v is view: typed letters a shell would echo.
    int seen = 0;
    for (auto [code, action] : {std::pair{KEY_Q, "rotate_left"}, {KEY_E, "rotate_right"}, {KEY_V, "view"}}) {
        const std::size_t from = trace.lines().size();
        kb.key(code, 1);
        const bool down = trace.wait_for([a = std::string(action)](const std::string& l) { return guest::trace_has_action(l, a); },
                                         from, 10000, alive) >= 0;
        kb.key(code, 0);
        const bool up = trace.wait_for([a = std::string(action)](const std::string& l) { return !guest::trace_has_action(l, a); },
                                       from, 10000, alive) >= 0;
        seen += down && up;
    }
    kb.key(KEY_ENTER, 1);
    kb.key(KEY_ENTER, 0);
    guest::sleep_ms(500);
    check(seen == 3, "keys.reach-the-game", std::to_string(seen) + " of 3 keys seen in the trace");
    const int during = queued(fd);
    check(during == 0, "keys.none-queued-on-the-vt-while-running", std::to_string(during) + " bytes queued on tty1");
    const int st = g.stop(SIGTERM, 15000);
    check(st != -1, "keys.game-ends", status_text(st));
    char buf[64];
    const ssize_t leaked = read(fd, buf, sizeof buf);
    check(leaked <= 0, "keys.none-reach-the-vt-after-exit",
          "tty1 read '" + std::string(buf, leaked > 0 ? static_cast<std::size_t>(leaked) : 0) + "'");
    // The control: with the game gone the same keyboard types on the VT again, so the
    // reader above would have seen a leak.
    kb.key(KEY_A, 1);
    kb.key(KEY_A, 0);
    kb.key(KEY_ENTER, 1);
    kb.key(KEY_ENTER, 0);
    std::string typed;
    for (int i = 0; i < 200 && typed.find('\n') == std::string::npos; ++i) {
        const ssize_t n = read(fd, buf, sizeof buf);
        if (n > 0) typed.append(buf, static_cast<std::size_t>(n));
        guest::sleep_ms(10);
    }
    check(typed == "a\n", "keys.vt-gets-keys-again-after-exit", "tty1 read '" + typed + "'");
    close(fd);
    return guest::exit_status();
}

// ---- unprivileged ----

// Debian's ids (base-passwd's video, typical dynamic input and gpio ids): the game names
// groups through getgrgid, so /etc/group is written as a Debian system has it.
constexpr gid_t video_gid = 44, input_gid = 105, gpio_gid = 997;
constexpr int plain_uid = 1000;

bool own(const std::string& path, gid_t gid) {
    return chown(path.c_str(), 0, gid) == 0 && chmod(path.c_str(), 0660) == 0;
}

bool setup_nodes(const std::string& gpio_chip, std::string& why) {
    std::ofstream("/etc/group") << "root:x:0:\nvideo:x:44:\ninput:x:105:\ngpio:x:997:\nplayer:x:1000:\n";
    std::ofstream("/etc/passwd") << "root:x:0:0:root:/root:/bin/sh\nplayer:x:1000:1000::/tmp/perm:/bin/sh\n";
    bool ok = own("/dev/fb0", video_gid) && chown(tty, plain_uid, 0) == 0;  // tty1: the user's login VT
    if (access("/dev/dri/card0", F_OK) == 0) ok = ok && own("/dev/dri/card0", video_gid);
    for (const std::string& e : guest::entries_starting("/dev/input", "event")) ok = ok && own("/dev/input/" + e, input_gid);
    if (!gpio_chip.empty()) ok = ok && own(gpio_chip, gpio_gid);
    if (!ok) why = guest::errno_text("chown/chmod");
    return ok;
}

struct perm_run {
    guest::game_process g;
    std::string log;
};

bool run_as(perm_run& r, const std::string& name, const std::vector<gid_t>& groups, const std::string& conf,
            std::vector<std::string> args) {
    guest::game_launch l;
    l.uid = plain_uid;
    l.groups = groups;
    l.controlling_tty = true;
    l.args = std::move(args);
    l.env = guest::game_env("/tmp/" + name, conf);
    chown(("/tmp/" + name).c_str(), plain_uid, plain_uid);
    chown(("/tmp/" + name + "/data").c_str(), plain_uid, plain_uid);
    r.log = l.log_path = "/out/" + name + ".log";
    std::string why;
    return check(r.g.start(l, why), name + ".starts", why);
}

bool log_has(const std::string& log, const std::string& text) {
    return guest::read_all_text(log).find(text) != std::string::npos;
}

int test_perm() {
    guest::gpio_sim_chip chip;
    std::string why;
    const bool have_gpio = access("/sys/kernel/config/gpio-sim", F_OK) == 0;
    if (have_gpio && !check(chip.create("rh-perm", "rh-perm-buttons", {"P1_FIRE"}, why), "perm.gpio-chip", why))
        return 1;
    if (have_gpio) chip.pull(0, true);
    uinput_keyboard kb;  // an input device the user must (or must not) be able to read
    if (!check(kb.create(why), "perm.keyboard-created", why)) return 1;
    guest::sleep_ms(300);
    if (!check(setup_nodes(have_gpio ? chip.device_path() : "", why), "perm.nodes-owned-as-on-debian", why)) return 1;
    const std::string conf = have_gpio ? "[gpio]\nchip = " + chip.device_path() + "\nfire = label:P1_FIRE\n" : "";

    {  // in video, input and gpio: plays, and its keys and buttons are read
        perm_run r;
        if (run_as(r, "perm.member", {video_gid, input_gid, gpio_gid}, conf,
                   {"--output", "fb", "--seed", "2", "--trace", "/tmp/perm.member/trace.json"})) {
            guest::trace_reader trace("/tmp/perm.member/trace.json");
            auto alive = [&] { return r.g.running(); };
            check(trace.wait_for([](const std::string&) { return true; }, 0, 60000, alive) >= 0, "perm.member.plays",
                  guest::read_all_text(r.log));
            kb.key(KEY_V, 1);
            check(trace.wait_for([](const std::string& l) { return guest::trace_has_action(l, "view"); }, 0, 10000,
                                 alive) >= 0,
                  "perm.member.reads-the-keyboard", guest::read_all_text(r.log));
            kb.key(KEY_V, 0);
            if (have_gpio) {
                chip.pull(0, false);
                check(trace.wait_for([](const std::string& l) { return guest::trace_has_action(l, "fire"); }, 0,
                                     10000, alive) >= 0,
                      "perm.member.reads-the-gpio-button", guest::read_all_text(r.log));
                chip.pull(0, true);
            }
            check(!log_has(r.log, "Permission denied"), "perm.member.no-permission-message", guest::read_all_text(r.log));
            const int st = r.g.stop(SIGTERM, 15000);
            check(st != -1, "perm.member.ends", status_text(st));
        }
    }
    {  // in no group: the screen cannot open, and the message says which group is missing
        perm_run r;
        if (run_as(r, "perm.no-groups", {}, conf, {"--output", "fb", "--frames", "3"})) {
            const int st = r.g.wait_exit(60000);
            check(st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 2, "perm.no-groups.fails", status_text(st));
            check(log_has(r.log, "fb: cannot open /dev/fb0: Permission denied (add the user to group 'video')"),
                  "perm.no-groups.names-group-video", guest::read_all_text(r.log));
            r.g.stop(SIGKILL, 1000);
        }
    }
    {  // in video only: the screen works, the inputs name the missing groups
        perm_run r;
        if (run_as(r, "perm.video-only", {video_gid}, conf, {"--output", "fb", "--seed", "2"})) {
            guest::sleep_ms(100);
            const long long end = guest::now_ms() + 60000;
            while (r.g.running() && !log_has(r.log, "relhell: fb") && guest::now_ms() < end) guest::sleep_ms(50);
            guest::sleep_ms(1000);
            check(r.g.running(), "perm.video-only.plays", guest::read_all_text(r.log));
            check(log_has(r.log, ": Permission denied (add the user to group 'input')"),
                  "perm.video-only.names-group-input", guest::read_all_text(r.log));
            if (have_gpio)
                check(log_has(r.log, "gpio: cannot open chip " + chip.device_path() + " (Permission denied; add the user to group 'gpio')"),
                      "perm.video-only.names-gpio-permission", guest::read_all_text(r.log));
            r.g.stop(SIGTERM, 15000);
        }
    }
    chown(tty, 0, 0);
    return guest::exit_status();
}

}  // namespace

int main(int argc, char** argv) {
    const std::string what = argc == 2 ? argv[1] : "";
    if (what == "signals") return test_signals();
    if (what == "keys") return test_keys();
    if (what == "perm") return test_perm();
    std::fprintf(stderr, "usage: guest-gameconsole signals|keys|perm\n");
    return 2;
}
