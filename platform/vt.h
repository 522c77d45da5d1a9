// The Linux virtual console under a framebuffer game (see vt.cpp).
#pragma once

#include <memory>
#include <string>

namespace platform {

// Whether fd is a Linux virtual console (KDGKBTYPE answers on it).
bool is_vt(int fd);

// The VT taken over for graphics: text off, console keyboard off, cursor
// hidden, switching handled by us (VT_PROCESS). Destroying it restores all.
class vt_console {
public:
    virtual ~vt_console() = default;

    // Handles a pending switch request. Returns +1 when the display was just
    // given back to us (redraw everything), -1 when it was just taken away
    // (`release` ran first: drop DRM master, stop touching the screen), 0
    // when nothing changed.
    virtual int poll(void (*release)(void*) = nullptr, void* context = nullptr) = 0;

    // Whether the display is ours now.
    virtual bool active() const = 0;
};

// Takes over the VT that standard input (or else /dev/tty) is. Returns null
// with a one-line `error` when there is none or an ioctl fails.
std::unique_ptr<vt_console> open_vt(std::string& error);

}  // namespace platform
