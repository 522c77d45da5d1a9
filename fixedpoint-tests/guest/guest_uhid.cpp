// Device test of uhid, hidraw, the HID drivers' evdev nodes and hidapi under a real kernel: a
// DualShock 4 (bound by hid-sony, as a real one is) and a generic gamepad (hid-generic),
// impersonated through /dev/uhid, must appear as /dev/hidrawN with their descriptor, and a
// report sent must come out of hidraw, evdev and hidapi's hidraw backend (libudev walking
// sysfs, no udevd).
#include <dirent.h>
#include <fcntl.h>
#include <hidapi/hidapi.h>
#include <linux/hidraw.h>
#include <linux/input.h>
#include <linux/uhid.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "lib/evdev_io.h"
#include "lib/hid_descriptors.h"
#include "lib/report.h"
#include "lib/sysfs.h"
#include "lib/uhid_pad.h"

namespace {

using guest::check;
using guest::bytes;
using guest::pad_spec;
using guest::uhid_device;
using guest::dualshock4;
using guest::generic_pad;

// The sysfs directory of the HID device BUS:VENDOR:PRODUCT.N, waiting up to 3 s for it and
// for its hidraw child.
std::string hid_sysfs_dir(const pad_spec& spec, std::string& hidraw) {
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "%04X:%04X:%04X.", BUS_USB, spec.vendor, spec.product);
    for (int tries = 0; tries < 300; ++tries) {
        if (DIR* d = opendir("/sys/bus/hid/devices")) {
            std::string found;
            while (const dirent* e = readdir(d))
                if (std::string(e->d_name).rfind(prefix, 0) == 0) found = std::string("/sys/bus/hid/devices/") + e->d_name;
            closedir(d);
            if (!found.empty()) {
                if (DIR* h = opendir((found + "/hidraw").c_str())) {
                    while (const dirent* e = readdir(h))
                        if (std::string(e->d_name).rfind("hidraw", 0) == 0) hidraw = std::string("/dev/") + e->d_name;
                    closedir(h);
                }
                if (!hidraw.empty() && access(hidraw.c_str(), R_OK) == 0) return found;
                hidraw.clear();
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return "";
}

// The evdev node the driver made for the pad itself, SYSDIR/input/inputN/eventM with the
// device's name (hid-sony adds "... Motion Sensors" and "... Touchpad" devices beside it).
std::string evdev_node(const std::string& sys_dir, const std::string& name) {
    for (int tries = 0; tries < 300; ++tries) {
        if (DIR* d = opendir((sys_dir + "/input").c_str())) {
            std::string input;
            while (const dirent* e = readdir(d)) {
                const std::string dir = sys_dir + "/input/" + e->d_name;
                if (std::string(e->d_name).rfind("input", 0) == 0 && guest::read_line(dir + "/name") == name) input = dir;
            }
            closedir(d);
            if (!input.empty()) return guest::event_node_in(input);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return "";
}

void check_identity(int raw, const pad_spec& spec, const std::string& t) {
    hidraw_devinfo info{};
    char name[256] = {};
    const bool ok = ioctl(raw, HIDIOCGRAWINFO, &info) == 0 && ioctl(raw, HIDIOCGRAWNAME(sizeof name), name) >= 0;
    check(ok && info.bustype == BUS_USB && static_cast<std::uint16_t>(info.vendor) == spec.vendor &&
              static_cast<std::uint16_t>(info.product) == spec.product && spec.name == name,
          t + "rawinfo", std::string("name '") + name + "'");
    int size = 0;
    hidraw_report_descriptor rd{};
    bool same = ioctl(raw, HIDIOCGRDESCSIZE, &size) == 0 && size == static_cast<int>(spec.descriptor.size());
    rd.size = static_cast<std::uint32_t>(size);
    same = same && ioctl(raw, HIDIOCGRDESC, &rd) == 0 &&
           std::memcmp(rd.value, spec.descriptor.data(), spec.descriptor.size()) == 0;
    check(same, t + "descriptor", "HIDIOCGRDESC differs (size " + std::to_string(size) + ")");
}

bytes read_raw(int fd, int timeout_ms) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) != 1) return {};
    bytes buf(256);
    const ssize_t n = read(fd, buf.data(), buf.size());
    buf.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return buf;
}

bool hidapi_finds(const pad_spec& spec, const std::string& hidraw) {
    bool found = false;
    hid_device_info* list = hid_enumerate(spec.vendor, spec.product);
    for (auto* i = list; i; i = i->next) found = found || hidraw == i->path;
    hid_free_enumeration(list);
    return found;
}

void test_pad(const pad_spec& spec) {
    const std::string t = "uhid." + spec.tag + ".";
    uhid_device dev;
    std::string why;
    if (!check(dev.create(spec, why), t + "create", why)) return;
    std::string hidraw;
    const std::string sys = hid_sysfs_dir(spec, hidraw);
    if (!check(!sys.empty(), t + "hidraw-node", "no hidraw node for the device")) return;
    std::printf("uhid: %s is %s (%s)\n", spec.tag.c_str(), hidraw.c_str(), sys.c_str());
    const int raw = open(hidraw.c_str(), O_RDWR | O_CLOEXEC);
    if (!check(raw >= 0, t + "hidraw-open", guest::errno_text(hidraw))) return;
    check_identity(raw, spec, t);
    const std::string node = evdev_node(sys, spec.name);
    const int ev = node.empty() ? -1 : open(node.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    check(ev >= 0, t + "evdev-node", "the HID driver made no event node named '" + spec.name + "'");
    check(hidapi_finds(spec, hidraw), t + "hidapi-enumerate", "hid_enumerate does not list " + hidraw);
    hid_device* h = hid_open_path(hidraw.c_str());
    check(h != nullptr, t + "hidapi-open", "hid_open_path failed");

    check(dev.send(spec.report), t + "send", guest::errno_text("UHID_INPUT2"));
    check(read_raw(raw, 3000) == spec.report, t + "hidraw-report", "hidraw did not return the report as sent");
    if (ev >= 0) {
        const auto frame = guest::read_frame(ev, 3000);
        check(guest::has_event(frame, EV_ABS, spec.axis, spec.axis_value) &&
                  guest::has_event(frame, EV_KEY, spec.button, 1),
              t + "evdev-report", "axis/button of the report not seen on " + node);
        close(ev);
    }
    if (h) {
        bytes got(256);
        const int n = hid_read_timeout(h, got.data(), got.size(), 3000);
        got.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
        check(got == spec.report, t + "hidapi-report", "hid_read_timeout returned " + std::to_string(n) + " bytes");
        hid_close(h);
    }
    close(raw);
}

}  // namespace

int main() {
    if (!check(hid_init() == 0, "uhid.hidapi-init", "hid_init failed")) return 1;
    test_pad(dualshock4());
    test_pad(generic_pad());
    hid_exit();
    return guest::exit_status();
}
