// Device test of /dev/dri/card0 under a real kernel (bochs-drm): dumb buffers created, mapped
// and shown with SETCRTC, a page flip to a second buffer with its completion event, both
// pictures checked by the host's screendump, then the console's framebuffer put back.
//
//   guest-drm [--tag NAME]
#include <drm.h>
#include <drm_fourcc.h>
#include <drm_mode.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "lib/console.h"
#include "lib/host_sync.h"
#include "lib/pattern.h"
#include "lib/report.h"

namespace {

using guest::errno_text;

constexpr const char* card_path = "/dev/dri/card0";

template <typename T>
std::uint64_t ptr(T* p) {
    return reinterpret_cast<std::uintptr_t>(p);
}

// Retries on EINTR/EAGAIN as libdrm's drmIoctl does.
bool drm_ioctl(int fd, unsigned long request, void* arg) {
    int r;
    do {
        r = ioctl(fd, request, arg);
    } while (r == -1 && (errno == EINTR || errno == EAGAIN));
    return r == 0;
}

struct output {
    std::uint32_t connector = 0, crtc = 0;
    drm_mode_modeinfo mode{};
    drm_mode_crtc saved{};
};

// The first connected connector, its CRTC, and the mode: the one the console already shows
// (so the test runs at the fb geometry chosen at boot), else the connector's preferred one.
bool find_output(int fd, output& out, std::string& why) {
    drm_mode_card_res res{};
    if (!drm_ioctl(fd, DRM_IOCTL_MODE_GETRESOURCES, &res)) return why = errno_text("GETRESOURCES"), false;
    std::vector<std::uint32_t> crtcs(res.count_crtcs), connectors(res.count_connectors);
    res.count_fbs = res.count_encoders = 0;
    res.crtc_id_ptr = ptr(crtcs.data());
    res.connector_id_ptr = ptr(connectors.data());
    if (!drm_ioctl(fd, DRM_IOCTL_MODE_GETRESOURCES, &res) || crtcs.empty())
        return why = "no CRTC in GETRESOURCES", false;
    for (const std::uint32_t id : connectors) {
        drm_mode_get_connector c{};
        c.connector_id = id;
        if (!drm_ioctl(fd, DRM_IOCTL_MODE_GETCONNECTOR, &c) || c.connection != 1 || c.count_modes == 0) continue;
        std::vector<drm_mode_modeinfo> modes(c.count_modes);
        c.count_props = c.count_encoders = 0;
        c.modes_ptr = ptr(modes.data());
        if (!drm_ioctl(fd, DRM_IOCTL_MODE_GETCONNECTOR, &c)) continue;
        modes.resize(c.count_modes);
        out.connector = id;
        out.crtc = crtcs[0];
        if (c.encoder_id != 0) {
            drm_mode_get_encoder e{};
            e.encoder_id = c.encoder_id;
            if (drm_ioctl(fd, DRM_IOCTL_MODE_GETENCODER, &e) && e.crtc_id != 0) out.crtc = e.crtc_id;
        }
        out.saved.crtc_id = out.crtc;
        if (!drm_ioctl(fd, DRM_IOCTL_MODE_GETCRTC, &out.saved)) return why = errno_text("GETCRTC"), false;
        out.mode = modes[0];
        for (const auto& m : modes)
            if (m.type & DRM_MODE_TYPE_PREFERRED) out.mode = m;
        if (out.saved.mode_valid) out.mode = out.saved.mode;
        return true;
    }
    return why = "no connected connector with modes", false;
}

// One XRGB8888 dumb buffer, added as a framebuffer and mapped.
struct dumb {
    std::uint32_t handle = 0, fb = 0, pitch = 0;
    std::uint64_t size = 0;
    std::uint8_t* pixels = nullptr;
};

bool create(int fd, int w, int h, dumb& d, std::string& why) {
    drm_mode_create_dumb c{};
    c.width = static_cast<std::uint32_t>(w);
    c.height = static_cast<std::uint32_t>(h);
    c.bpp = 32;
    if (!drm_ioctl(fd, DRM_IOCTL_MODE_CREATE_DUMB, &c)) return why = errno_text("CREATE_DUMB"), false;
    d.handle = c.handle;
    d.pitch = c.pitch;
    d.size = c.size;
    drm_mode_fb_cmd2 f{};
    f.width = c.width;
    f.height = c.height;
    f.pixel_format = DRM_FORMAT_XRGB8888;
    f.handles[0] = c.handle;
    f.pitches[0] = c.pitch;
    if (!drm_ioctl(fd, DRM_IOCTL_MODE_ADDFB2, &f)) return why = errno_text("ADDFB2"), false;
    d.fb = f.fb_id;
    drm_mode_map_dumb m{};
    m.handle = c.handle;
    if (!drm_ioctl(fd, DRM_IOCTL_MODE_MAP_DUMB, &m)) return why = errno_text("MAP_DUMB"), false;
    void* p = mmap(nullptr, d.size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, static_cast<off_t>(m.offset));
    if (p == MAP_FAILED) return why = errno_text("mmap"), false;
    d.pixels = static_cast<std::uint8_t*>(p);
    return true;
}

void destroy(int fd, dumb& d) {
    if (d.pixels) munmap(d.pixels, d.size);
    if (d.fb) drm_ioctl(fd, DRM_IOCTL_MODE_RMFB, &d.fb);
    drm_mode_destroy_dumb x{};
    x.handle = d.handle;
    if (d.handle) drm_ioctl(fd, DRM_IOCTL_MODE_DESTROY_DUMB, &x);
}

void fill(dumb& d, int w, int h, unsigned seed) {
    for (int y = 0; y < h; ++y) {
        auto* row = reinterpret_cast<std::uint32_t*>(d.pixels + static_cast<std::size_t>(y) * d.pitch);
        for (int x = 0; x < w; ++x) row[x] = guest::pack(guest::pattern(x, y, seed), guest::xrgb8888);
    }
}

std::uint32_t shown_fb(int fd, std::uint32_t crtc) {
    drm_mode_crtc c{};
    c.crtc_id = crtc;
    return drm_ioctl(fd, DRM_IOCTL_MODE_GETCRTC, &c) ? c.fb_id : 0;
}

bool set_crtc(int fd, const output& o, std::uint32_t fb, const drm_mode_modeinfo& mode) {
    drm_mode_crtc c{};
    std::uint32_t connector = o.connector;
    c.crtc_id = o.crtc;
    c.fb_id = fb;
    c.set_connectors_ptr = ptr(&connector);
    c.count_connectors = 1;
    c.mode = mode;
    c.mode_valid = 1;
    return drm_ioctl(fd, DRM_IOCTL_MODE_SETCRTC, &c);
}

// Flips to fb and waits (2 s at most) for the DRM_EVENT_FLIP_COMPLETE carrying our cookie.
bool page_flip(int fd, const output& o, std::uint32_t fb, std::string& why) {
    constexpr std::uint64_t cookie = 0x5248464c;
    drm_mode_crtc_page_flip f{};
    f.crtc_id = o.crtc;
    f.fb_id = fb;
    f.flags = DRM_MODE_PAGE_FLIP_EVENT;
    f.user_data = cookie;
    if (!drm_ioctl(fd, DRM_IOCTL_MODE_PAGE_FLIP, &f)) return why = errno_text("PAGE_FLIP"), false;
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 2000) != 1) return why = "no flip event within 2 s", false;
    alignas(drm_event_vblank) char buf[256];
    const ssize_t n = read(fd, buf, sizeof buf);
    drm_event_vblank ev{};
    if (n < static_cast<ssize_t>(sizeof ev)) return why = "short DRM event read", false;
    std::memcpy(&ev, buf, sizeof ev);
    if (ev.base.type != DRM_EVENT_FLIP_COMPLETE || ev.user_data != cookie)
        return why = "unexpected event type " + std::to_string(ev.base.type), false;
    return true;
}

void run(const std::string& tag) {
    const std::string t = tag + ".";
    const int fd = open(card_path, O_RDWR | O_CLOEXEC);
    if (!guest::check(fd >= 0, t + "open", errno_text(card_path))) return;
    char name[64] = {};
    drm_version v{};
    v.name = name;
    v.name_len = sizeof name - 1;
    guest::check(drm_ioctl(fd, DRM_IOCTL_VERSION, &v) && std::string(name) == "bochs-drm", t + "version",
                 std::string("driver '") + name + "'");
    drm_get_cap cap{DRM_CAP_DUMB_BUFFER, 0};
    guest::check(drm_ioctl(fd, DRM_IOCTL_GET_CAP, &cap) && cap.value == 1, t + "dumb-cap", "no dumb buffers");
    guest::check(drm_ioctl(fd, DRM_IOCTL_SET_MASTER, nullptr), t + "master", errno_text("SET_MASTER"));
    output o;
    std::string why;
    if (!guest::check(find_output(fd, o, why), t + "output", why)) return;
    const int w = o.mode.hdisplay, h = o.mode.vdisplay;
    std::printf("drm: connector %u crtc %u mode %dx%d, console fb %u\n", o.connector, o.crtc, w, h, o.saved.fb_id);
    guest::graphics_mode vt;
    dumb a, b;
    const bool made = create(fd, w, h, a, why) && create(fd, w, h, b, why);
    if (guest::check(made, t + "dumb-buffers", why)) {
        fill(a, w, h, 11);
        fill(b, w, h, 12);
        guest::check(set_crtc(fd, o, a.fb, o.mode) && shown_fb(fd, o.crtc) == a.fb, t + "setcrtc",
                     errno_text("SETCRTC"));
        guest::check(guest::announce_screen(tag + "-a", w, h, guest::xrgb8888, 11), t + "screendump-a-ack",
                     "no ACK");
        guest::check(page_flip(fd, o, b.fb, why) && shown_fb(fd, o.crtc) == b.fb, t + "page-flip", why);
        guest::check(guest::announce_screen(tag + "-b", w, h, guest::xrgb8888, 12), t + "screendump-b-ack",
                     "no ACK");
        const bool restored = o.saved.fb_id != 0 && set_crtc(fd, o, o.saved.fb_id, o.saved.mode) &&
                              shown_fb(fd, o.crtc) == o.saved.fb_id;
        guest::check(restored, t + "restore", "the console framebuffer " + std::to_string(o.saved.fb_id) +
                                                  " is not back on the CRTC");
    }
    destroy(fd, a);
    destroy(fd, b);
    close(fd);
}

}  // namespace

int main(int argc, char** argv) {
    std::string tag = "drm";
    if (argc == 3 && std::string(argv[1]) == "--tag") {
        tag = argv[2];
    } else if (argc != 1) {
        std::fprintf(stderr, "guest-drm: usage: guest-drm [--tag NAME]\n");
        return 2;
    }
    run(tag);
    return guest::exit_status();
}
