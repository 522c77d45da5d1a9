// libgpiod backend: arcade buttons and sticks on GPIO lines.
//
// Drives: the lines of the [gpio] pin map on one chip (by name, path or
// number; lines by number or by label), requested as inputs with both-edge
// events, active-low and the configured bias. libgpiod 1.6 (Debian 12,
// Raspberry Pi OS bookworm) has no kernel debounce, so edges go through a
// software debouncer; with libgpiod 2.x (built with RH_GPIOD_V2 when
// pkg-config reports it) the kernel debounces and the software one only
// latches taps. Edge times are the kernel's CLOCK_MONOTONIC stamps (kernels
// from 5.7 on; Debian 12 has 6.1).
// Depends on: libgpiod (Debian libgpiod-dev).
// Restores: releases every requested line and closes the chip, so the lines
// return to the kernel as they were (their bias setting with them).
#include <gpiod.h>
#include <grp.h>
#include <poll.h>
#include <sys/stat.h>
#include <time.h>

#include <dirent.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "input/debounce.h"
#include "input_backends.h"

namespace platform {

namespace {

struct line_state {
    unsigned offset = 0;
    std::string name;
    std::uint32_t actions = 0;
    input::debouncer debounce{0};
#ifndef RH_GPIOD_V2
    gpiod_line* line = nullptr;
#endif
};

gpiod_chip* chip = nullptr;
std::vector<line_state> lines;
#ifdef RH_GPIOD_V2
gpiod_line_request* request = nullptr;
gpiod_edge_event_buffer* events = nullptr;
#endif

std::int64_t monotonic_ns()
{
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec;
}

void report(input_context& c)
{
    std::int64_t now = monotonic_ns();
    std::uint32_t held = 0, pressed = 0;
    for (line_state& l : lines) {
        l.debounce.update(now);
        if (l.debounce.level()) held |= l.actions;
        if (l.debounce.take().presses > 0) pressed |= l.actions;
    }
    c.hub->digital_actions(gpio_source, held, pressed);
}

#ifndef RH_GPIOD_V2

int request_flags(const input::pin_map& m)
{
    int flags = m.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
    switch (m.bias) {
    case input::pin_map::bias_kind::pull_up: flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP; break;
    case input::pin_map::bias_kind::pull_down: flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN; break;
    case input::pin_map::bias_kind::disabled: flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE; break;
    case input::pin_map::bias_kind::as_is: break;
    }
    return flags;
}

gpiod_chip* open_chip(const std::string& spec) { return gpiod_chip_open_lookup(spec.c_str()); }

gpiod_line* find_line(gpiod_chip* ch, const input::gpio_pin& pin)
{
    if (pin.line >= 0) return gpiod_chip_get_line(ch, static_cast<unsigned>(pin.line));
    return gpiod_chip_find_line(ch, pin.label.c_str());
}

bool request_lines(input_context& c)
{
    const input::pin_map& m = c.config.gpio;
    gpiod_line_request_config cfg{"relhell", GPIOD_LINE_REQUEST_EVENT_BOTH_EDGES, request_flags(m)};
    for (const input::gpio_pin& pin : m.pins) {
        gpiod_line* line = find_line(chip, pin);
        const char* what = pin.line >= 0 ? nullptr : pin.label.c_str();
        if (!line) {
            std::fprintf(c.log, "gpio: %s: no line %s%s\n", gpiod_chip_name(chip), what ? "labelled " : "",
                         what ? what : std::to_string(pin.line).c_str());
            continue;
        }
        if (gpiod_line_request(line, &cfg, 0) != 0) {
            std::fprintf(c.log, "gpio: line %u: cannot request (%s)\n", gpiod_line_offset(line), std::strerror(errno));
            continue;
        }
        line_state l;
        l.offset = gpiod_line_offset(line);
        l.name = gpiod_line_name(line) ? gpiod_line_name(line) : "";
        l.actions = pin.actions;
        l.debounce = input::debouncer(m.debounce_ns, gpiod_line_get_value(line) == 1);
        l.line = line;
        lines.push_back(l);
    }
    return !lines.empty();
}

void read_edges(line_state& l)
{
    gpiod_line_event batch[16];
    for (;;) {
        int n = gpiod_line_event_read_multiple(l.line, batch, 16);
        for (int i = 0; i < n; ++i) {
            std::int64_t t = std::int64_t{batch[i].ts.tv_sec} * 1'000'000'000 + batch[i].ts.tv_nsec;
            l.debounce.edge(t, batch[i].event_type == GPIOD_LINE_EVENT_RISING_EDGE);
        }
        if (n < 16) return;
    }
}

void poll_lines()
{
    std::vector<pollfd> fds;
    for (line_state& l : lines) fds.push_back(pollfd{gpiod_line_event_get_fd(l.line), POLLIN, 0});
    if (poll(fds.data(), fds.size(), 0) <= 0) return;
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (fds[i].revents & POLLIN) read_edges(lines[i]);
}

void release_lines()
{
    for (line_state& l : lines) gpiod_line_release(l.line);
}

void describe_chip(std::FILE* out, gpiod_chip* ch)
{
    std::fprintf(out, "  %s \"%s\": %u lines\n", gpiod_chip_name(ch), gpiod_chip_label(ch), gpiod_chip_num_lines(ch));
}

const char* line_name(gpiod_chip* ch, const input::gpio_pin& pin, int& offset)
{
    gpiod_line* line = find_line(ch, pin);
    offset = line ? static_cast<int>(gpiod_line_offset(line)) : -1;
    return line && gpiod_line_name(line) ? gpiod_line_name(line) : "";
}

#else  // libgpiod 2.x

gpiod_chip* open_chip(const std::string& spec)
{
    std::string path = spec;
    if (!spec.empty() && spec.find_first_not_of("0123456789") == std::string::npos) path = "/dev/gpiochip" + spec;
    else if (spec.find('/') == std::string::npos) path = "/dev/" + spec;
    return gpiod_chip_open(path.c_str());
}

int find_offset(gpiod_chip* ch, const input::gpio_pin& pin)
{
    return pin.line >= 0 ? pin.line : gpiod_chip_get_line_offset_from_name(ch, pin.label.c_str());
}

gpiod_line_bias bias_of(input::pin_map::bias_kind b)
{
    switch (b) {
    case input::pin_map::bias_kind::pull_up: return GPIOD_LINE_BIAS_PULL_UP;
    case input::pin_map::bias_kind::pull_down: return GPIOD_LINE_BIAS_PULL_DOWN;
    case input::pin_map::bias_kind::disabled: return GPIOD_LINE_BIAS_DISABLED;
    case input::pin_map::bias_kind::as_is: break;
    }
    return GPIOD_LINE_BIAS_AS_IS;
}

bool request_lines(input_context& c)
{
    const input::pin_map& m = c.config.gpio;
    std::vector<unsigned> offsets;
    for (const input::gpio_pin& pin : m.pins) {
        int offset = find_offset(chip, pin);
        if (offset < 0) {
            std::fprintf(c.log, "gpio: no line %s\n", pin.label.c_str());
            continue;
        }
        line_state l;
        l.offset = static_cast<unsigned>(offset);
        l.name = pin.label;
        l.actions = pin.actions;
        offsets.push_back(l.offset);
        lines.push_back(l);
    }
    if (offsets.empty()) return false;
    gpiod_line_settings* s = gpiod_line_settings_new();
    gpiod_line_settings_set_direction(s, GPIOD_LINE_DIRECTION_INPUT);
    gpiod_line_settings_set_edge_detection(s, GPIOD_LINE_EDGE_BOTH);
    gpiod_line_settings_set_bias(s, bias_of(m.bias));
    gpiod_line_settings_set_active_low(s, m.active_low);
    gpiod_line_settings_set_debounce_period_us(s, static_cast<unsigned long>(m.debounce_ns / 1000));
    gpiod_line_config* lc = gpiod_line_config_new();
    gpiod_line_config_add_line_settings(lc, offsets.data(), offsets.size(), s);
    gpiod_request_config* rc = gpiod_request_config_new();
    gpiod_request_config_set_consumer(rc, "relhell");
    request = gpiod_chip_request_lines(chip, rc, lc);
    gpiod_request_config_free(rc);
    gpiod_line_config_free(lc);
    gpiod_line_settings_free(s);
    if (!request) {
        std::fprintf(c.log, "gpio: cannot request the lines (%s)\n", std::strerror(errno));
        lines.clear();
        return false;
    }
    events = gpiod_edge_event_buffer_new(64);
    for (line_state& l : lines)
        l.debounce = input::debouncer(0, gpiod_line_request_get_value(request, l.offset) == GPIOD_LINE_VALUE_ACTIVE);
    return true;
}

void poll_lines()
{
    pollfd fd{gpiod_line_request_get_fd(request), POLLIN, 0};
    while (poll(&fd, 1, 0) > 0 && (fd.revents & POLLIN)) {
        int n = gpiod_line_request_read_edge_events(request, events, 64);
        for (int i = 0; i < n; ++i) {
            gpiod_edge_event* e = gpiod_edge_event_buffer_get_event(events, static_cast<unsigned long>(i));
            for (line_state& l : lines)
                if (l.offset == gpiod_edge_event_get_line_offset(e))
                    l.debounce.edge(static_cast<std::int64_t>(gpiod_edge_event_get_timestamp_ns(e)),
                                    gpiod_edge_event_get_event_type(e) == GPIOD_EDGE_EVENT_RISING_EDGE);
        }
        if (n < 64) return;
    }
}

void release_lines()
{
    if (request) gpiod_line_request_release(request);
    if (events) gpiod_edge_event_buffer_free(events);
    request = nullptr;
    events = nullptr;
}

void describe_chip(std::FILE* out, gpiod_chip* ch)
{
    gpiod_chip_info* info = gpiod_chip_get_info(ch);
    if (!info) return;
    std::fprintf(out, "  %s \"%s\": %zu lines\n", gpiod_chip_info_get_name(info), gpiod_chip_info_get_label(info),
                 gpiod_chip_info_get_num_lines(info));
    gpiod_chip_info_free(info);
}

const char* line_name(gpiod_chip* ch, const input::gpio_pin& pin, int& offset)
{
    offset = find_offset(ch, pin);
    return pin.label.c_str();
}

#endif

}  // namespace

// ", add the user to group 'gpio'" for a chip the user may not open: the
// node's group, as a Raspberry Pi OS system sets it.
static std::string group_hint(const std::string& spec)
{
    std::string path = spec;
    if (!spec.empty() && spec.find_first_not_of("0123456789") == std::string::npos) path = "/dev/gpiochip" + spec;
    else if (spec.find('/') == std::string::npos) path = "/dev/" + spec;
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) return "";
    const group* g = getgrgid(st.st_gid);
    return "; add the user to group '" + (g != nullptr ? std::string(g->gr_name) : std::to_string(st.st_gid)) + "'";
}

bool gpio_open(input_context& c)
{
    if (c.config.gpio.pins.empty()) return true;
    chip = open_chip(c.config.gpio.chip);
    if (!chip) {
        const int error = errno;
        std::fprintf(c.log, "gpio: cannot open chip %s (%s%s)\n", c.config.gpio.chip.c_str(), std::strerror(error),
                     error == EACCES ? group_hint(c.config.gpio.chip).c_str() : "");
        return false;
    }
    if (!request_lines(c)) {
        gpiod_chip_close(chip);
        chip = nullptr;
        return false;
    }
    std::fprintf(c.log, "gpio: %s: %zu lines\n", c.config.gpio.chip.c_str(), lines.size());
    return true;
}

void gpio_poll(input_context& c)
{
    if (!chip) return;
    poll_lines();
    report(c);
}

void gpio_close()
{
    release_lines();
    lines.clear();
    if (chip) gpiod_chip_close(chip);
    chip = nullptr;
}

void gpio_list(std::FILE* out, const input_context& c)
{
    std::fprintf(out, "libgpiod (GPIO chips):\n");
    int shown = 0;
    if (DIR* dir = opendir("/dev")) {
        std::vector<std::string> names;
        while (dirent* e = readdir(dir))
            if (std::strncmp(e->d_name, "gpiochip", 8) == 0) names.push_back(e->d_name);
        closedir(dir);
        std::sort(names.begin(), names.end());
        for (const std::string& n : names)
            if (gpiod_chip* ch = open_chip(n)) {
                describe_chip(out, ch);
                gpiod_chip_close(ch);
                ++shown;
            }
    }
    if (shown == 0) std::fprintf(out, "  none\n");
    const input::pin_map& m = c.config.gpio;
    if (m.pins.empty()) {
        std::fprintf(out, "  pin map: empty (no [gpio] lines in the configuration)\n");
        return;
    }
    static constexpr const char* bias_names[] = {"as-is", "disabled", "pull-up", "pull-down"};
    std::fprintf(out, "  pin map on %s, debounce %lld ms, %s, bias %s:\n", m.chip.c_str(),
                 static_cast<long long>(m.debounce_ns / 1'000'000), m.active_low ? "active-low" : "active-high",
                 bias_names[static_cast<int>(m.bias)]);
    gpiod_chip* ch = open_chip(m.chip);
    for (const input::gpio_pin& pin : m.pins) {
        int offset = pin.line;
        const char* name = ch ? line_name(ch, pin, offset) : "";
        std::string actions;
        for (int a = 0; a < static_cast<int>(input::action::count); ++a)
            if (pin.actions & (1u << a)) actions += std::string(actions.empty() ? "" : ", ") + input::action_name(static_cast<input::action>(a));
        std::string where = !ch ? "chip not found" : offset < 0 ? "not found" : "line " + std::to_string(offset);
        std::fprintf(out, "    %s%s -> %s%s%s: %s\n", pin.line >= 0 ? "line " : "label ",
                     pin.line >= 0 ? std::to_string(pin.line).c_str() : pin.label.c_str(), where.c_str(),
                     *name ? " " : "", name, actions.c_str());
    }
    if (ch) gpiod_chip_close(ch);
}

}  // namespace platform
