// evdev backend: keyboards and gamepads from /dev/input/event*.
//
// Drives: every event node that classify() calls a keyboard or a gamepad,
// opened non-blocking, grabbed (EVIOCGRAB) while playing so keys do not
// reach the console; hotplug through inotify on /dev/input.
// Depends on: the kernel evdev ABI only (ioctls EVIOCGBIT, EVIOCGABS,
// EVIOCGID, EVIOCGNAME, EVIOCGKEY, EVIOCGRAB); no library.
// Restores: releases every grab and closes every node (evdev_close), so the
// console gets its keyboard back.
#include <dirent.h>
#include <fcntl.h>
#include <grp.h>
#include <linux/input.h>
#include <sys/inotify.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>

#include "input_backends.h"

namespace platform {

namespace {

static_assert(sizeof(input_event) == 24 || sizeof(input_event) == 16, "struct input_event layout");
constexpr auto host_layout = sizeof(input_event) == 24 ? input::event_layout::time64 : input::event_layout::time32;

struct node {
    std::string path;
    std::string name;
    int fd = -1;
    input_id id{};
    input::device_class kind = input::device_class::ignored;
    input::evdev_caps caps;
    std::unique_ptr<input::evdev_decoder> decoder;
    input::pad_mapping mapping;
    std::uint32_t pad_id = 0;
    bool grabbed = false;
    std::vector<std::uint8_t> pending;
};

std::vector<std::unique_ptr<node>> nodes;
int inotify_fd = -1;

template <std::size_t N>
bool get_bits(int fd, unsigned type, std::bitset<N>& out)
{
    unsigned char bytes[(N + 7) / 8] = {};
    if (ioctl(fd, EVIOCGBIT(type, sizeof bytes), bytes) < 0) return false;
    for (std::size_t i = 0; i < N; ++i) out[i] = (bytes[i / 8] >> (i % 8)) & 1u;
    return true;
}

bool query(int fd, node& n)
{
    char name[128] = {};
    if (ioctl(fd, EVIOCGNAME(sizeof name - 1), name) < 0) std::strcpy(name, "?");
    n.name = name;
    if (ioctl(fd, EVIOCGID, &n.id) < 0) return false;
    if (!get_bits(fd, 0, n.caps.events)) return false;
    if (n.caps.events[EV_KEY]) get_bits(fd, EV_KEY, n.caps.keys);
    if (n.caps.events[EV_ABS]) get_bits(fd, EV_ABS, n.caps.abs);
    for (int a = 0; a < input::ev::abs_count; ++a) {
        input_absinfo info{};
        if (!n.caps.abs[a] || ioctl(fd, EVIOCGABS(a), &info) < 0) continue;
        n.caps.ranges[a] = input::axis_range{info.minimum, info.maximum, info.flat, info.fuzz};
    }
    n.kind = input::classify(n.caps);
    return true;
}

// The device's present state, read after opening and after SYN_DROPPED.
void resync(node& n)
{
    std::bitset<input::ev::key_count> keys;
    unsigned char bytes[input::ev::key_count / 8] = {};
    if (ioctl(n.fd, EVIOCGKEY(sizeof bytes), bytes) >= 0)
        for (int i = 0; i < input::ev::key_count; ++i) keys[i] = (bytes[i / 8] >> (i % 8)) & 1u;
    std::int32_t values[input::ev::abs_count] = {};
    for (int a = 0; a < input::ev::abs_count; ++a) {
        input_absinfo info{};
        if (n.caps.abs[a] && ioctl(n.fd, EVIOCGABS(a), &info) >= 0) values[a] = info.value;
    }
    n.decoder->resync(keys, values);
}

bool is_event_node(const char* name) { return std::strncmp(name, "event", 5) == 0; }

bool already_open(const std::string& path)
{
    for (const auto& n : nodes)
        if (n->path == path) return true;
    return false;
}

// At start a node the user may not read is said once, naming the group that
// may (on hotplug udev may still be setting the permissions: silence).
void say_no_permission(input_context& c, const std::string& path)
{
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) return;
    const group* g = getgrgid(st.st_gid);
    std::fprintf(c.log, "evdev: cannot open %s: %s (add the user to group '%s')\n", path.c_str(), std::strerror(EACCES),
                 g != nullptr ? g->gr_name : std::to_string(st.st_gid).c_str());
}

void add_node(input_context& c, const std::string& path, bool at_start = false)
{
    if (already_open(path)) return;
    int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        if (at_start && errno == EACCES) say_no_permission(c, path);
        return;  // no permission yet (udev may still be setting it) or gone
    }
    auto n = std::make_unique<node>();
    n->path = path;
    // With `--input hid` the pads are read as raw HID; evdev keeps keyboards.
    bool ok = query(fd, *n);
    if (!ok || n->kind == input::device_class::ignored || (c.hid_only && n->kind == input::device_class::gamepad)) {
        close(fd);
        return;
    }
    n->fd = fd;
    n->decoder = std::make_unique<input::evdev_decoder>(n->caps);
    resync(*n);
    if (c.config.grab) {
        n->grabbed = ioctl(fd, EVIOCGRAB, 1) == 0;
        if (!n->grabbed) std::fprintf(c.log, "evdev: %s: cannot grab (%s); keys may reach the console\n", path.c_str(), std::strerror(errno));
    }
    if (n->kind == input::device_class::gamepad) {
        input::joystick_numbering numbering(n->caps);
        input::pad_guid guid = input::make_guid(n->id.bustype, n->id.vendor, n->id.product, n->id.version);
        n->mapping = mapping_for(c, guid, input::mapping_from_kernel_codes(numbering.button_of_key, input::ev::key_count,
                                                                           numbering.axis_of_abs, input::ev::abs_count,
                                                                           numbering.hats));
        n->pad_id = next_pad_id(1);
        c.evdev_pads.insert(std::uint32_t{n->id.vendor} << 16 | n->id.product);
        c.hub->pad_added(n->pad_id, n->name);
    }
    std::fprintf(c.log, "evdev: %s: %s \"%s\"\n", path.c_str(), input::device_class_name(n->kind), n->name.c_str());
    nodes.push_back(std::move(n));
}

void remove_node(input_context& c, std::size_t i)
{
    node& n = *nodes[i];
    if (n.grabbed) ioctl(n.fd, EVIOCGRAB, 0);
    close(n.fd);
    if (n.pad_id) c.hub->pad_removed(n.pad_id);
    std::fprintf(c.log, "evdev: %s: gone\n", n.path.c_str());
    nodes.erase(nodes.begin() + static_cast<std::ptrdiff_t>(i));
}

void scan(input_context& c)
{
    DIR* dir = opendir("/dev/input");
    if (!dir) return;
    while (dirent* e = readdir(dir))
        if (is_event_node(e->d_name)) add_node(c, std::string("/dev/input/") + e->d_name, true);
    closedir(dir);
}

// inotify: a node appears (IN_CREATE), becomes readable once udev sets its
// mode (IN_ATTRIB), or vanishes (IN_DELETE; reads then fail with ENODEV).
void hotplug(input_context& c)
{
    alignas(inotify_event) char buffer[4096];
    for (;;) {
        ssize_t got = read(inotify_fd, buffer, sizeof buffer);
        if (got <= 0) return;
        for (ssize_t at = 0; at < got;) {
            auto* e = reinterpret_cast<inotify_event*>(buffer + at);
            if (e->len > 0 && is_event_node(e->name) && (e->mask & (IN_CREATE | IN_ATTRIB)))
                add_node(c, std::string("/dev/input/") + e->name);
            at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
        }
    }
}

}  // namespace

bool evdev_drain(int fd, input::evdev_decoder& d, std::vector<std::uint8_t>& pending, std::FILE* log)
{
    return evdev_drain(fd, d, pending, log, {});
}

bool evdev_drain(int fd, input::evdev_decoder& d, std::vector<std::uint8_t>& pending, std::FILE* log,
                 const std::function<void()>& on_frame)
{
    std::uint8_t buffer[64 * sizeof(input_event)];
    std::vector<input::raw_event> events;
    std::string error;
    for (;;) {
        ssize_t got = read(fd, buffer, sizeof buffer);
        if (got < 0) return errno == EAGAIN || errno == EINTR;
        if (got == 0) return false;  // end of a stand-in stream; a real node never says 0
        pending.insert(pending.end(), buffer, buffer + got);
        events.clear();
        std::size_t used = input::decode_events(pending, host_layout, events);
        pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(used));
        for (const input::raw_event& e : events) {
            std::uint64_t frames = d.frames();
            if (!d.feed(e, error) && log) std::fprintf(log, "%s\n", error.c_str());
            if (on_frame && d.frames() != frames) on_frame();
        }
        if (d.needs_resync()) return true;  // the caller reads the device's state
    }
}

bool evdev_read_pad(int fd, input::evdev_decoder& d, std::vector<std::uint8_t>& pending, const input::pad_mapping& m,
                    std::uint32_t pad_id, input::hub& hub, std::FILE* log)
{
    // The hub marks a button pressed when one state has it and the one before
    // did not, so every frame's state goes in, not only the last one's.
    auto report = [&] { hub.pad_state(pad_id, input::apply_mapping(m, d.joystick())); };
    bool alive = evdev_drain(fd, d, pending, log, report);
    report();
    return alive;
}

bool evdev_open(input_context& c)
{
    inotify_fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (inotify_fd >= 0 && inotify_add_watch(inotify_fd, "/dev/input", IN_CREATE | IN_ATTRIB) < 0) {
        std::fprintf(c.log, "evdev: no hotplug: cannot watch /dev/input (%s)\n", std::strerror(errno));
        close(inotify_fd);
        inotify_fd = -1;
    }
    scan(c);
    return true;
}

void evdev_poll(input_context& c)
{
    if (inotify_fd >= 0) hotplug(c);
    std::uint32_t held = 0, pressed = 0;
    for (std::size_t i = 0; i < nodes.size();) {
        node& n = *nodes[i];
        bool pad = n.kind == input::device_class::gamepad;
        bool alive = pad ? evdev_read_pad(n.fd, *n.decoder, n.pending, n.mapping, n.pad_id, *c.hub, c.log)
                         : evdev_drain(n.fd, *n.decoder, n.pending, c.log);
        if (!alive) {
            remove_node(c, i);
            continue;
        }
        if (n.decoder->needs_resync()) {
            resync(n);
            if (pad) c.hub->pad_state(n.pad_id, input::apply_mapping(n.mapping, n.decoder->joystick()));
        }
        if (!pad) {
            held |= input::actions_from_keys(n.decoder->keys(), c.config.map);
            pressed |= input::actions_from_keys(n.decoder->take_pressed(), c.config.map);
        }
        ++i;
    }
    c.hub->digital_actions(keyboard_source, held, pressed);
}

void evdev_close()
{
    for (auto& n : nodes) {
        if (n->grabbed) ioctl(n->fd, EVIOCGRAB, 0);
        close(n->fd);
    }
    nodes.clear();
    if (inotify_fd >= 0) close(inotify_fd);
    inotify_fd = -1;
}

void evdev_list(std::FILE* out, input_context& c)
{
    std::fprintf(out, "evdev (/dev/input/event*):\n");
    DIR* dir = opendir("/dev/input");
    if (!dir) {
        std::fprintf(out, "  none: /dev/input: %s\n", std::strerror(errno));
        return;
    }
    std::vector<std::string> paths;
    while (dirent* e = readdir(dir))
        if (is_event_node(e->d_name)) paths.push_back(std::string("/dev/input/") + e->d_name);
    closedir(dir);
    std::sort(paths.begin(), paths.end());
    if (paths.empty()) std::fprintf(out, "  none\n");
    for (const std::string& path : paths) {
        int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) {
            std::fprintf(out, "  %s: cannot open (%s)\n", path.c_str(), std::strerror(errno));
            continue;
        }
        node n;
        bool ok = query(fd, n);
        close(fd);
        if (!ok) {
            std::fprintf(out, "  %s: not an input device\n", path.c_str());
            continue;
        }
        std::fprintf(out, "  %s: %04x:%04x \"%s\": %s", path.c_str(), n.id.vendor, n.id.product, n.name.c_str(),
                     input::device_class_name(n.kind));
        if (n.kind == input::device_class::gamepad) {
            input::pad_guid guid = input::make_guid(n.id.bustype, n.id.vendor, n.id.product, n.id.version);
            const input::pad_mapping* m = c.db.find(guid);
            c.evdev_pads.insert(std::uint32_t{n.id.vendor} << 16 | n.id.product);
            std::fprintf(out, ", GUID %s, mapped by %s\n", input::guid_text(guid).c_str(),
                         m ? ("GameControllerDB \"" + m->name + "\"").c_str() : "its kernel button codes");
        } else if (n.kind == input::device_class::keyboard) {
            std::fprintf(out, ", keys per [keys]\n");
        } else {
            std::fprintf(out, " (not a keyboard or gamepad)\n");
        }
    }
}

}  // namespace platform
