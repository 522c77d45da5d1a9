// hidapi backend: gamepads read as raw HID reports.
//
// Drives: DualShock 4 and DualSense (USB report 0x01), Switch Pro
// Controller (switched to full report 0x30 over USB), and any HID device
// whose top collection is a Game Pad or Joystick (decoded from its report
// descriptor). By default only pads that evdev does not already read (no
// kernel driver), or every pad with `--input hid`.
// Depends on: hidapi (Debian libhidapi-dev), its hidraw backend unless built
// with HIDAPI=hidapi-libusb; the descriptor of a generic pad comes from
// sysfs (hidapi 0.13 has no call for it) or hid_get_report_descriptor on
// 0.14 and later.
// Restores: closes every device and calls hid_exit (hid_close_all via
// hid_close). The Switch Pro is left in full report mode, which it leaves
// itself when unplugged.
#include <hidapi.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>

#include "input/hid_pads.h"
#include "input_backends.h"

namespace platform {

namespace {

constexpr std::int64_t rescan_interval_ns = 2'000'000'000;

struct pad {
    std::string path;
    std::string name;
    hid_device* dev = nullptr;
    input::pad_kind kind = input::pad_kind::generic_hid;
    input::hid_layout layout;
    input::pad_mapping mapping;
    std::uint32_t pad_id = 0;
    int errors_logged = 0;
};

std::vector<std::unique_ptr<pad>> pads;
bool initialised = false;
std::int64_t next_scan_ns = 0;

std::string narrow(const wchar_t* w)
{
    std::string s;
    for (; w && *w; ++w) s += *w < 128 ? static_cast<char>(*w) : '?';
    return s;
}

bool is_gamepad(const hid_device_info* d)
{
    if (input::pad_kind_of(d->vendor_id, d->product_id) != input::pad_kind::generic_hid) return true;
    return d->usage_page == input::usage_page_desktop && (d->usage == input::usage_gamepad || d->usage == input::usage_joystick);
}

bool wanted(const input_context& c, const hid_device_info* d)
{
    if (!is_gamepad(d)) return false;
    if (input::pad_kind_of(d->vendor_id, d->product_id) == input::pad_kind::xbox360) return false;  // not HID: libusb.cpp
    return c.hid_only || !c.evdev_pads.count(std::uint32_t{d->vendor_id} << 16 | d->product_id);
}

bool load_descriptor(pad& p, std::FILE* log)
{
    std::vector<std::uint8_t> bytes;
#if HID_API_VERSION >= HID_API_MAKE_VERSION(0, 14, 0)
    bytes.resize(HID_API_MAX_REPORT_DESCRIPTOR_SIZE);
    int got = hid_get_report_descriptor(p.dev, bytes.data(), bytes.size());
    if (got < 0) bytes.clear();
    else bytes.resize(static_cast<std::size_t>(got));
#else
    read_hidraw_descriptor("/", p.path, bytes);
#endif
    std::string error;
    if (bytes.empty()) {
        std::fprintf(log, "hidapi: %s: no report descriptor readable\n", p.path.c_str());
        return false;
    }
    if (!input::parse_hid_descriptor(bytes, p.layout, error)) {
        std::fprintf(log, "hidapi: %s: %s\n", p.path.c_str(), error.c_str());
        return false;
    }
    return true;
}

// USB handshake of the Switch Pro (0x80 0x02), no USB timeout (0x80 0x04),
// then subcommand 0x03 "input report mode" with argument 0x30 (full reports).
void start_switch_pro(hid_device* dev, std::FILE* log)
{
    const unsigned char handshake[] = {0x80, 0x02}, usb_only[] = {0x80, 0x04};
    const unsigned char full_mode[] = {0x01, 0x00, 0x00, 0x01, 0x40, 0x40, 0x00, 0x01, 0x40, 0x40, 0x03, 0x30};
    if (hid_write(dev, handshake, sizeof handshake) < 0 || hid_write(dev, usb_only, sizeof usb_only) < 0 ||
        hid_write(dev, full_mode, sizeof full_mode) < 0)
        std::fprintf(log, "hidapi: Switch Pro: setup write failed: %s\n", narrow(hid_error(dev)).c_str());
}

void add_pad(input_context& c, const hid_device_info* d)
{
    auto p = std::make_unique<pad>();
    p->path = d->path;
    p->kind = input::pad_kind_of(d->vendor_id, d->product_id);
    p->name = narrow(d->product_string);
    if (p->name.empty()) p->name = input::pad_kind_name(p->kind);
    p->dev = hid_open_path(d->path);
    if (!p->dev) {
        std::fprintf(c.log, "hidapi: %s: cannot open (permissions?)\n", d->path);
        return;
    }
    hid_set_nonblocking(p->dev, 1);
    if (p->kind == input::pad_kind::generic_hid && !load_descriptor(*p, c.log)) {
        hid_close(p->dev);
        return;
    }
    if (p->kind == input::pad_kind::switch_pro) start_switch_pro(p->dev, c.log);
    input::pad_guid guid = input::make_guid(d->bus_type == HID_API_BUS_BLUETOOTH ? 5 : 3, d->vendor_id, d->product_id, 0);
    p->mapping = mapping_for(c, guid, generic_hid_mapping());
    p->pad_id = next_pad_id(2);
    c.hub->pad_added(p->pad_id, p->name);
    std::fprintf(c.log, "hidapi: %s: %s \"%s\"\n", p->path.c_str(), input::pad_kind_name(p->kind), p->name.c_str());
    pads.push_back(std::move(p));
}

void scan(input_context& c)
{
    hid_device_info* all = hid_enumerate(0, 0);
    for (hid_device_info* d = all; d; d = d->next) {
        if (!wanted(c, d)) continue;
        bool open = false;
        for (const auto& p : pads) open |= p->path == d->path;
        if (!open) add_pad(c, d);
    }
    hid_free_enumeration(all);
}

bool decode(pad& p, std::span<const std::uint8_t> report, input::joystick_state& j, std::string& error)
{
    switch (p.kind) {
    case input::pad_kind::dualshock4: return input::decode_dualshock4(report, j, error);
    case input::pad_kind::dualsense: return input::decode_dualsense(report, j, error);
    case input::pad_kind::switch_pro: return input::decode_switch_pro(report, j, error);
    case input::pad_kind::xbox360: return input::decode_xbox360(report, j, error);
    case input::pad_kind::generic_hid: return input::decode_generic(report, p.layout, j, error);
    }
    return false;
}

// Reads every waiting report; false when the device is gone.
bool drain(input_context& c, pad& p)
{
    std::uint8_t report[256];
    for (;;) {
        int got = hid_read(p.dev, report, sizeof report);
        if (got < 0) return false;
        if (got == 0) return true;
        input::joystick_state j;
        std::string error;
        if (decode(p, std::span<const std::uint8_t>(report, static_cast<std::size_t>(got)), j, error)) {
            c.hub->pad_state(p.pad_id, input::apply_mapping(p.mapping, j));
        } else if (error != "ignored" && p.errors_logged < 5) {
            ++p.errors_logged;  // a pad that sends garbage is reported, not allowed to flood the log
            std::fprintf(c.log, "hidapi: %s: %s\n", p.path.c_str(), error.c_str());
        }
    }
}

}  // namespace

bool read_hidraw_descriptor(const std::string& root, const std::string& hidraw_path, std::vector<std::uint8_t>& out)
{
    std::size_t slash = hidraw_path.rfind('/');
    std::string node = slash == std::string::npos ? hidraw_path : hidraw_path.substr(slash + 1);
    if (node.rfind("hidraw", 0) != 0) return false;
    std::ifstream in(root + "sys/class/hidraw/" + node + "/device/report_descriptor", std::ios::binary);
    if (!in) return false;
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (out.size() > 4096) out.resize(4096);  // the HID limit; the parser reports the rest
    return !out.empty();
}

input::pad_mapping generic_hid_mapping()
{
    input::pad_mapping m;
    m.name = "generic HID layout";
    std::vector<std::string> unused;
    std::string error;
    input::parse_db_line("00000000000000000000000000000000,generic HID layout,a:b0,b:b1,x:b2,y:b3,leftshoulder:b4,"
                         "rightshoulder:b5,back:b8,start:b9,leftx:a0,lefty:a1,rightx:a2,righty:a3,dpup:h0.1,"
                         "dpdown:h0.4,dpleft:h0.8,dpright:h0.2,",
                         m, error);
    return m;
}

bool hid_open(input_context& c)
{
    if (hid_init() != 0) {
        std::fprintf(c.log, "hidapi: cannot initialise\n");
        return false;
    }
    initialised = true;
    scan(c);
    return true;
}

void hid_poll(input_context& c, std::int64_t now_ns)
{
    if (!initialised) return;
    for (std::size_t i = 0; i < pads.size();) {
        if (drain(c, *pads[i])) {
            ++i;
            continue;
        }
        std::fprintf(c.log, "hidapi: %s: gone\n", pads[i]->path.c_str());
        c.hub->pad_removed(pads[i]->pad_id);
        hid_close(pads[i]->dev);
        pads.erase(pads.begin() + static_cast<std::ptrdiff_t>(i));
    }
    // hidapi has no hotplug notice: look again every 2 s.
    if (now_ns >= next_scan_ns) {
        next_scan_ns = now_ns + rescan_interval_ns;
        scan(c);
    }
}

void hid_close()
{
    for (auto& p : pads) hid_close(p->dev);
    pads.clear();
    if (initialised) hid_exit();
    initialised = false;
}

void hid_list(std::FILE* out, const input_context& c)
{
    std::fprintf(out, "hidapi (HID gamepads):\n");
    if (hid_init() != 0) {
        std::fprintf(out, "  cannot initialise hidapi\n");
        return;
    }
    hid_device_info* all = hid_enumerate(0, 0);
    int shown = 0;
    for (hid_device_info* d = all; d; d = d->next) {
        if (!is_gamepad(d)) continue;
        ++shown;
        input::pad_kind kind = input::pad_kind_of(d->vendor_id, d->product_id);
        input::pad_guid guid = input::make_guid(d->bus_type == HID_API_BUS_BLUETOOTH ? 5 : 3, d->vendor_id, d->product_id, 0);
        const input::pad_mapping* m = c.db.find(guid);
        const char* route = kind == input::pad_kind::xbox360 ? "not HID: see libusb"
                            : wanted(c, d)                   ? "read here"
                                                             : "evdev reads it";
        std::fprintf(out, "  %s: %04x:%04x \"%s\": %s, %s, mapped by %s\n", d->path, d->vendor_id, d->product_id,
                     narrow(d->product_string).c_str(), input::pad_kind_name(kind), route,
                     m ? ("GameControllerDB \"" + m->name + "\"").c_str() : "the generic HID layout");
    }
    if (shown == 0) std::fprintf(out, "  none\n");
    hid_free_enumeration(all);
    if (!initialised) hid_exit();
}

}  // namespace platform
