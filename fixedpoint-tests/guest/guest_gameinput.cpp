// The game's own input backends under a real kernel: the game (/tests/relhell) runs with
// --trace, and devices made here drive it; its trace must show the actions. It draws through
// its terminal sink on /dev/tty2 (a few thousand pixels a frame), so that under TCG on a busy
// host it still runs dozens of ticks a second; its screens have tests of their own.
//
//   guest-gameinput evdev    a uinput gamepad (buttons, stick with flat and fuzz, hat) through
//                             the evdev backend; destroyed and re-created 100 times mid-game
//   guest-gameinput hid      a uhid DualShock 4 (hid-sony) and a generic gamepad (hid-generic)
//                             through the hidapi backend (`[input] hid = only`)
//   guest-gameinput gpio     gpio-sim lines, bouncing, through the libgpiod backend
#include <fcntl.h>
#include <linux/input.h>
#include <linux/uinput.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "lib/game_process.h"
#include "lib/gpio_sim.h"
#include "lib/report.h"
#include "lib/uhid_pad.h"

namespace {

using guest::check;
using line_test = std::function<bool(const std::string&)>;

// Generous: the game runs under TCG, ten times slower than on the host, or worse when the host
// is busy. A wait ends as soon as its line is there.
constexpr int start_ms = 90000;
constexpr int step_ms = 30000;

// A game on the framebuffer with a trace; the config text goes to its relhell.conf.
struct traced_game {
    guest::game_process process;
    std::unique_ptr<guest::trace_reader> trace;
    std::size_t at = 0;  // lines before this one are consumed
    std::string log;     // the game's standard error
    long long started_ms = 0;

    bool start(const std::string& name, const std::string& conf) {
        const std::string dir = "/tmp/game-" + name;
        guest::game_launch l;
        l.env = guest::game_env(dir, conf);
        log = l.log_path = "/out/game-" + name + ".log";
        l.stdin_path = "/dev/tty2";
        l.stdout_is_stdin = true;
        l.args = {"--output", "term", "--game", "ads", "--seed", "3", "--data-dir", dir + "/data",
                  "--trace", dir + "/trace.json"};
        trace = std::make_unique<guest::trace_reader>(dir + "/trace.json");
        started_ms = guest::now_ms();
        // A small terminal: the frames cost little, and each unplug/plug cycle needs a few.
        if (int vt = open(l.stdin_path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC); vt >= 0) {
            winsize ws{12, 40, 0, 0};
            ioctl(vt, TIOCSWINSZ, &ws);
            close(vt);
        }
        std::string why;
        if (!check(process.start(l, why), name + ".game-starts", why)) return false;
        return wait(name + ".game-traces", [](const std::string&) { return true; }, start_ms);
    }

    // Waits for a line satisfying t from `at` on; on success `at` moves past it.
    bool wait(const std::string& name, const line_test& t, int ms = step_ms, bool report = true) {
        long i = trace->wait_for(t, at, ms, [this] { return process.running(); });
        if (i >= 0) at = static_cast<std::size_t>(i) + 1;
        if (!report) return i >= 0;
        std::string why = process.running() ? "no such trace line in " + std::to_string(ms) + " ms" : "the game died";
        if (i < 0 && !trace->lines().empty()) why += "; last: " + trace->lines().back();
        return check(i >= 0, name, why);
    }

    std::string last() const { return trace->lines().empty() ? "" : trace->lines().back(); }

    // Waits until n more ticks are traced (input sent before is then surely polled).
    bool ticks(std::size_t n) {
        trace->update();
        return trace->wait_lines(trace->lines().size() + n, step_ms, [this] { return process.running(); });
    }

    bool stop(const std::string& name) {
        trace->update();
        std::printf("INFO %s: %zu ticks traced in %.1f s\n", name.c_str(), trace->lines().size(),
                    (guest::now_ms() - started_ms) / 1000.0);
        const int st = process.stop(SIGTERM, 15000);
        return check(st != -1 && ((WIFEXITED(st) && WEXITSTATUS(st) == 0) || (WIFSIGNALED(st) && WTERMSIG(st) == SIGTERM)),
                     name + ".game-ends-on-sigterm", "wait status " + std::to_string(st));
    }
};

// How many times text occurs in the file at path.
int count_in(const std::string& path, const std::string& text) {
    const std::string all = guest::read_all_text(path);
    int n = 0;
    for (std::size_t at = all.find(text); at != std::string::npos; at = all.find(text, at + 1)) ++n;
    return n;
}

line_test holds(std::string action) {
    return [action](const std::string& l) { return guest::trace_has_action(l, action); };
}
line_test released(std::string action) {
    return [action](const std::string& l) { return !guest::trace_has_action(l, action); };
}
line_test playing() {
    return [](const std::string& l) { return guest::trace_view(l, "playing") && !guest::trace_hold(l); };
}

// ---- evdev: a uinput gamepad ----

class uinput_pad {
public:
    bool create(std::string& why) {
        fd_ = open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd_ < 0) return why = guest::errno_text("/dev/uinput"), false;
        ioctl(fd_, UI_SET_EVBIT, EV_KEY);
        ioctl(fd_, UI_SET_EVBIT, EV_ABS);
        for (int k : {BTN_SOUTH, BTN_EAST, BTN_NORTH, BTN_WEST, BTN_TL, BTN_TR, BTN_SELECT, BTN_START, BTN_MODE})
            ioctl(fd_, UI_SET_KEYBIT, k);
        abs(ABS_X, -32768, 32767, 16, 4096);
        abs(ABS_Y, -32768, 32767, 16, 4096);
        abs(ABS_HAT0X, -1, 1, 0, 0);
        abs(ABS_HAT0Y, -1, 1, 0, 0);
        uinput_setup s{};
        s.id = {BUS_USB, 0x1209, 0x0003, 0x0110};
        std::snprintf(s.name, sizeof s.name, "rh test gamepad");
        if (ioctl(fd_, UI_DEV_SETUP, &s) != 0 || ioctl(fd_, UI_DEV_CREATE) != 0)
            return why = guest::errno_text("UI_DEV_CREATE"), false;
        return true;
    }
    ~uinput_pad() { destroy(); }
    void destroy() {
        if (fd_ < 0) return;
        ioctl(fd_, UI_DEV_DESTROY);
        close(fd_);
        fd_ = -1;
    }
    void send(int type, int code, int value) {
        emit(type, code, value);
        emit(EV_SYN, SYN_REPORT, 0);
    }

private:
    void abs(int code, int min, int max, int fuzz, int flat) {
        ioctl(fd_, UI_SET_ABSBIT, code);
        uinput_abs_setup a{};
        a.code = static_cast<__u16>(code);
        a.absinfo.minimum = min;
        a.absinfo.maximum = max;
        a.absinfo.fuzz = fuzz;
        a.absinfo.flat = flat;
        ioctl(fd_, UI_ABS_SETUP, &a);
    }
    void emit(int type, int code, int value) {
        input_event e{};
        e.type = static_cast<__u16>(type);
        e.code = static_cast<__u16>(code);
        e.value = value;
        if (write(fd_, &e, sizeof e) != sizeof e) std::perror("uinput write");
    }
    int fd_ = -1;
};

// A press and release of one button, each seen in the trace.
bool tap(traced_game& g, uinput_pad& pad, int code, const std::string& action, const std::string& name) {
    pad.send(EV_KEY, code, 1);
    bool ok = g.wait(name + "-press", holds(action));
    pad.send(EV_KEY, code, 0);
    return g.wait(name + "-release", released(action)) && ok;
}

bool stick_is(traced_game& g, const std::string& name, std::function<bool(int, int)> ok) {
    return g.wait(name, [ok](const std::string& l) {
        int x = 0, y = 0;
        return guest::trace_view(l, "playing") && guest::trace_stick(l, x, y) && ok(x, y);
    });
}

int test_evdev() {
    uinput_pad pad;
    std::string why;
    if (!check(pad.create(why), "evdev.pad-created", why)) return guest::exit_status();
    traced_game g;
    if (!g.start("evdev", "")) return guest::exit_status();
    // The title's Play is selected: A (fire + menu_ok) starts the game.
    pad.send(EV_KEY, BTN_SOUTH, 1);
    g.wait("evdev.a-is-menu-ok", holds("menu_ok"));
    pad.send(EV_KEY, BTN_SOUTH, 0);
    if (!g.wait("evdev.play-starts", playing())) return guest::exit_status();
    tap(g, pad, BTN_SOUTH, "fire", "evdev.a-fires");
    tap(g, pad, BTN_TR, "rotate_right", "evdev.right-shoulder-rotates");
    pad.send(EV_ABS, ABS_HAT0Y, -1);
    g.wait("evdev.hat-up-thrusts-up", holds("thrust_up"));
    pad.send(EV_ABS, ABS_HAT0Y, 0);
    g.wait("evdev.hat-centre-releases", released("thrust_up"));
    pad.send(EV_ABS, ABS_X, 32767);
    stick_is(g, "evdev.stick-right", [](int x, int y) { return x > 30000 && y == 0; });
    pad.send(EV_ABS, ABS_Y, -32768);
    stick_is(g, "evdev.stick-up-right", [](int x, int y) { return x > 20000 && y > 20000; });
    // Inside the axis' flat zone (4096 of 32767) the stick reads as centred.
    pad.send(EV_ABS, ABS_X, 3000);
    pad.send(EV_ABS, ABS_Y, -3000);
    stick_is(g, "evdev.stick-in-flat-is-centre", [](int x, int y) { return x == 0 && y == 0; });
    // Jitter within the fuzz (16) is dropped by the kernel: a value 5 away changes nothing,
    // and a full move after it still arrives.
    pad.send(EV_ABS, ABS_X, -32767);
    stick_is(g, "evdev.stick-left", [](int x, int) { return x < -30000; });
    pad.send(EV_ABS, ABS_X, -32762);
    pad.send(EV_ABS, ABS_X, 0);
    pad.send(EV_ABS, ABS_Y, 0);
    stick_is(g, "evdev.stick-back-to-centre", [](int x, int y) { return x == 0 && y == 0; });

    // Unplug and plug the pad mid-game: the game holds, and plays on after a button.
    const double pt_before = guest::trace_number(g.last(), "ship_pt");
    int resumed = 0;
    std::string failure;
    const long long t0 = guest::now_ms();
    for (int i = 0; i < 100; ++i) {
        pad.destroy();
        if (!g.wait("", [](const std::string& l) { return guest::trace_hold(l); }, step_ms, false)) {
            failure = "cycle " + std::to_string(i) + ": no hold after the pad went";
            break;
        }
        if (!pad.create(why)) {
            failure = "cycle " + std::to_string(i) + ": " + why;
            break;
        }
        // A press before the game has opened the new node would be lost: wait for the game's
        // log to say it has the pad (once more per cycle), then press until the hold ends.
        const std::string opened = ": gamepad \"rh test gamepad\"";
        const long long until = guest::now_ms() + step_ms;
        while (count_in(g.log, opened) < i + 2 && g.process.running() && guest::now_ms() < until) guest::sleep_ms(5);
        bool back = false;
        for (int tries = 0; tries < 10 && !back; ++tries) {
            pad.send(EV_KEY, BTN_TL, 1);  // rotate_left: harmless in play (B would open the menu)
            back = g.wait("", playing(), 2000, false);
            pad.send(EV_KEY, BTN_TL, 0);
        }
        if (!back) {
            failure = "cycle " + std::to_string(i) + ": play did not resume; last: " + g.last();
            break;
        }
        ++resumed;
    }
    std::printf("INFO evdev: %d unplug/plug cycles in %.1f s\n", resumed, (guest::now_ms() - t0) / 1000.0);
    check(resumed == 100, "evdev.recreate-100-times", failure);
    check(g.process.running(), "evdev.no-crash-after-recreating", "the game died");
    // Play goes on: the ship's proper time keeps advancing after the last re-creation.
    g.wait("", playing(), step_ms, false);
    g.ticks(30);
    const double pt_after = guest::trace_number(g.last(), "ship_pt");
    check(pt_after > pt_before, "evdev.play-resumes-after-recreating",
          "ship_pt " + std::to_string(pt_before) + " then " + std::to_string(pt_after));
    tap(g, pad, BTN_SOUTH, "fire", "evdev.recreated-pad-fires");
    g.stop("evdev");
    return guest::exit_status();
}

// ---- hidapi: uhid pads ----

// ok_report holds the bottom face button; up_report pushes up (d-pad or stick), which `up`
// must see in a trace line.
int test_hid_pad(const std::string& tag, const guest::pad_spec& spec, const guest::bytes& idle,
                 const guest::bytes& ok_report, const guest::bytes& up_report, const std::string& up_name,
                 const line_test& up) {
    guest::uhid_device dev;
    std::string why;
    if (!check(dev.create(spec, why), tag + ".uhid-created", why)) return 1;
    guest::sleep_ms(300);  // the driver binds and makes /dev/hidrawN
    traced_game g;
    // hid = only: every pad through hidapi, even one a kernel driver has (as hid-sony has the DS4).
    if (!g.start(tag, "[input]\nhid = only\n")) return 1;
    dev.send(idle);
    dev.send(ok_report);
    g.wait(tag + ".button-is-menu-ok", holds("menu_ok"));
    dev.send(idle);
    if (!g.wait(tag + ".play-starts", playing())) return 1;
    dev.send(ok_report);
    g.wait(tag + ".button-fires", holds("fire"));
    dev.send(idle);
    g.wait(tag + ".button-released", released("fire"));
    dev.send(up_report);
    g.wait(tag + ".report-is-" + up_name, up);
    dev.send(idle);
    g.wait(tag + ".idle-report-releases", [](const std::string& l) {
        int x = 1, y = 1;
        return guest::trace_no_actions(l) && guest::trace_stick(l, x, y) && x == 0 && y == 0;
    });
    g.stop(tag);
    return 0;
}

int test_hid() {
    // DualShock 4: cross is A (fire, menu_ok); the hat's up is the d-pad's up.
    test_hid_pad("hid-ds4", guest::dualshock4(), guest::ds4_report(8, 0), guest::ds4_report(8, 0x20),
                 guest::ds4_report(0, 0), "thrust_up", holds("thrust_up"));
    // Generic pad: button 1 is the bottom face button; X and Y are the stick, Y -127 up.
    test_hid_pad("hid-generic", guest::generic_pad(), guest::bytes{0x00, 0, 0}, guest::bytes{0x01, 0, 0},
                 guest::bytes{0x00, 0, 0x81}, "stick-up", [](const std::string& l) {
                     int x = 1, y = 0;
                     return guest::trace_stick(l, x, y) && x == 0 && y > 30000;
                 });
    return guest::exit_status();
}

// ---- libgpiod: gpio-sim lines ----

int test_gpio() {
    guest::gpio_sim_chip chip;
    std::string why;
    if (!check(chip.create("rh-game", "rh-cabinet", {"P1_START", "P1_FIRE", "P1_UP", "P1_LEFT"}, why),
               "gpio.chip-created", why))
        return guest::exit_status();
    // Buttons wire the line to ground (active low, pull-up bias): released = pull-up.
    for (int i = 0; i < 4; ++i) chip.pull(i, true);
    const std::string conf = "[gpio]\nchip = " + chip.device_path() +
                             "\ndebounce_ms = 100\nactive_low = yes\nbias = pull-up\n"
                             "menu_ok = label:P1_START\nstart = label:P1_START\nfire = label:P1_FIRE\n"
                             "thrust_up = label:P1_UP\nthrust_left = label:P1_LEFT\n";
    traced_game g;
    if (!g.start("gpio", conf)) return guest::exit_status();
    chip.pull(0, false);
    g.wait("gpio.start-is-menu-ok", holds("menu_ok"));
    chip.pull(0, true);
    if (!g.wait("gpio.play-starts", playing())) return guest::exit_status();
    chip.pull(2, false);
    g.wait("gpio.up-thrusts", holds("thrust_up"));
    chip.pull(2, true);
    g.wait("gpio.up-released", released("thrust_up"));

    // Bouncing contacts: each press and each release chatters five times; with a 100 ms
    // debounce every press must count once, and no release may be lost. Under TCG on a busy
    // host even sysfs writes are slow, so each burst is timed: one longer than the debounce
    // time would be real presses.
    const std::size_t from = g.at;
    const int presses = 10;
    long long longest_burst = 0;
    auto burst = [&](bool end_high) {
        const long long t0 = guest::now_ms();
        for (int b = 0; b < 5; ++b) chip.pull(1, !end_high), chip.pull(1, end_high);
        chip.pull(1, !end_high);
        chip.pull(1, end_high);
        longest_burst = std::max(longest_burst, guest::now_ms() - t0);
    };
    for (int p = 0; p < presses; ++p) {
        burst(false);
        g.wait("", holds("fire"), step_ms, false);
        guest::sleep_ms(150);
        burst(true);
        g.wait("", released("fire"), step_ms, false);
        guest::sleep_ms(150);
    }
    std::printf("INFO gpio: the longest bounce burst took %lld ms (debounce 100 ms)\n", longest_burst);
    g.ticks(5);
    const int counted = guest::trace_presses(g.trace->lines(), "fire", from, g.trace->lines().size());
    check(counted == presses && longest_burst < 100, "gpio.bouncing-presses-count-once",
          std::to_string(counted) + " presses in the trace for " + std::to_string(presses) + ", longest burst " +
              std::to_string(longest_burst) + " ms");
    check(!guest::trace_has_action(g.last(), "fire"), "gpio.no-release-lost", "fire still held: " + g.last());
    // A tap shorter than the debounce time is still one press and one release.
    const std::size_t tap_from = g.at;
    chip.pull(3, false);
    guest::sleep_ms(3);
    chip.pull(3, true);
    // The release is taken when the debounce time ends: wait for it, then a few ticks more.
    g.wait("", holds("thrust_left"), step_ms, false);
    g.wait("", released("thrust_left"), step_ms, false);
    g.ticks(5);
    const int taps = guest::trace_presses(g.trace->lines(), "thrust_left", tap_from, g.trace->lines().size());
    check(taps == 1 && !guest::trace_has_action(g.last(), "thrust_left"), "gpio.short-tap-press-and-release",
          std::to_string(taps) + " presses; last: " + g.last());
    g.stop("gpio");
    return guest::exit_status();
}

}  // namespace

int main(int argc, char** argv) {
    const std::string what = argc == 2 ? argv[1] : "";
    if (what == "evdev") return test_evdev();
    if (what == "hid") return test_hid();
    if (what == "gpio") return test_gpio();
    std::fprintf(stderr, "usage: guest-gameinput evdev|hid|gpio\n");
    return 2;
}
