// Device test of a gamepad on a real USB bus under a real kernel: a USB gadget (configfs, f_hid)
// on dummy_hcd's loopback controller enumerates like a plugged-in pad, usbhid binds it, and
// hidapi and libusb must then see what they see of real hardware: bus USB, the manufacturer
// and serial strings, and the reports the pad sends.
#include <fcntl.h>
#include <hidapi/hidapi.h>
#include <libusb.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "lib/hid_descriptors.h"
#include "lib/report.h"
#include "lib/sysfs.h"

namespace {

using guest::check;
using bytes = std::vector<std::uint8_t>;

constexpr std::uint16_t vendor = 0x1209, product = 0x0002;
constexpr const char* manufacturer = "Relative Hell";
constexpr const char* product_name = "rh USB gamepad";
constexpr const char* serial = "RH0001";
const std::string gadget = "/sys/kernel/config/usb_gadget/rhpad";

bool make_dirs(const std::vector<std::string>& dirs) {
    for (const auto& d : dirs)
        if (mkdir(d.c_str(), 0755) != 0) return false;
    return true;
}

// The gadget: one configuration with one HID function carrying the generic pad's descriptor;
// binding it to dummy_udc.0 plugs it into dummy_hcd's root hub.
bool plug_in(std::string& why) {
    const std::string fn = gadget + "/functions/hid.usb0", cfg = gadget + "/configs/c.1",
                      str = gadget + "/strings/0x409";
    if (!make_dirs({gadget, str, cfg, fn})) return why = guest::errno_text("mkdir in " + gadget), false;
    const auto desc = guest::generic_gamepad_descriptor();
    const bool ok = guest::write_file(gadget + "/idVendor", std::to_string(vendor)) &&
                    guest::write_file(gadget + "/idProduct", std::to_string(product)) &&
                    guest::write_file(gadget + "/bcdUSB", "0x0200") &&
                    guest::write_file(str + "/manufacturer", manufacturer) &&
                    guest::write_file(str + "/product", product_name) &&
                    guest::write_file(str + "/serialnumber", serial) &&
                    guest::write_file(fn + "/protocol", "0") && guest::write_file(fn + "/subclass", "0") &&
                    guest::write_file(fn + "/report_length", "3") &&
                    guest::write_file(fn + "/report_desc", std::string(desc.begin(), desc.end())) &&
                    symlink(fn.c_str(), (cfg + "/hid.usb0").c_str()) == 0 &&
                    guest::write_file(gadget + "/UDC", "dummy_udc.0");
    if (!ok) why = guest::errno_text("configuring " + gadget);
    return ok;
}

void unplug() {
    guest::write_file(gadget + "/UDC", "\n");
    unlink((gadget + "/configs/c.1/hid.usb0").c_str());
    for (const char* d : {"/configs/c.1", "/functions/hid.usb0", "/strings/0x409", ""})
        rmdir((gadget + d).c_str());
}

// The pad's /dev/hidrawN once usbhid has bound it (3 s at most: enumeration is asynchronous).
std::string find_hidraw() {
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "0003:%04X:%04X.", vendor, product);
    for (int tries = 0; tries < 300; ++tries) {
        for (const auto& dev : guest::entries_starting("/sys/bus/hid/devices", prefix))
            for (const auto& raw : guest::entries_starting("/sys/bus/hid/devices/" + dev + "/hidraw", "hidraw"))
                if (access(("/dev/" + raw).c_str(), R_OK) == 0) return "/dev/" + raw;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return "";
}

std::string narrow(const wchar_t* w) {
    std::string s;
    for (; w && *w; ++w) s += static_cast<char>(*w < 128 ? *w : '?');
    return s;
}

void test_hidapi_identity(const std::string& hidraw) {
    hid_device_info* list = hid_enumerate(vendor, product);
    const hid_device_info* mine = nullptr;
    for (auto* i = list; i; i = i->next)
        if (hidraw == i->path) mine = i;
    if (check(mine != nullptr, "usbpad.hidapi-enumerate", "hid_enumerate does not list " + hidraw)) {
        check(mine->bus_type == HID_API_BUS_USB && narrow(mine->manufacturer_string) == manufacturer &&
                  narrow(mine->serial_number) == serial && narrow(mine->product_string) == product_name,
              "usbpad.hidapi-usb-strings",
              "bus " + std::to_string(mine->bus_type) + ", manufacturer '" + narrow(mine->manufacturer_string) +
                  "', serial '" + narrow(mine->serial_number) + "'");
    }
    hid_free_enumeration(list);
}

// The gadget's side writes one report to /dev/hidg0; hidapi reads it on the host side.
void test_report(const std::string& hidraw) {
    hid_device* h = hid_open_path(hidraw.c_str());
    if (!check(h != nullptr, "usbpad.hidapi-open", "hid_open_path failed")) return;
    const bytes report = {0x05, 0x7f, 0x81};  // buttons 1 and 3, X right, Y up
    const int g = open("/dev/hidg0", O_RDWR | O_CLOEXEC);
    bool sent = false;
    if (g >= 0) {
        // A write blocks until usbhid polls the interrupt endpoint; bound it.
        pollfd p{g, POLLOUT, 0};
        sent = poll(&p, 1, 2000) == 1 && write(g, report.data(), report.size()) == static_cast<ssize_t>(report.size());
    }
    check(sent, "usbpad.gadget-send", guest::errno_text("/dev/hidg0"));
    bytes got(64);
    const int n = hid_read_timeout(h, got.data(), got.size(), 3000);
    got.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    check(got == report, "usbpad.hidapi-report", "hid_read_timeout returned " + std::to_string(n) + " bytes");
    if (g >= 0) close(g);
    hid_close(h);
}

std::string string_descriptor(libusb_device_handle* h, std::uint8_t index) {
    unsigned char buf[128] = {};
    const int n = libusb_get_string_descriptor_ascii(h, index, buf, sizeof buf);
    return n > 0 ? std::string(reinterpret_cast<char*>(buf), static_cast<std::size_t>(n)) : "";
}

// libusb sees the same device on the USB bus, with its descriptors.
void test_libusb() {
    libusb_context* ctx = nullptr;
    if (!check(libusb_init(&ctx) == 0, "usbpad.libusb-init", "libusb_init failed")) return;
    libusb_device** list = nullptr;
    const ssize_t count = libusb_get_device_list(ctx, &list);
    std::string found;
    for (ssize_t i = 0; i < count; ++i) {
        libusb_device_descriptor d{};
        if (libusb_get_device_descriptor(list[i], &d) != 0 || d.idVendor != vendor || d.idProduct != product) continue;
        libusb_device_handle* h = nullptr;
        if (libusb_open(list[i], &h) == 0) {
            found = string_descriptor(h, d.iManufacturer) + "/" + string_descriptor(h, d.iSerialNumber);
            libusb_close(h);
        } else {
            found = "<cannot open>";
        }
    }
    libusb_free_device_list(list, 1);
    libusb_exit(ctx);
    check(found == std::string(manufacturer) + "/" + serial, "usbpad.libusb-descriptors",
          found.empty() ? "device not in libusb's list" : "strings '" + found + "'");
}

}  // namespace

int main() {
    std::string why;
    if (!check(plug_in(why), "usbpad.gadget", why)) {
        unplug();
        return guest::exit_status();
    }
    const std::string hidraw = find_hidraw();
    if (check(!hidraw.empty(), "usbpad.hidraw-node", "usbhid made no hidraw node")) {
        std::printf("usbpad: %s\n", hidraw.c_str());
        if (check(hid_init() == 0, "usbpad.hidapi-init", "hid_init failed")) {
            test_hidapi_identity(hidraw);
            test_report(hidraw);
            hid_exit();
        }
        test_libusb();
    }
    unplug();
    return guest::exit_status();
}
