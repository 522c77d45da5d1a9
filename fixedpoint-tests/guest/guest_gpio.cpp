// Device test of GPIO under a real kernel: a gpio-sim chip with named button lines, read through
// libgpiod (v1 uAPI, as the game does) and through the v2 uAPI with the kernel's debouncer;
// the pulls toggled from sysfs stand in for buttons, bouncing ones included.
#include <fcntl.h>
#include <gpiod.h>
#include <linux/gpio.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "lib/gpio_sim.h"
#include "lib/report.h"

namespace {

using guest::check;

constexpr const char* chip_label = "rh-buttons";
const std::vector<std::string> line_names = {"P1_BUTTON_A", "P1_BUTTON_B", "P1_START", "LAMP_A"};
constexpr int button_a = 0, button_b = 1, lamp = 3;

// Guest time is host time under TCG, so a busy host stretches everything: wait up to 3 s for
// the edges a test expects, then 400 ms more for any extra one that must not be there.
constexpr int settle_ms = 3000, extra_ms = 400;

// Edge events of a libgpiod line, 1 rising, 0 falling (-1: timestamp went backwards).
std::vector<int> v1_edges(gpiod_line* line, std::size_t expected) {
    std::vector<int> out;
    timespec last{0, 0};
    for (;;) {
        const int timeout_ms = out.size() < expected ? settle_ms : extra_ms;
        const timespec wait{timeout_ms / 1000, (timeout_ms % 1000) * 1000000L};
        if (gpiod_line_event_wait(line, &wait) != 1) return out;
        gpiod_line_event ev{};
        if (gpiod_line_event_read(line, &ev) != 0) return out;
        // Timestamps must not go backwards, or a debouncer downstream would mis-order.
        const bool ordered = ev.ts.tv_sec > last.tv_sec || (ev.ts.tv_sec == last.tv_sec && ev.ts.tv_nsec >= last.tv_nsec);
        last = ev.ts;
        out.push_back(ordered ? ev.event_type == GPIOD_LINE_EVENT_RISING_EDGE : -1);
    }
}

std::string edges_text(const std::vector<int>& e) {
    std::string s;
    for (const int v : e) s += v == 1 ? 'R' : v == 0 ? 'F' : '?';
    return s.empty() ? "none" : s;
}

void test_chip_and_names() {
    gpiod_chip* chip = gpiod_chip_open_by_label(chip_label);
    if (!check(chip != nullptr, "gpio.chip-by-label", std::string("no chip labelled ") + chip_label)) return;
    check(gpiod_chip_num_lines(chip) == line_names.size(), "gpio.num-lines",
          std::to_string(gpiod_chip_num_lines(chip)) + " lines");
    bool named = true;
    for (std::size_t i = 0; i < line_names.size(); ++i) {
        gpiod_line* l = gpiod_chip_find_line(chip, line_names[i].c_str());
        named = named && l && gpiod_line_offset(l) == i;
    }
    check(named, "gpio.line-names", "gpiod_chip_find_line does not find every line at its offset");
    gpiod_chip_close(chip);
}

void test_v1_edges(guest::gpio_sim_chip& sim) {
    gpiod_chip* chip = gpiod_chip_open(sim.device_path().c_str());
    gpiod_line* line = chip ? gpiod_chip_get_line(chip, button_a) : nullptr;
    if (!check(line && gpiod_line_request_both_edges_events(line, "rh-test") == 0, "gpio.v1-request",
               guest::errno_text("gpiod_line_request_both_edges_events"))) {
        if (chip) gpiod_chip_close(chip);
        return;
    }
    for (int i = 0; i < 3; ++i) {
        sim.pull(button_a, true);
        sim.pull(button_a, false);
    }
    const auto presses = v1_edges(line, 6);
    check(edges_text(presses) == "RFRFRF", "gpio.v1-press-release", "edges " + edges_text(presses));
    // A contact bouncing on press and on release: every edge is delivered, in order, and the
    // last one is the release, so a debouncer above it cannot lose the release.
    for (const bool level : {true, false, true, false, true, false, true, false, true, false}) sim.pull(button_a, level);
    const auto bounced = v1_edges(line, 10);
    check(edges_text(bounced) == "RFRFRFRFRF", "gpio.v1-bounce-every-edge", "edges " + edges_text(bounced));
    check(gpiod_line_get_value(line) == 0, "gpio.v1-released-level", "line not low after the release");
    gpiod_line_release(line);
    gpiod_chip_close(chip);
}

// Requests `offset` through the v2 uAPI with both edges and the kernel's software debounce.
int v2_debounced_line(const std::string& chip_path, int offset, unsigned period_us) {
    const int chip = open(chip_path.c_str(), O_RDWR | O_CLOEXEC);
    if (chip < 0) return -1;
    gpio_v2_line_request req{};
    req.offsets[0] = static_cast<unsigned>(offset);
    req.num_lines = 1;
    std::snprintf(req.consumer, sizeof req.consumer, "rh-test");
    req.config.flags = GPIO_V2_LINE_FLAG_INPUT | GPIO_V2_LINE_FLAG_EDGE_RISING | GPIO_V2_LINE_FLAG_EDGE_FALLING;
    req.config.num_attrs = 1;
    req.config.attrs[0].attr.id = GPIO_V2_LINE_ATTR_ID_DEBOUNCE;
    req.config.attrs[0].attr.debounce_period_us = period_us;
    req.config.attrs[0].mask = 1;
    const int r = ioctl(chip, GPIO_V2_GET_LINE_IOCTL, &req);
    close(chip);
    return r == 0 ? req.fd : -1;
}

std::string v2_edges(int fd, std::size_t expected) {
    std::string out;
    pollfd p{fd, POLLIN, 0};
    while (poll(&p, 1, out.size() < expected ? settle_ms : extra_ms) == 1) {
        gpio_v2_line_event ev{};
        if (read(fd, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev)) break;
        out += ev.id == GPIO_V2_LINE_EVENT_RISING_EDGE ? 'R' : 'F';
    }
    return out.empty() ? "none" : out;
}

// With a 200 ms debounce period (long, so that a host pausing the guest mid-burst does not
// split it), a burst of toggles microseconds apart that settles high is one press, and one
// settling low is one release. extra_ms must exceed the period to see a second edge.
void test_v2_debounce(guest::gpio_sim_chip& sim) {
    const int fd = v2_debounced_line(sim.device_path(), button_b, 200000);
    if (!check(fd >= 0, "gpio.v2-debounce-request", guest::errno_text("GPIO_V2_GET_LINE_IOCTL"))) return;
    for (const bool level : {true, false, true, false, true}) sim.pull(button_b, level);
    const std::string press = v2_edges(fd, 1);
    for (const bool level : {false, true, false, true, false}) sim.pull(button_b, level);
    const std::string release = v2_edges(fd, 1);
    check(press == "R" && release == "F", "gpio.v2-debounced-press-release", "press " + press + ", release " + release);
    close(fd);
}

void test_output(guest::gpio_sim_chip& sim) {
    gpiod_chip* chip = gpiod_chip_open(sim.device_path().c_str());
    gpiod_line* line = chip ? gpiod_chip_get_line(chip, lamp) : nullptr;
    const bool requested = line && gpiod_line_request_output(line, "rh-test", 0) == 0;
    bool ok = requested && sim.driven_value(lamp) == 0;
    ok = ok && gpiod_line_set_value(line, 1) == 0 && sim.driven_value(lamp) == 1;
    ok = ok && gpiod_line_set_value(line, 0) == 0 && sim.driven_value(lamp) == 0;
    check(ok, "gpio.output-lamp", "the lamp line is not driven as set");
    if (requested) gpiod_line_release(line);
    if (chip) gpiod_chip_close(chip);
}

}  // namespace

int main() {
    guest::gpio_sim_chip sim;
    std::string why;
    if (!check(sim.create("rh", chip_label, line_names, why), "gpio.sim-chip", why)) return 1;
    std::printf("gpio: %s with %zu lines\n", sim.device_path().c_str(), line_names.size());
    test_chip_and_names();
    test_v1_edges(sim);
    test_v2_debounce(sim);
    test_output(sim);
    return guest::exit_status();
}
