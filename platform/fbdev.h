// The Linux framebuffer sink (see fbdev.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "host/video.h"
#include "render/convert.h"

namespace platform {

// What FBIOGET_VSCREENINFO / FBIOGET_FSCREENINFO say, in plain fields, so a
// test can describe a screen that a plain file stands in for.
struct fb_geometry {
    struct field {
        int offset = 0;
        int length = 0;
    };
    std::string id;                 // fix.id, the driver's name
    int xres = 0, yres = 0;         // visible
    int xres_virtual = 0, yres_virtual = 0;
    int xoffset = 0, yoffset = 0;   // visible area within the virtual one
    int bits_per_pixel = 0;
    field red, green, blue, transp;
    int line_length = 0;            // bytes per line
    std::size_t smem_len = 0;       // bytes of framebuffer memory
    int ypanstep = 0;               // 0: the driver cannot pan
    // Timings (for the refresh period when vsync is missing); pixclock in ps.
    std::uint32_t pixclock = 0, left_margin = 0, right_margin = 0, upper_margin = 0, lower_margin = 0,
                  hsync_len = 0, vsync_len = 0;
};

// The renderer format with this layout of colour fields; false with a
// reason when it is none of xrgb8888, xbgr8888, rgb565, bgr565.
bool fb_format(const fb_geometry& g, render::pixel_format& format, std::string& why);

// The refresh period the timings give (60 Hz when pixclock is 0).
std::int64_t fb_refresh_period_ns(const fb_geometry& g);

struct fb_options {
    std::string device = "/dev/fb0";
    render::rotation rotate = render::rotation::r0;
    bool dither = true;
    bool vsync = true;
    bool console = true;                      // take over the VT (graphics mode)
    std::int64_t vsync_timeout_ns = 100'000'000;
    std::string readback_dir;                 // non-empty: dump the visible memory after frames
    int readback_every = 1;                   //   0, every, 2*every, ... (headless.h)
};

// Opens the framebuffer device: ioctls, mmap, the VT. Returns null with a
// one-line `error` naming the device, the call and the reason.
std::unique_ptr<host::frame_sink> open_fbdev(const fb_options& o, std::string& error);

// Drives framebuffer memory that `fd` maps, described by `g` (not read from
// the driver). Used by open_fbdev, and by tests with a plain file of
// g.smem_len bytes standing in for /dev/fb0. Takes ownership of fd.
std::unique_ptr<host::frame_sink> open_fb_memory(int fd, const fb_geometry& g, const fb_options& o,
                                                 std::string& error);

}  // namespace platform
