// Device test of uinput and evdev under a real kernel: a virtual keyboard and a virtual gamepad
// (buttons, sticks with flat and fuzz, a hat) created, read back through their event nodes as a
// game reads them, checked for key leaks into the VT, and re-created many times.
//
//   guest-uinput [--recreate N]
#include <fcntl.h>
#include <linux/kd.h>
#include <linux/uinput.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "lib/console.h"
#include "lib/evdev_io.h"
#include "lib/report.h"

namespace {

using guest::check;

constexpr int stick_fuzz = 16;
constexpr int stick_flat = 128;

struct device {
    int uinput = -1;  // the creating side
    int events = -1;  // the reading side, /dev/input/eventN
    std::string node;
};

void emit(int fd, int type, int code, int value) {
    input_event ev{};
    ev.type = static_cast<unsigned short>(type);
    ev.code = static_cast<unsigned short>(code);
    ev.value = value;
    if (write(fd, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev)) std::perror("uinput write");
}

void sync(int fd) { emit(fd, EV_SYN, SYN_REPORT, 0); }

void abs_axis(int fd, int code, int min, int max, int fuzz, int flat) {
    uinput_abs_setup a{};
    a.code = static_cast<unsigned short>(code);
    a.absinfo.minimum = min;
    a.absinfo.maximum = max;
    a.absinfo.fuzz = fuzz;
    a.absinfo.flat = flat;
    ioctl(fd, UI_ABS_SETUP, &a);
}

// Creates the device (keys set up by setup(fd)), then opens its event node found through
// UI_GET_SYSNAME, as a game finds devices by walking sysfs.
template <typename Setup>
bool create(const char* name, unsigned short product, Setup setup, device& d, std::string& why) {
    d.uinput = open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (d.uinput < 0) return why = guest::errno_text("/dev/uinput"), false;
    setup(d.uinput);
    uinput_setup s{};
    s.id = {BUS_USB, 0x1209, product, 1};
    std::snprintf(s.name, sizeof s.name, "%s", name);
    if (ioctl(d.uinput, UI_DEV_SETUP, &s) != 0 || ioctl(d.uinput, UI_DEV_CREATE) != 0)
        return why = guest::errno_text("UI_DEV_CREATE"), false;
    char sys[64] = {};
    if (ioctl(d.uinput, UI_GET_SYSNAME(sizeof sys), sys) < 0) return why = guest::errno_text("UI_GET_SYSNAME"), false;
    d.node = guest::event_node_in(std::string("/sys/devices/virtual/input/") + sys);
    if (d.node.empty()) return why = std::string("no event node under ") + sys, false;
    d.events = open(d.node.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (d.events < 0) return why = guest::errno_text(d.node), false;
    return true;
}

void destroy(device& d) {
    if (d.events >= 0) close(d.events);
    if (d.uinput >= 0) {
        ioctl(d.uinput, UI_DEV_DESTROY);
        close(d.uinput);
    }
    d = device{};
}

void keyboard_keys(int fd) {
    ioctl(fd, UI_SET_EVBIT, EV_KEY);
    for (int k : {KEY_A, KEY_Z, KEY_ENTER, KEY_ESC, KEY_SPACE, KEY_LEFT, KEY_RIGHT, KEY_UP, KEY_DOWN})
        ioctl(fd, UI_SET_KEYBIT, k);
}

void gamepad_keys(int fd) {
    ioctl(fd, UI_SET_EVBIT, EV_KEY);
    for (int b = BTN_SOUTH; b <= BTN_THUMBR; ++b) ioctl(fd, UI_SET_KEYBIT, b);
    ioctl(fd, UI_SET_EVBIT, EV_ABS);
    for (int axis : {ABS_X, ABS_Y, ABS_RX, ABS_RY}) {
        ioctl(fd, UI_SET_ABSBIT, axis);
        abs_axis(fd, axis, -32768, 32767, stick_fuzz, stick_flat);
    }
    for (int axis : {ABS_HAT0X, ABS_HAT0Y}) {
        ioctl(fd, UI_SET_ABSBIT, axis);
        abs_axis(fd, axis, -1, 1, 0, 0);
    }
}

void tap(int fd, int key) {
    emit(fd, EV_KEY, key, 1);
    sync(fd);
    emit(fd, EV_KEY, key, 0);
    sync(fd);
}

void test_keyboard(device& kb) {
    char name[64] = {};
    ioctl(kb.events, EVIOCGNAME(sizeof name), name);
    input_id id{};
    ioctl(kb.events, EVIOCGID, &id);
    check(std::string(name) == "rh test keyboard" && id.bustype == BUS_USB && id.vendor == 0x1209 &&
              id.product == 0x0001,
          "uinput.keyboard-identity", std::string("name '") + name + "'");
    check(guest::has_bit(kb.events, EV_KEY, KEY_A) && guest::has_bit(kb.events, EV_KEY, KEY_ESC) &&
              !guest::has_bit(kb.events, EV_KEY, KEY_B),
          "uinput.keyboard-keybits", "EVIOCGBIT(EV_KEY) does not match the keys set up");
    emit(kb.uinput, EV_KEY, KEY_A, 1);
    sync(kb.uinput);
    const auto down = guest::read_frame(kb.events);
    emit(kb.uinput, EV_KEY, KEY_A, 0);
    sync(kb.uinput);
    const auto up = guest::read_frame(kb.events);
    check(guest::has_event(down, EV_KEY, KEY_A, 1) && guest::has_event(up, EV_KEY, KEY_A, 0),
          "uinput.keyboard-events", "KEY_A press/release not read back from " + kb.node);
}

// Bytes the VT's line discipline received after typing "a" + Enter on kb: waiting up to
// wait_ms for the line to complete (a busy host slows the guest's keyboard work queue).
std::string typed_on_vt(device& kb, int wait_ms) {
    const int tty = open(guest::test_vt, O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (tty < 0) return "<cannot open VT>";
    tcflush(tty, TCIFLUSH);
    tap(kb.uinput, KEY_A);
    tap(kb.uinput, KEY_ENTER);
    guest::read_frame(kb.events, 50);
    std::string got;
    pollfd p{tty, POLLIN, 0};
    char buf[64];
    while (got.find('\n') == std::string::npos && poll(&p, 1, wait_ms) == 1) {
        const ssize_t n = read(tty, buf, sizeof buf);
        if (n <= 0) break;
        got.append(buf, static_cast<std::size_t>(n));
    }
    while (guest::read_frame(kb.events, 20).size() > 0) {
    }
    close(tty);
    return got;
}

// A game keeps keys away from the VT's shell by EVIOCGRAB on its devices or K_OFF on the VT;
// without either the keys land on the VT. All three cases are checked on the real kernel.
void test_key_leaks(device& kb) {
    const std::string free_typing = typed_on_vt(kb, 3000);
    check(free_typing == "a\n", "uinput.keys-reach-vt-without-grab", "VT got '" + free_typing + "'");
    if (check(ioctl(kb.events, EVIOCGRAB, 1) == 0, "uinput.grab", guest::errno_text("EVIOCGRAB"))) {
        const std::string grabbed = typed_on_vt(kb, 1000);
        check(grabbed.empty(), "uinput.no-leak-with-grab", "VT got '" + grabbed + "'");
        ioctl(kb.events, EVIOCGRAB, 0);
    }
    const int tty = open(guest::test_vt, O_RDWR | O_NOCTTY | O_CLOEXEC);
    int mode = 0;
    if (tty >= 0 && ioctl(tty, KDGKBMODE, &mode) == 0 && ioctl(tty, KDSKBMODE, K_OFF) == 0) {
        const std::string off = typed_on_vt(kb, 1000);
        check(off.empty(), "uinput.no-leak-with-k-off", "VT got '" + off + "'");
        ioctl(tty, KDSKBMODE, mode);
    } else {
        check(false, "uinput.no-leak-with-k-off", guest::errno_text("KDSKBMODE"));
    }
    if (tty >= 0) close(tty);
}

void test_gamepad(device& pad) {
    input_absinfo x{}, hat{};
    ioctl(pad.events, EVIOCGABS(ABS_X), &x);
    ioctl(pad.events, EVIOCGABS(ABS_HAT0X), &hat);
    check(x.minimum == -32768 && x.maximum == 32767 && x.fuzz == stick_fuzz && x.flat == stick_flat,
          "uinput.pad-stick-absinfo",
          "ABS_X " + std::to_string(x.minimum) + ".." + std::to_string(x.maximum) + " fuzz " +
              std::to_string(x.fuzz) + " flat " + std::to_string(x.flat));
    check(hat.minimum == -1 && hat.maximum == 1, "uinput.pad-hat-absinfo", "ABS_HAT0X range");
    check(guest::has_bit(pad.events, EV_KEY, BTN_SOUTH) && guest::has_bit(pad.events, EV_KEY, BTN_START) &&
              guest::has_bit(pad.events, EV_ABS, ABS_RY),
          "uinput.pad-bits", "EVIOCGBIT does not match");

    emit(pad.uinput, EV_KEY, BTN_SOUTH, 1);
    emit(pad.uinput, EV_ABS, ABS_X, 1000);
    emit(pad.uinput, EV_ABS, ABS_HAT0X, -1);
    sync(pad.uinput);
    const auto frame = guest::read_frame(pad.events);
    check(guest::has_event(frame, EV_KEY, BTN_SOUTH, 1) && guest::has_event(frame, EV_ABS, ABS_X, 1000) &&
              guest::has_event(frame, EV_ABS, ABS_HAT0X, -1),
          "uinput.pad-events", "button, stick and hat not read back in one frame");

    // The input core drops a change within fuzz/2 of the last value (jitter), so that frame
    // is empty and its SYN_REPORT is not delivered; a large move comes through unchanged.
    emit(pad.uinput, EV_ABS, ABS_X, 1000 + stick_fuzz / 2 - 1);
    sync(pad.uinput);
    emit(pad.uinput, EV_ABS, ABS_X, 5000);
    sync(pad.uinput);
    const auto moved = guest::read_frame(pad.events);
    check(moved.size() == 1 && guest::has_event(moved, EV_ABS, ABS_X, 5000), "uinput.pad-fuzz-filter",
          "expected only ABS_X 5000, got " + std::to_string(moved.size()) + " events");
    input_absinfo now{};
    ioctl(pad.events, EVIOCGABS(ABS_X), &now);
    check(now.value == 5000, "uinput.pad-abs-value", "EVIOCGABS value " + std::to_string(now.value));
}

// Unplug and replug: each new device must get a working event node, as a game that re-scans
// on hot-plug expects.
void test_recreate(int times) {
    int good = 0;
    std::string why;
    for (int i = 0; i < times; ++i) {
        device pad;
        if (create("rh test gamepad", 0x0002, gamepad_keys, pad, why)) {
            emit(pad.uinput, EV_KEY, BTN_EAST, 1);
            sync(pad.uinput);
            if (guest::has_event(guest::read_frame(pad.events), EV_KEY, BTN_EAST, 1)) ++good;
        }
        destroy(pad);
    }
    check(good == times, "uinput.pad-recreate-" + std::to_string(times),
          std::to_string(good) + " of " + std::to_string(times) + " re-created pads worked; " + why);
}

}  // namespace

int main(int argc, char** argv) {
    int recreate = 100;
    if (argc == 3 && std::string(argv[1]) == "--recreate") {
        recreate = std::atoi(argv[2]);
    } else if (argc != 1) {
        std::fprintf(stderr, "usage: guest-uinput [--recreate N]\n");
        return 2;
    }
    std::string why;
    device kb, pad;
    if (check(create("rh test keyboard", 0x0001, keyboard_keys, kb, why), "uinput.keyboard-create", why)) {
        test_keyboard(kb);
        test_key_leaks(kb);
    }
    destroy(kb);
    if (check(create("rh test gamepad", 0x0002, gamepad_keys, pad, why), "uinput.pad-create", why)) test_gamepad(pad);
    destroy(pad);
    test_recreate(recreate);
    return guest::exit_status();
}
