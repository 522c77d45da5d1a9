// Framebuffer sink: /dev/fbN, page flips by panning or a copy, vsync.
//
// Drives: a Linux fbdev device (or a file standing in for its memory).
// Depends on: linux/fb.h ioctls (FBIOGET_VSCREENINFO, FBIOGET_FSCREENINFO,
// FBIOPAN_DISPLAY, FBIO_WAITFORVSYNC), mmap, render::convert, vt.h.
// Restores on exit: the VT (through vt_console), the pan offset it found.
#include "fbdev.h"

#include <fcntl.h>
#include <grp.h>
#include <linux/fb.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

#include "headless.h"
#include "host/system.h"
#include "vsync.h"
#include "vt.h"

namespace platform {
namespace {

bool is(const fb_geometry::field& f, int offset, int length) { return f.offset == offset && f.length == length; }

std::string field_text(char name, const fb_geometry::field& f)
{
    return std::string(1, name) + std::to_string(f.offset) + ":" + std::to_string(f.length);
}

// "Permission denied (the device belongs to group 'video')".
std::string open_failure(const std::string& device)
{
    std::string text = "fb: cannot open " + device + ": " + std::strerror(errno);
    struct stat st {};
    if (errno == EACCES && stat(device.c_str(), &st) == 0) {
        const group* g = getgrgid(st.st_gid);
        text += " (add the user to group '" + std::string(g != nullptr ? g->gr_name : std::to_string(st.st_gid)) + "')";
    }
    return text;
}

fb_geometry geometry_of(const fb_var_screeninfo& v, const fb_fix_screeninfo& f)
{
    fb_geometry g;
    g.id.assign(f.id, strnlen(f.id, sizeof f.id));
    g.xres = static_cast<int>(v.xres);
    g.yres = static_cast<int>(v.yres);
    g.xres_virtual = static_cast<int>(v.xres_virtual);
    g.yres_virtual = static_cast<int>(v.yres_virtual);
    g.xoffset = static_cast<int>(v.xoffset);
    g.yoffset = static_cast<int>(v.yoffset);
    g.bits_per_pixel = static_cast<int>(v.bits_per_pixel);
    auto field = [](const fb_bitfield& b) {
        return fb_geometry::field{static_cast<int>(b.offset), static_cast<int>(b.length)};
    };
    g.red = field(v.red);
    g.green = field(v.green);
    g.blue = field(v.blue);
    g.transp = field(v.transp);
    g.line_length = static_cast<int>(f.line_length);
    g.smem_len = f.smem_len;
    g.ypanstep = f.ypanstep;
    g.pixclock = v.pixclock;
    g.left_margin = v.left_margin;
    g.right_margin = v.right_margin;
    g.upper_margin = v.upper_margin;
    g.lower_margin = v.lower_margin;
    g.hsync_len = v.hsync_len;
    g.vsync_len = v.vsync_len;
    return g;
}

// One of the checks that the geometry fits the memory it describes.
bool fits(const fb_geometry& g, std::string& error)
{
    int bpp = g.bits_per_pixel / 8;
    auto fail = [&](const char* what) {
        error = std::string("fb: geometry ") + what;
        return false;
    };
    if (g.xres <= 0 || g.yres <= 0 || g.xres > 16384 || g.yres > 16384)
        return fail("has no usable resolution");
    if (g.xoffset < 0 || g.yoffset < 0 || g.xres_virtual < g.xoffset + g.xres || g.yres_virtual < g.yoffset + g.yres)
        return fail("puts the visible area outside the virtual one");
    if (static_cast<long long>(g.xres_virtual) * bpp > g.line_length)
        return fail("has a line_length shorter than a line");
    if (static_cast<unsigned long long>(g.line_length) * static_cast<unsigned long long>(g.yres_virtual) > g.smem_len)
        return fail("is larger than the framebuffer memory");
    return true;
}

class fb_sink final : public host::frame_sink {
public:
    fb_sink(int fd, const fb_geometry& g, render::pixel_format format, const fb_options& o, void* memory)
        : fd_(fd), g_(g), format_(format), o_(o), memory_(static_cast<unsigned char*>(memory)),
          timer_(fb_refresh_period_ns(g)), shown_y_(g.yoffset), original_y_(g.yoffset)
    {
        bool portrait = o.rotate == render::rotation::r90 || o.rotate == render::rotation::r270;
        mode_ = portrait ? host::video_mode{g.yres, g.xres} : host::video_mode{g.xres, g.yres};
        flipping_ = g.ypanstep > 0 && g.yres_virtual >= 2 * g.yres && g.yres % g.ypanstep == 0;
        if (!flipping_)
            back_.resize(static_cast<std::size_t>(g.xres) * bytes_ * static_cast<std::size_t>(g.yres));
        if (o.vsync)
            vsync_ = std::make_unique<vsync_waiter>(
                [fd] {
                    __u32 crtc = 0;
                    return ioctl(fd, FBIO_WAITFORVSYNC, &crtc) == 0 ? 0 : errno;
                },
                o.vsync_timeout_ns);
        // One wait now, so the banner says what pacing the frames will get.
        if (vsync_ != nullptr && !vsync_->wait())
            use_timer(false);
    }

    ~fb_sink() override
    {
        if (shown_y_ != original_y_)
            pan_to(original_y_);  // the console expects the page it left
        vsync_.reset();
        munmap(memory_, g_.smem_len);
        close(fd_);
    }

    void take_console(std::unique_ptr<vt_console> vt) { vt_ = std::move(vt); }

    host::video_mode mode() override { return mode_; }

    bool visible() override
    {
        if (vt_ != nullptr && vt_->poll() > 0) {
            // Back on our VT: the console there may have panned; learn
            // which page is shown before drawing into the "hidden" one.
            fb_var_screeninfo v{};
            if (ioctl(fd_, FBIOGET_VSCREENINFO, &v) == 0)
                shown_y_ = static_cast<int>(v.yoffset);
        }
        return vt_ == nullptr || vt_->active();
    }

    bool paced() const override { return true; }

    std::string banner() const override
    {
        std::string vsync = !o_.vsync                ? "timer (--no-vsync)"
                            : vsync_->enabled() ? "FBIO_WAITFORVSYNC"
                                                : "timer (FBIO_WAITFORVSYNC: " + vsync_->reason() + ")";
        char period[32];
        std::snprintf(period, sizeof period, "%.2f Hz", 1e9 / static_cast<double>(timer_.period_ns()));
        return "fb " + o_.device + " (" + g_.id + "): " + std::to_string(g_.xres) + "x" + std::to_string(g_.yres) +
               ", virtual " + std::to_string(g_.xres_virtual) + "x" + std::to_string(g_.yres_virtual) + ", offset " +
               std::to_string(g_.xoffset) + "," + std::to_string(g_.yoffset) + ", line_length " +
               std::to_string(g_.line_length) + ", " + std::to_string(g_.bits_per_pixel) + " bpp " +
               field_text('r', g_.red) + " " + field_text('g', g_.green) + " " + field_text('b', g_.blue) + " " +
               field_text('a', g_.transp) + " -> " + render::format_name(format_) + (flipping_ ? ", page flip" : ", copy") +
               ", vsync " + vsync + " " + period + ", rotation " + std::to_string(90 * static_cast<int>(o_.rotate));
    }

    void present(const render::image_view& frame) override { present_frame_and_clear(frame, std::nullopt); }

    void present_and_clear(const render::image_view& frame, std::uint32_t clear_rgb) override
    {
        present_frame_and_clear(frame, clear_rgb);
    }

private:
    void present_frame_and_clear(const render::image_view& frame, std::optional<std::uint32_t> clear)
    {
        if (frame.width != mode_.width || frame.height != mode_.height || (vt_ != nullptr && !vt_->active())) {
            if (clear) fill_frame(frame, *clear);  // nothing shown, but the next frame starts cleared all the same
            return;
        }
        present_frame(frame, clear);
        if (!o_.readback_dir.empty() && frames_ % o_.readback_every == 0) {
            std::string error;
            if ((frames_ == 0 && !start_readback(o_.readback_dir, banner(), error)) ||
                !write_readback(o_.readback_dir, frames_, at(shown_y_), static_cast<std::size_t>(g_.line_length), g_.xres,
                                g_.yres, format_, error))
                host::fatal(error.c_str());
        }
        ++frames_;
    }

    static void fill_frame(const render::image_view& frame, std::uint32_t rgb)
    {
        for (int y = 0; y < frame.height; ++y)
            render::fill_pixels(frame.row(y), frame.width, rgb);
    }

    // The last copy of the frame, into dst; with `clear`, the frame is
    // cleared row by row behind the conversion (one pass over the canvas).
    void convert_into(const render::image_view& frame, unsigned char* dst, std::size_t stride,
                      std::optional<std::uint32_t> clear) const
    {
        if (clear)
            render::convert_and_clear(frame, format_, dst, stride, o_.dither, *clear, o_.rotate);
        else
            render::convert(frame, format_, dst, stride, o_.dither, o_.rotate);
    }

    void present_frame(const render::image_view& frame, std::optional<std::uint32_t> clear)
    {
        std::size_t row_bytes = static_cast<std::size_t>(g_.xres) * bytes_;
        if (flipping_) {
            int hidden_y = shown_y_ >= g_.yres ? 0 : g_.yres;
            convert_into(frame, at(hidden_y), static_cast<std::size_t>(g_.line_length), clear);
            wait_for_frame();
            if (pan_to(hidden_y))
                return;
            // The driver would not pan: show the picture by copying from now on,
            // starting with this one, already converted in the hidden page.
            std::fprintf(stderr, "relhell: fb: FBIOPAN_DISPLAY on %s failed: %s; copying frames instead\n",
                         o_.device.c_str(), std::strerror(errno));
            flipping_ = false;
            back_.resize(row_bytes * static_cast<std::size_t>(g_.yres));
            for (int y = 0; y < g_.yres; ++y)
                std::memcpy(at(shown_y_ + y), at(hidden_y + y), row_bytes);
            return;
        }
        convert_into(frame, back_.data(), row_bytes, clear);
        wait_for_frame();
        for (int y = 0; y < g_.yres; ++y)
            std::memcpy(at(shown_y_ + y), back_.data() + static_cast<std::size_t>(y) * row_bytes, row_bytes);
    }

    // The first byte of the visible columns of virtual line y. When flipping,
    // the two pages start at lines 0 and yres.
    unsigned char* at(int y) const
    {
        return memory_ + static_cast<std::size_t>(y) * static_cast<std::size_t>(g_.line_length) +
               static_cast<std::size_t>(g_.xoffset) * bytes_;
    }

    bool pan_to(int y)
    {
        fb_var_screeninfo v{};
        if (ioctl(fd_, FBIOGET_VSCREENINFO, &v) != 0)
            return false;
        v.xoffset = static_cast<__u32>(g_.xoffset);
        v.yoffset = static_cast<__u32>(y);
        if (ioctl(fd_, FBIOPAN_DISPLAY, &v) != 0)
            return false;
        shown_y_ = y;
        return true;
    }

    void wait_for_frame()
    {
        if (vsync_ != nullptr && vsync_->enabled()) {
            if (vsync_->wait())
                return;
            use_timer(true);
        }
        timer_.wait();
    }

    // Falls back to a timer at the period seen while vsync worked (else the
    // period of the mode's timings, already set).
    void use_timer(bool say)
    {
        std::int64_t seen = vsync_->measured_period_ns();
        if (seen > 2'000'000 && seen < 100'000'000)
            timer_ = frame_timer(seen);
        if (say)
            std::fprintf(stderr, "relhell: fb: FBIO_WAITFORVSYNC on %s: %s; frame timer at %.2f Hz instead\n",
                         o_.device.c_str(), vsync_->reason().c_str(), 1e9 / static_cast<double>(timer_.period_ns()));
    }

    int fd_;
    fb_geometry g_;
    render::pixel_format format_;
    fb_options o_;
    unsigned char* memory_;
    std::size_t bytes_ = static_cast<std::size_t>(render::bytes_per_pixel(format_));
    host::video_mode mode_;
    bool flipping_ = false;
    std::vector<unsigned char> back_;
    std::unique_ptr<vsync_waiter> vsync_;
    frame_timer timer_;
    int shown_y_;
    int original_y_;
    long long frames_ = 0;
    std::unique_ptr<vt_console> vt_;
};

}  // namespace

bool fb_format(const fb_geometry& g, render::pixel_format& format, std::string& why)
{
    if (g.bits_per_pixel == 32 && is(g.green, 8, 8) && is(g.red, 16, 8) && is(g.blue, 0, 8))
        format = render::pixel_format::xrgb8888;
    else if (g.bits_per_pixel == 32 && is(g.green, 8, 8) && is(g.red, 0, 8) && is(g.blue, 16, 8))
        format = render::pixel_format::xbgr8888;
    else if (g.bits_per_pixel == 16 && is(g.green, 5, 6) && is(g.red, 11, 5) && is(g.blue, 0, 5))
        format = render::pixel_format::rgb565;
    else if (g.bits_per_pixel == 16 && is(g.green, 5, 6) && is(g.red, 0, 5) && is(g.blue, 11, 5))
        format = render::pixel_format::bgr565;
    else {
        why = "fb: unsupported pixel layout " + std::to_string(g.bits_per_pixel) + " bpp " + field_text('r', g.red) +
              " " + field_text('g', g.green) + " " + field_text('b', g.blue) +
              " (supported: xrgb8888, xbgr8888, rgb565, bgr565)";
        return false;
    }
    return true;
}

std::int64_t fb_refresh_period_ns(const fb_geometry& g)
{
    std::int64_t htotal = std::int64_t{g.xres} + g.left_margin + g.right_margin + g.hsync_len;
    std::int64_t vtotal = std::int64_t{g.yres} + g.upper_margin + g.lower_margin + g.vsync_len;
    std::int64_t period = static_cast<std::int64_t>(g.pixclock) * htotal * vtotal / 1000;  // ps -> ns
    return period >= 2'000'000 && period <= 100'000'000 ? period : 1'000'000'000 / 60;
}

std::unique_ptr<host::frame_sink> open_fb_memory(int fd, const fb_geometry& g, const fb_options& o, std::string& error)
{
    render::pixel_format format{};
    if (!fb_format(g, format, error) || !fits(g, error)) {
        close(fd);
        return nullptr;
    }
    void* memory = mmap(nullptr, g.smem_len, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    if (memory == MAP_FAILED) {
        error = "fb: mmap of " + std::to_string(g.smem_len) + " bytes of " + o.device + " failed: " + std::strerror(errno);
        close(fd);
        return nullptr;
    }
    return std::make_unique<fb_sink>(fd, g, format, o, memory);
}

std::unique_ptr<host::frame_sink> open_fbdev(const fb_options& o, std::string& error)
{
    int fd = open(o.device.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
        error = open_failure(o.device);
        return nullptr;
    }
    fb_var_screeninfo var{};
    fb_fix_screeninfo fix{};
    const char* call = ioctl(fd, FBIOGET_VSCREENINFO, &var) != 0   ? "FBIOGET_VSCREENINFO"
                       : ioctl(fd, FBIOGET_FSCREENINFO, &fix) != 0 ? "FBIOGET_FSCREENINFO"
                                                                   : nullptr;
    if (call != nullptr) {
        error = "fb: " + std::string(call) + " on " + o.device + " failed: " + std::strerror(errno);
        close(fd);
        return nullptr;
    }
    std::unique_ptr<host::frame_sink> sink = open_fb_memory(fd, geometry_of(var, fix), o, error);
    if (sink != nullptr && o.console) {
        std::unique_ptr<vt_console> vt = open_vt(error);
        if (vt == nullptr) {
            error += " (--no-console draws anyway)";
            return nullptr;
        }
        static_cast<fb_sink*>(sink.get())->take_console(std::move(vt));
    }
    return sink;
}

}  // namespace platform
