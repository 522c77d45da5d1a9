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

namespace {

using guest::check;
using bytes = std::vector<std::uint8_t>;

struct pad_spec {
    std::string tag;
    std::string name;
    std::uint16_t vendor, product;
    bytes descriptor;
    bytes report;  // one input report, report ID included when the descriptor has IDs
    int axis, axis_value, button;  // what evdev must show for `report`
    // Feature reports the driver asks for while binding (report ID -> reply); none = EIO.
    std::function<bytes(std::uint8_t)> feature;
};

void put_le16(bytes& b, std::size_t at, int v) {
    b[at] = static_cast<std::uint8_t>(v & 0xff);
    b[at + 1] = static_cast<std::uint8_t>((v >> 8) & 0xff);
}

// hid-sony refuses a USB DualShock 4 that does not answer feature reports 0x81 (MAC address,
// 7 bytes), 0x02 (motion sensor calibration, 37 bytes) and 0xa3 (versions, 49 bytes).
bytes ds4_feature(std::uint8_t id) {
    if (id == 0x81) return {0x81, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11};
    if (id == 0xa3) {
        bytes b(49, 0);
        b[0] = 0xa3;
        put_le16(b, 35, 0x0100);  // hardware version
        put_le16(b, 41, 0x0200);  // firmware version
        return b;
    }
    if (id != 0x02) return {};
    // Calibration: gyro biases 0, +-8000 per axis at 540 deg/s, accelerometers +-8192 = +-1 g
    // (offsets 1..33, little endian); zero ranges would make the driver divide by zero.
    bytes b(37, 0);
    b[0] = 0x02;
    for (std::size_t at = 7; at <= 15; at += 4) {
        put_le16(b, at, 8000);
        put_le16(b, at + 2, -8000);
    }
    put_le16(b, 19, 540);
    put_le16(b, 21, 540);
    for (std::size_t at = 23; at <= 31; at += 4) {
        put_le16(b, at, 8192);
        put_le16(b, at + 2, -8192);
    }
    return b;
}

pad_spec dualshock4() {
    bytes r(64, 0);
    r[0] = 0x01;                       // report ID
    r[1] = 0x10;                       // LX far left
    r[2] = r[3] = r[4] = 0x80;         // other sticks centred
    r[5] = 0x08 | 0x20;                // hat centred (8) + button 2 (cross)
    // hid-sony maps cross (button 2) to BTN_SOUTH.
    return {"ds4", "Sony Interactive Entertainment Wireless Controller", 0x054c, 0x09cc,
            guest::dualshock4_descriptor(), r, ABS_X, 0x10, BTN_SOUTH, ds4_feature};
}

pad_spec generic_pad() {
    return {"generic", "rh generic gamepad", 0x1209, 0x0001, guest::generic_gamepad_descriptor(),
            bytes{0x01, 100, 0x9c}, ABS_Y, -100, BTN_SOUTH, nullptr};
}

// The uhid side of one device. A thread drains /dev/uhid the whole time: the kernel sends
// START/OPEN/CLOSE, and a GET_REPORT left unanswered would stall the reader for 5 s.
class uhid_device {
public:
    bool create(const pad_spec& spec, std::string& why) {
        fd_ = open("/dev/uhid", O_RDWR | O_CLOEXEC);
        if (fd_ < 0) return why = guest::errno_text("/dev/uhid"), false;
        uhid_event ev{};
        ev.type = UHID_CREATE2;
        std::snprintf(reinterpret_cast<char*>(ev.u.create2.name), sizeof ev.u.create2.name, "%s",
                      spec.name.c_str());
        std::snprintf(reinterpret_cast<char*>(ev.u.create2.phys), sizeof ev.u.create2.phys, "rh-uhid/%s",
                      spec.tag.c_str());
        ev.u.create2.rd_size = static_cast<std::uint16_t>(spec.descriptor.size());
        ev.u.create2.bus = BUS_USB;
        ev.u.create2.vendor = spec.vendor;
        ev.u.create2.product = spec.product;
        std::memcpy(ev.u.create2.rd_data, spec.descriptor.data(), spec.descriptor.size());
        if (write(fd_, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev))
            return why = guest::errno_text("UHID_CREATE2"), false;
        feature_ = spec.feature;
        drain_ = std::thread([this] { drain(); });
        return true;
    }

    bool send(const bytes& report) {
        uhid_event ev{};
        ev.type = UHID_INPUT2;
        ev.u.input2.size = static_cast<std::uint16_t>(report.size());
        std::memcpy(ev.u.input2.data, report.data(), report.size());
        return write(fd_, &ev, sizeof ev) == static_cast<ssize_t>(sizeof ev);
    }

    ~uhid_device() {
        stop_ = true;
        if (drain_.joinable()) drain_.join();
        if (fd_ >= 0) {
            uhid_event ev{};
            ev.type = UHID_DESTROY;
            if (write(fd_, &ev, sizeof ev) < 0) std::perror("UHID_DESTROY");
            close(fd_);
        }
    }

private:
    void drain() {
        while (!stop_) {
            pollfd p{fd_, POLLIN, 0};
            if (poll(&p, 1, 50) != 1) continue;
            uhid_event ev{};
            if (read(fd_, &ev, sizeof ev) <= 0) continue;
            if (ev.type == UHID_GET_REPORT) answer(ev.u.get_report.id, ev.u.get_report.rnum);
        }
    }

    void answer(std::uint32_t request, std::uint8_t report) {
        const bytes data = feature_ ? feature_(report) : bytes{};
        uhid_event reply{};
        reply.type = UHID_GET_REPORT_REPLY;
        reply.u.get_report_reply.id = request;
        reply.u.get_report_reply.err = data.empty() ? EIO : 0;
        reply.u.get_report_reply.size = static_cast<std::uint16_t>(data.size());
        std::memcpy(reply.u.get_report_reply.data, data.data(), data.size());
        if (write(fd_, &reply, sizeof reply) < 0) std::perror("UHID_GET_REPORT_REPLY");
    }

    int fd_ = -1;
    std::function<bytes(std::uint8_t)> feature_;
    std::atomic<bool> stop_{false};
    std::thread drain_;
};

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
