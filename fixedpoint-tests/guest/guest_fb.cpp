// Device test of /dev/fb0 under a real kernel: geometry from FBIOGET_*SCREENINFO, a known
// picture written through mmap, read back through read(), and held on screen while the host
// takes a QEMU screendump of it.
//
//   guest-fb --expect 1024x768x32 --tag bochs-fb [--seed N] [--dump FILE]
#include <fcntl.h>
#include <linux/fb.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "lib/console.h"
#include "lib/host_sync.h"
#include "lib/pattern.h"
#include "lib/report.h"

namespace {

constexpr const char* fb_path = "/dev/fb0";

struct options {
    int width = 0, height = 0, bpp = 0;
    std::string tag = "fb";
    unsigned seed = 1;
    std::string dump;
};

bool parse(int argc, char** argv, options& o) {
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--expect") {
            if (std::sscanf(value.c_str(), "%dx%dx%d", &o.width, &o.height, &o.bpp) != 3) return false;
        } else if (key == "--tag") {
            o.tag = value;
        } else if (key == "--seed") {
            o.seed = static_cast<unsigned>(std::stoul(value));
        } else if (key == "--dump") {
            o.dump = value;
        } else {
            return false;
        }
    }
    return o.width > 0 && o.height > 0 && o.bpp > 0;
}

guest::pixel_layout layout_of(const fb_var_screeninfo& v) {
    return {static_cast<int>(v.bits_per_pixel), static_cast<int>(v.red.offset),   static_cast<int>(v.red.length),
            static_cast<int>(v.green.offset),   static_cast<int>(v.green.length), static_cast<int>(v.blue.offset),
            static_cast<int>(v.blue.length)};
}

std::string geometry(const fb_var_screeninfo& v) {
    return std::to_string(v.xres) + "x" + std::to_string(v.yres) + "x" + std::to_string(v.bits_per_pixel);
}

// Writes one pixel of bytes_per_pixel bytes, little endian as the framebuffer stores it.
void store(std::uint8_t* at, std::uint32_t value, int bytes) {
    for (int i = 0; i < bytes; ++i) at[i] = static_cast<std::uint8_t>(value >> (8 * i));
}

// The whole visible picture as the framebuffer must hold it, row by row at line_length.
std::vector<std::uint8_t> expected_bytes(const fb_var_screeninfo& v, const fb_fix_screeninfo& f, unsigned seed) {
    const auto layout = layout_of(v);
    const int bytes = layout.bits_per_pixel / 8;
    std::vector<std::uint8_t> out(static_cast<std::size_t>(f.line_length) * v.yres, 0);
    for (unsigned y = 0; y < v.yres; ++y)
        for (unsigned x = 0; x < v.xres; ++x)
            store(&out[y * f.line_length + x * bytes],
                  guest::pack(guest::pattern(static_cast<int>(x), static_cast<int>(y), seed), layout), bytes);
    return out;
}

// Compares the visible part of each row (the padding up to line_length is not ours).
bool same_visible(const std::uint8_t* a, const std::uint8_t* b, const fb_var_screeninfo& v,
                  const fb_fix_screeninfo& f, std::string& where) {
    const std::size_t row = static_cast<std::size_t>(v.xres) * v.bits_per_pixel / 8;
    for (unsigned y = 0; y < v.yres; ++y) {
        if (std::memcmp(a + y * f.line_length, b + y * f.line_length, row) != 0) {
            where = "first difference in row " + std::to_string(y);
            return false;
        }
    }
    return true;
}

bool read_back(int fd, std::size_t size, std::vector<std::uint8_t>& out) {
    out.assign(size, 0);
    std::size_t got = 0;
    while (got < size) {
        const ssize_t n = pread(fd, out.data() + got, size - got, static_cast<off_t>(got));
        if (n <= 0) return false;
        got += static_cast<std::size_t>(n);
    }
    return true;
}

void write_dump(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    if (path.empty()) return;
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
    }
}

int run(const options& o) {
    const std::string t = o.tag + ".";
    const int fd = open(fb_path, O_RDWR | O_CLOEXEC);
    if (!guest::check(fd >= 0, t + "open", guest::errno_text(fb_path))) return 1;
    fb_fix_screeninfo fix{};
    fb_var_screeninfo var{};
    if (!guest::check(ioctl(fd, FBIOGET_FSCREENINFO, &fix) == 0 && ioctl(fd, FBIOGET_VSCREENINFO, &var) == 0,
                      t + "getscreeninfo", guest::errno_text("FBIOGET_*SCREENINFO")))
        return 1;
    std::printf("fb0: id '%.16s' %s stride %u smem %u visual %u layout '%s'\n", fix.id, geometry(var).c_str(),
                fix.line_length, fix.smem_len, fix.visual, guest::layout_name(layout_of(var)).c_str());
    const std::string want = std::to_string(o.width) + "x" + std::to_string(o.height) + "x" + std::to_string(o.bpp);
    guest::check(geometry(var) == want, t + "geometry", "got " + geometry(var) + ", wanted " + want);
    const bool known_layout = !guest::layout_name(layout_of(var)).empty();
    guest::check(fix.visual == FB_VISUAL_TRUECOLOR && known_layout, t + "layout", "not XRGB8888/RGB565 true colour");
    const std::size_t visible = static_cast<std::size_t>(fix.line_length) * var.yres;
    const bool fits = fix.line_length >= var.xres * var.bits_per_pixel / 8 && fix.smem_len >= visible;
    if (!guest::check(fits && known_layout, t + "stride", "line_length/smem_len too small for the mode")) return 1;

    guest::graphics_mode vt;
    guest::check(vt.active(), t + "kd-graphics", vt.error());
    void* map = mmap(nullptr, fix.smem_len, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    if (!guest::check(map != MAP_FAILED, t + "mmap", guest::errno_text("mmap"))) return 1;
    const auto want_bytes = expected_bytes(var, fix, o.seed);
    auto* screen = static_cast<std::uint8_t*>(map);
    const std::size_t row = static_cast<std::size_t>(var.xres) * var.bits_per_pixel / 8;
    for (unsigned y = 0; y < var.yres; ++y)
        std::memcpy(screen + y * fix.line_length, &want_bytes[y * fix.line_length], row);
    msync(map, fix.smem_len, MS_SYNC);
    fb_var_screeninfo pan = var;
    pan.xoffset = pan.yoffset = 0;
    // vesafb without ypan has no pan_display at all (EAGAIN/EINVAL): only a driver that
    // announces a pan step must accept the pan to (0, 0).
    if (fix.xpanstep != 0 || fix.ypanstep != 0 || fix.ywrapstep != 0)
        guest::check(ioctl(fd, FBIOPAN_DISPLAY, &pan) == 0, t + "pan", guest::errno_text("FBIOPAN_DISPLAY"));

    std::vector<std::uint8_t> back;
    std::string where;
    guest::check(read_back(fd, visible, back) && same_visible(back.data(), want_bytes.data(), var, fix, where),
                 t + "readback", where.empty() ? "read() of /dev/fb0 failed" : where);
    write_dump(o.dump, back);
    // DRM's fbdev emulation copies the written pages to the scanout buffer from a deferred
    // worker (50 ms after the first write); on a loaded host it can still be behind when the
    // host takes the screendump, which then misses some of them. Give it time.
    usleep(300000);
    guest::check(guest::announce_screen(o.tag, static_cast<int>(var.xres), static_cast<int>(var.yres),
                                        layout_of(var), o.seed),
                 t + "screendump-ack", "the host did not acknowledge SCREEN_READY");
    guest::check(same_visible(screen, want_bytes.data(), var, fix, where), t + "held", "picture changed: " + where);
    munmap(map, fix.smem_len);
    close(fd);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    options o;
    if (!parse(argc, argv, o)) {
        std::fprintf(stderr, "guest-fb: usage: guest-fb --expect WxHxBPP [--tag NAME] [--seed N] [--dump FILE]\n");
        return 2;
    }
    run(o);
    return guest::exit_status();
}
