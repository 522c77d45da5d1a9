// Gamepads impersonated through /dev/uhid: what the kernel's HID drivers (hid-sony,
// hid-generic) bind as if the pad were plugged in, with the feature reports a driver asks for
// while binding answered. Shared by the hidraw test and the game-level input tests.
#pragma once

#include <fcntl.h>
#include <linux/input.h>
#include <linux/uhid.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "report.h"

namespace guest {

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

// A DualShock 4 (054c:09cc, bound by hid-sony): LX far left and cross held in `report`.
pad_spec dualshock4();
// A DualShock 4 input report (ID 0x01, 64 bytes): sticks centred unless given, hat (0 up ..
// 7 up-left, 8 centred), buttons = byte 5's high nibble (0x10 square, 0x20 cross, 0x40
// circle, 0x80 triangle) | byte 6 << 8 (0x01 L1, 0x02 R1, 0x10 share, 0x20 options).
bytes ds4_report(int hat, unsigned buttons, std::uint8_t lx = 0x80, std::uint8_t ly = 0x80);
// The generic gamepad (1209:0001, hid-generic): 8 buttons, X and Y as signed bytes.
pad_spec generic_pad();

// The uhid side of one device. A thread drains /dev/uhid the whole time: the kernel sends
// START/OPEN/CLOSE, and a GET_REPORT left unanswered would stall the reader for 5 s.
class uhid_device {
public:
    bool create(const pad_spec& spec, std::string& why) {
        fd_ = open("/dev/uhid", O_RDWR | O_CLOEXEC);
        if (fd_ < 0) return why = errno_text("/dev/uhid"), false;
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
            return why = errno_text("UHID_CREATE2"), false;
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

}  // namespace guest
