// The DRM/KMS dumb-buffer sink (see drm.cpp).
#pragma once

#include <memory>
#include <string>

#include "host/video.h"
#include "render/convert.h"

namespace platform {

struct drm_options {
    std::string device = "/dev/dri/card0";
    render::rotation rotate = render::rotation::r0;
    bool console = true;  // take over the VT (graphics mode, keyboard off)
    std::string readback_dir;  // non-empty: dump the shown buffer after frames (headless.h)
    int readback_every = 1;
};

// Opens the card, picks the first connected connector and its preferred
// mode, allocates two dumb buffers and shows the first. Returns null with a
// one-line `error` naming the device, the call and the reason.
std::unique_ptr<host::frame_sink> open_drm(const drm_options& o, std::string& error);

}  // namespace platform
