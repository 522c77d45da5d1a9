// DRM/KMS sink: two dumb buffers, page flips on the first connected output.
//
// Drives: /dev/dri/cardN through the legacy KMS interface (the boards where
// fbdev is an emulation that cannot double-buffer: a Raspberry Pi under the
// KMS driver). Depends on: libdrm (xf86drm.h, xf86drmMode.h: it sizes the
// two-pass resource queries for us), the dumb-buffer ioctls, mmap,
// render::convert, vt.h. Restores on exit (every way out, see restore.h): the
// CRTC as it was found (framebuffer, position, mode), the VT; DRM master is
// dropped while our VT is switched away.
#include "drm.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>

#include "headless.h"
#include "host/system.h"
#include "restore.h"
#include "vt.h"

namespace platform {
namespace {

constexpr int poll_timeout_ms = 100;  // a flip event later than this is lost

// The CRTC as found, kept where the signal-safe undo can reach it.
struct saved_crtc {
    int fd = -1;
    drm_mode_crtc crtc{};
    std::uint32_t connector = 0;
};
saved_crtc saved;

// Async-signal-safe: one ioctl.
void undo_crtc(void*)
{
    if (saved.fd < 0)
        return;
    drm_mode_crtc c = saved.crtc;
    c.set_connectors_ptr = reinterpret_cast<std::uintptr_t>(&saved.connector);
    c.count_connectors = 1;
    ioctl(saved.fd, DRM_IOCTL_MODE_SETCRTC, &c);
}

std::string failed(const std::string& device, const char* call)
{
    return "drm: " + std::string(call) + " on " + device + " failed: " + std::strerror(errno);
}

struct dumb_buffer {
    std::uint32_t handle = 0, pitch = 0, fb_id = 0;
    std::uint64_t size = 0;
    unsigned char* pixels = nullptr;
};

// The output chosen: connector, mode, CRTC.
struct output_choice {
    std::uint32_t connector = 0, crtc = 0;
    drmModeModeInfo mode{};
    const char* type = "?";
};

bool choose_output(int fd, const std::string& device, output_choice& out, std::string& error)
{
    drmModeRes* res = drmModeGetResources(fd);
    if (res == nullptr)
        return error = failed(device, "drmModeGetResources"), false;
    bool found = false;
    for (int i = 0; i < res->count_connectors && !found; ++i) {
        drmModeConnector* c = drmModeGetConnector(fd, res->connectors[i]);
        if (c == nullptr)
            continue;
        if (c->connection == DRM_MODE_CONNECTED && c->count_modes > 0) {
            out.connector = c->connector_id;
            out.mode = c->modes[0];
            for (int m = 0; m < c->count_modes; ++m)
                if (c->modes[m].type & DRM_MODE_TYPE_PREFERRED) {
                    out.mode = c->modes[m];
                    break;
                }
            out.type = drmModeGetConnectorTypeName(c->connector_type);
            // The CRTC it is on now, else the first its encoders can drive.
            drmModeEncoder* e = c->encoder_id != 0 ? drmModeGetEncoder(fd, c->encoder_id) : nullptr;
            if (e != nullptr && e->crtc_id != 0)
                out.crtc = e->crtc_id;
            drmModeFreeEncoder(e);
            for (int k = 0; k < c->count_encoders && out.crtc == 0; ++k) {
                drmModeEncoder* enc = drmModeGetEncoder(fd, c->encoders[k]);
                for (int j = 0; enc != nullptr && j < res->count_crtcs && out.crtc == 0; ++j)
                    if (enc->possible_crtcs & (1u << j))
                        out.crtc = res->crtcs[j];
                drmModeFreeEncoder(enc);
            }
            found = out.crtc != 0;
        }
        drmModeFreeConnector(c);
    }
    drmModeFreeResources(res);
    if (!found)
        error = "drm: no connected output with a mode and a CRTC on " + device;
    return found;
}

class drm_sink final : public host::frame_sink {
public:
    drm_sink(int fd, const drm_options& o, const output_choice& out) : fd_(fd), o_(o), out_(out)
    {
        int w = out.mode.hdisplay, h = out.mode.vdisplay;
        bool portrait = o.rotate == render::rotation::r90 || o.rotate == render::rotation::r270;
        mode_ = portrait ? host::video_mode{h, w} : host::video_mode{w, h};
    }

    ~drm_sink() override
    {
        wait_flip();
        drop_undo(undo_);
        undo_crtc(nullptr);
        saved = saved_crtc{};
        for (dumb_buffer& b : buffers_)
            release(b);
        vt_.reset();
        close(fd_);
    }

    bool start(std::string& error)
    {
        drmModeCrtc* crtc = drmModeGetCrtc(fd_, out_.crtc);
        if (crtc == nullptr)
            return error = failed(o_.device, "drmModeGetCrtc"), false;
        saved.fd = fd_;
        saved.connector = out_.connector;
        saved.crtc.crtc_id = crtc->crtc_id;
        saved.crtc.fb_id = crtc->buffer_id;
        saved.crtc.x = crtc->x;
        saved.crtc.y = crtc->y;
        saved.crtc.mode_valid = crtc->mode_valid;
        std::memcpy(&saved.crtc.mode, &crtc->mode, sizeof saved.crtc.mode);
        drmModeFreeCrtc(crtc);
        undo_ = push_undo(undo_crtc, nullptr);
        for (dumb_buffer& b : buffers_)
            if (!create(b, error))
                return false;
        if (drmModeSetCrtc(fd_, out_.crtc, buffers_[0].fb_id, 0, 0, &out_.connector, 1, &out_.mode) != 0)
            return error = failed(o_.device, "drmModeSetCrtc"), false;
        return true;
    }

    void take_console(std::unique_ptr<vt_console> vt) { vt_ = std::move(vt); }

    host::video_mode mode() override { return mode_; }
    bool paced() const override { return true; }

    bool visible() override
    {
        if (vt_ == nullptr)
            return true;
        if (vt_->poll(drop_master, this) > 0) {
            // Ours again: become master and show our picture again.
            drmSetMaster(fd_);
            drmModeSetCrtc(fd_, out_.crtc, buffers_[front_].fb_id, 0, 0, &out_.connector, 1, &out_.mode);
        }
        return vt_->active();
    }

    std::string banner() const override
    {
        char text[256];
        std::snprintf(text, sizeof text,
                      "drm %s: connector %u (%s) %ux%u@%u, crtc %u, 2 dumb buffers xrgb8888 pitch %u, %s, rotation %d",
                      o_.device.c_str(), out_.connector, out_.type, out_.mode.hdisplay, out_.mode.vdisplay,
                      out_.mode.vrefresh, out_.crtc, buffers_[0].pitch, flips_ ? "page flip" : "set crtc per frame",
                      90 * static_cast<int>(o_.rotate));
        return text;
    }

    void present(const render::image_view& frame) override { show(frame, std::nullopt); }

    void present_and_clear(const render::image_view& frame, std::uint32_t clear_rgb) override { show(frame, clear_rgb); }

private:
    // With `clear`, the frame is cleared row by row behind the conversion
    // (render::convert_and_clear: one pass over the canvas).
    void show(const render::image_view& frame, std::optional<std::uint32_t> clear)
    {
        if (frame.width != mode_.width || frame.height != mode_.height || (vt_ != nullptr && !vt_->active())) {
            for (int y = 0; clear && y < frame.height; ++y)
                render::fill_pixels(frame.row(y), frame.width, *clear);
            return;
        }
        wait_flip();  // the back buffer is free once the last flip happened
        int back = 1 - front_;
        if (clear)
            render::convert_and_clear(frame, render::pixel_format::xrgb8888, buffers_[back].pixels,
                                      buffers_[back].pitch, false, *clear, o_.rotate);
        else
            render::convert(frame, render::pixel_format::xrgb8888, buffers_[back].pixels, buffers_[back].pitch, false,
                            o_.rotate);
        if (flips_ && drmModePageFlip(fd_, out_.crtc, buffers_[back].fb_id, DRM_MODE_PAGE_FLIP_EVENT, this) == 0) {
            flip_pending_ = true;
        } else {
            if (flips_)
                std::fprintf(stderr, "relhell: drm: page flip on %s failed: %s; setting the CRTC per frame\n",
                             o_.device.c_str(), std::strerror(errno));
            flips_ = false;
            drmModeSetCrtc(fd_, out_.crtc, buffers_[back].fb_id, 0, 0, &out_.connector, 1, &out_.mode);
        }
        front_ = back;
        if (!o_.readback_dir.empty() && frames_ % o_.readback_every == 0)
            read_back();
        ++frames_;
    }

private:
    void read_back()
    {
        wait_flip();  // the buffer is on the screen now
        std::string error;
        const dumb_buffer& b = buffers_[front_];
        if ((frames_ == 0 && !start_readback(o_.readback_dir, banner(), error)) ||
            !write_readback(o_.readback_dir, frames_, b.pixels, b.pitch, out_.mode.hdisplay, out_.mode.vdisplay,
                            render::pixel_format::xrgb8888, error))
            host::fatal(error.c_str());
    }

    static void drop_master(void* self) { drmDropMaster(static_cast<drm_sink*>(self)->fd_); }

    static void on_flip(int, unsigned, unsigned, unsigned, void* self) { static_cast<drm_sink*>(self)->flip_pending_ = false; }

    void wait_flip()
    {
        drmEventContext events{};
        events.version = 2;
        events.page_flip_handler = on_flip;
        while (flip_pending_) {
            pollfd p{fd_, POLLIN, 0};
            int n = poll(&p, 1, poll_timeout_ms);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0 || drmHandleEvent(fd_, &events) != 0)
                flip_pending_ = false;  // lost: do not wait forever
        }
    }

    bool create(dumb_buffer& b, std::string& error)
    {
        drm_mode_create_dumb create{};
        create.width = out_.mode.hdisplay;
        create.height = out_.mode.vdisplay;
        create.bpp = 32;
        if (ioctl(fd_, DRM_IOCTL_MODE_CREATE_DUMB, &create) != 0)
            return error = failed(o_.device, "DRM_IOCTL_MODE_CREATE_DUMB"), false;
        b.handle = create.handle;
        b.pitch = create.pitch;
        b.size = create.size;
        if (drmModeAddFB(fd_, create.width, create.height, 24, 32, b.pitch, b.handle, &b.fb_id) != 0)
            return error = failed(o_.device, "drmModeAddFB"), false;
        drm_mode_map_dumb map{};
        map.handle = b.handle;
        if (ioctl(fd_, DRM_IOCTL_MODE_MAP_DUMB, &map) != 0)
            return error = failed(o_.device, "DRM_IOCTL_MODE_MAP_DUMB"), false;
        void* p = mmap(nullptr, b.size, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, static_cast<off_t>(map.offset));
        if (p == MAP_FAILED)
            return error = failed(o_.device, "mmap of a dumb buffer"), false;
        b.pixels = static_cast<unsigned char*>(p);
        std::memset(b.pixels, 0, b.size);
        return true;
    }

    void release(dumb_buffer& b)
    {
        if (b.pixels != nullptr)
            munmap(b.pixels, b.size);
        if (b.fb_id != 0)
            drmModeRmFB(fd_, b.fb_id);
        if (b.handle != 0) {
            drm_mode_destroy_dumb destroy{};
            destroy.handle = b.handle;
            ioctl(fd_, DRM_IOCTL_MODE_DESTROY_DUMB, &destroy);
        }
        b = dumb_buffer{};
    }

    int fd_;
    drm_options o_;
    output_choice out_;
    host::video_mode mode_;
    dumb_buffer buffers_[2];
    int front_ = 0;
    long long frames_ = 0;
    bool flips_ = true;
    bool flip_pending_ = false;
    int undo_ = -1;
    std::unique_ptr<vt_console> vt_;
};

}  // namespace

std::unique_ptr<host::frame_sink> open_drm(const drm_options& o, std::string& error)
{
    if (saved.fd >= 0) {
        error = "drm: already open";
        return nullptr;
    }
    int fd = open(o.device.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
        error = "drm: cannot open " + o.device + ": " + std::strerror(errno) +
                (errno == EACCES ? " (add the user to group 'video')" : "");
        return nullptr;
    }
    std::uint64_t has_dumb = 0;
    if (drmGetCap(fd, DRM_CAP_DUMB_BUFFER, &has_dumb) != 0 || has_dumb == 0) {
        error = "drm: " + o.device + " offers no dumb buffers";
        close(fd);
        return nullptr;
    }
    output_choice out;
    if (!choose_output(fd, o.device, out, error)) {
        close(fd);
        return nullptr;
    }
    auto sink = std::make_unique<drm_sink>(fd, o, out);
    if (o.console) {
        std::unique_ptr<vt_console> vt = open_vt(error);
        if (vt == nullptr) {
            error += " (--no-console draws anyway)";
            return nullptr;
        }
        sink->take_console(std::move(vt));
    }
    if (!sink->start(error))
        return nullptr;
    return sink;
}

}  // namespace platform
