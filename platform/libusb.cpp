// libusb backend: the wired Xbox 360 controller protocol.
//
// Drives: USB interfaces of class 0xff, subclass 0x5d, protocol 0x01 (the
// Xbox 360 wired gamepad interface, 045e:028e and the many compatible pads),
// claimed only when no kernel driver (xpad) has them, since then evdev reads
// the pad. Input messages arrive by asynchronous interrupt transfers, handled
// without blocking once per tick.
// Depends on: libusb-1.0 (Debian libusb-1.0-0-dev).
// Restores: cancels the transfers, releases the interfaces, closes the
// devices and the libusb context. It never detaches a kernel driver, so there
// is none to re-attach.
#include <libusb.h>

#include <cstring>
#include <memory>

#include "input/hid_pads.h"
#include "input_backends.h"

namespace platform {

namespace {

constexpr std::int64_t rescan_interval_ns = 2'000'000'000;

struct pad {
    libusb_device_handle* handle = nullptr;
    int interface = -1;
    std::uint8_t endpoint = 0;
    std::uint8_t bus = 0, address = 0;
    libusb_transfer* transfer = nullptr;
    unsigned char buffer[32] = {};
    bool gone = false;
    bool in_flight = false;
    std::vector<std::uint8_t> latest;
    bool fresh = false;
    std::uint32_t pad_id = 0;
    input::pad_mapping mapping;
};

libusb_context* ctx = nullptr;
std::vector<std::unique_ptr<pad>> pads;
std::int64_t next_scan_ns = 0;

// Keeps only the newest message: the state, not the history, is what a tick
// needs (button taps shorter than a transfer interval of 4 ms cannot occur).
void LIBUSB_CALL on_transfer(libusb_transfer* t)
{
    auto* p = static_cast<pad*>(t->user_data);
    p->in_flight = false;
    if (t->status == LIBUSB_TRANSFER_COMPLETED) {
        if (t->actual_length > 0 && t->buffer[0] == 0x00) {
            p->latest.assign(t->buffer, t->buffer + t->actual_length);
            p->fresh = true;
        }
        if (libusb_submit_transfer(t) == 0) p->in_flight = true;
        else p->gone = true;
        return;
    }
    if (t->status != LIBUSB_TRANSFER_CANCELLED) p->gone = true;
}

// The Xbox 360 gamepad interface and its interrupt IN endpoint, if any.
bool find_interface(libusb_device* dev, int& interface, std::uint8_t& endpoint)
{
    libusb_config_descriptor* config = nullptr;
    if (libusb_get_active_config_descriptor(dev, &config) != 0) return false;
    bool found = false;
    for (int i = 0; i < config->bNumInterfaces && !found; ++i) {
        const libusb_interface& itf = config->interface[i];
        if (itf.num_altsetting < 1) continue;
        const libusb_interface_descriptor& alt = itf.altsetting[0];
        if (alt.bInterfaceClass != 0xff || alt.bInterfaceSubClass != 0x5d || alt.bInterfaceProtocol != 0x01) continue;
        for (int e = 0; e < alt.bNumEndpoints; ++e) {
            const libusb_endpoint_descriptor& ep = alt.endpoint[e];
            if ((ep.bEndpointAddress & LIBUSB_ENDPOINT_IN) && (ep.bmAttributes & 3) == LIBUSB_TRANSFER_TYPE_INTERRUPT) {
                interface = alt.bInterfaceNumber;
                endpoint = ep.bEndpointAddress;
                found = true;
                break;
            }
        }
    }
    libusb_free_config_descriptor(config);
    return found;
}

bool already_open(libusb_device* dev)
{
    for (const auto& p : pads)
        if (p->bus == libusb_get_bus_number(dev) && p->address == libusb_get_device_address(dev)) return true;
    return false;
}

void add_pad(input_context& c, libusb_device* dev, int interface, std::uint8_t endpoint, const libusb_device_descriptor& d)
{
    auto p = std::make_unique<pad>();
    if (libusb_open(dev, &p->handle) != 0) return;  // permissions: see README
    if (libusb_kernel_driver_active(p->handle, interface) == 1 || libusb_claim_interface(p->handle, interface) != 0) {
        libusb_close(p->handle);
        return;
    }
    p->interface = interface;
    p->endpoint = endpoint;
    p->bus = libusb_get_bus_number(dev);
    p->address = libusb_get_device_address(dev);
    p->transfer = libusb_alloc_transfer(0);
    libusb_fill_interrupt_transfer(p->transfer, p->handle, endpoint, p->buffer, sizeof p->buffer, on_transfer, p.get(), 0);
    if (!p->transfer || libusb_submit_transfer(p->transfer) != 0) {
        std::fprintf(c.log, "libusb: %03u/%03u: cannot start reading\n", p->bus, p->address);
        if (p->transfer) libusb_free_transfer(p->transfer);
        libusb_release_interface(p->handle, interface);
        libusb_close(p->handle);
        return;
    }
    p->in_flight = true;
    // Player 1 LED on (message 0x01, length 3, pattern 6).
    unsigned char led[] = {0x01, 0x03, 0x06};
    int sent = 0;
    for (int e : {0x01, 0x02})
        if (libusb_interrupt_transfer(p->handle, static_cast<unsigned char>(e), led, sizeof led, &sent, 50) == 0) break;
    // Compatible pads under other IDs speak the same protocol: X360 layout.
    const input::pad_mapping* x360 = c.db.find(input::make_guid(3, 0x045e, 0x028e, 0));
    p->mapping = mapping_for(c, input::make_guid(3, d.idVendor, d.idProduct, d.bcdDevice), x360 ? *x360 : input::pad_mapping{});
    p->pad_id = next_pad_id(3);
    c.hub->pad_added(p->pad_id, "Xbox 360 Controller");
    std::fprintf(c.log, "libusb: %03u/%03u: Xbox 360 Controller %04x:%04x\n", p->bus, p->address, d.idVendor, d.idProduct);
    pads.push_back(std::move(p));
}

template <class Visit>
void each_xbox360(Visit visit)
{
    libusb_device** list = nullptr;
    ssize_t n = libusb_get_device_list(ctx, &list);
    for (ssize_t i = 0; i < n; ++i) {
        libusb_device_descriptor d{};
        int interface = -1;
        std::uint8_t endpoint = 0;
        if (libusb_get_device_descriptor(list[i], &d) == 0 && find_interface(list[i], interface, endpoint))
            visit(list[i], interface, endpoint, d);
    }
    if (n >= 0) libusb_free_device_list(list, 1);
}

void close_pad(pad& p)
{
    if (p.in_flight) {
        libusb_cancel_transfer(p.transfer);
        timeval tv{0, 100'000};
        for (int i = 0; i < 10 && p.in_flight; ++i) libusb_handle_events_timeout_completed(ctx, &tv, nullptr);
    }
    if (!p.in_flight) libusb_free_transfer(p.transfer);  // else leaked rather than freed under libusb's feet
    libusb_release_interface(p.handle, p.interface);
    libusb_close(p.handle);
}

void scan(input_context& c)
{
    each_xbox360([&](libusb_device* dev, int interface, std::uint8_t endpoint, const libusb_device_descriptor& d) {
        if (!already_open(dev)) add_pad(c, dev, interface, endpoint, d);
    });
}

}  // namespace

bool usb_open(input_context& c)
{
    if (libusb_init(&ctx) != 0) {
        std::fprintf(c.log, "libusb: cannot initialise\n");
        ctx = nullptr;
        return false;
    }
    scan(c);
    return true;
}

void usb_poll(input_context& c, std::int64_t now_ns)
{
    if (!ctx) return;
    timeval zero{0, 0};
    libusb_handle_events_timeout_completed(ctx, &zero, nullptr);
    for (std::size_t i = 0; i < pads.size();) {
        pad& p = *pads[i];
        if (p.fresh) {
            p.fresh = false;
            input::joystick_state j;
            std::string error;
            if (input::decode_xbox360(p.latest, j, error))
                c.hub->pad_state(p.pad_id, input::apply_mapping(p.mapping, j));
            else if (error != "ignored")
                std::fprintf(c.log, "libusb: %s\n", error.c_str());
        }
        if (p.gone) {
            std::fprintf(c.log, "libusb: %03u/%03u: gone\n", p.bus, p.address);
            c.hub->pad_removed(p.pad_id);
            close_pad(p);
            pads.erase(pads.begin() + static_cast<std::ptrdiff_t>(i));
            continue;
        }
        ++i;
    }
    if (now_ns >= next_scan_ns) {
        next_scan_ns = now_ns + rescan_interval_ns;
        scan(c);
    }
}

void usb_close()
{
    for (auto& p : pads) close_pad(*p);
    pads.clear();
    if (ctx) libusb_exit(ctx);
    ctx = nullptr;
}

void usb_list(std::FILE* out, const input_context& c)
{
    std::fprintf(out, "libusb (Xbox 360 wired protocol):\n");
    bool own = ctx == nullptr;
    if (own && libusb_init(&ctx) != 0) {
        std::fprintf(out, "  cannot initialise libusb\n");
        ctx = nullptr;
        return;
    }
    int shown = 0;
    each_xbox360([&](libusb_device* dev, int interface, std::uint8_t, const libusb_device_descriptor& d) {
        ++shown;
        libusb_device_handle* h = nullptr;
        const char* route = "cannot open (permissions?)";
        if (libusb_open(dev, &h) == 0) {
            route = libusb_kernel_driver_active(h, interface) == 1 ? "kernel driver has it: evdev reads it" : "read here";
            libusb_close(h);
        }
        const input::pad_mapping* m = c.db.find(input::make_guid(3, d.idVendor, d.idProduct, d.bcdDevice));
        std::fprintf(out, "  bus %03u device %03u: %04x:%04x interface %d: %s, mapped by %s\n", libusb_get_bus_number(dev),
                     libusb_get_device_address(dev), d.idVendor, d.idProduct, interface, route,
                     m ? ("GameControllerDB \"" + m->name + "\"").c_str() : "the X360 layout");
    });
    if (shown == 0) std::fprintf(out, "  none\n");
    if (own) {
        libusb_exit(ctx);
        ctx = nullptr;
    }
}

}  // namespace platform
