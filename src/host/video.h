// The frame sink: where finished frames go (a framebuffer, a DRM screen, a
// terminal, image dumps, nowhere), as the game sees it.
//
// Who calls what, and when (one thread, the game loop):
//   platform main()  opens exactly one sink before the first frame and closes
//                    it (destroys it) after the last one; it restores the
//                    console on every way out, also without the game's help.
//   game, per frame  mode()     -> the size to draw at this frame (it can
//                                  change between frames: a terminal resize);
//                    visible()  -> false while the screen belongs to someone
//                                  else (switched away from our VT): keep
//                                  simulating, skip drawing and presenting;
//                    present()  -> hands over the finished frame, drawn at
//                                  exactly mode().width x mode().height.
//   present() returns when the frame is on its way to the screen; a sink that
//   syncs to the display blocks in it until the next vertical blank, so the
//   game should not pace itself a second time (see paced()).
#pragma once

#include <cstdint>
#include <string>


#include "render/canvas.h"
#include "render/fill.h"

namespace host {

// The picture the game draws: its size in pixels, before any screen
// rotation (the sink rotates in its final copy).
struct video_mode {
    int width = 0;
    int height = 0;
};

class frame_sink {
public:
    virtual ~frame_sink() = default;

    // The size the next frame must be drawn at. Handles a pending resize.
    virtual video_mode mode() = 0;

    // Whether frames are shown now (false while our VT is switched away).
    // Handles a pending VT switch (release or acquire) first.
    virtual bool visible() { return true; }

    // Takes one finished frame of mode() size. May block until vertical sync.
    virtual void present(const render::image_view& frame) = 0;

    // present(), then every pixel of `frame` set to clear_rgb, for a game
    // whose next frame starts from that colour. A sink whose last copy
    // converts (fb, DRM) clears each row right after converting it, while it
    // is still in the cache (render::convert_and_clear); the others present,
    // then clear.
    virtual void present_and_clear(const render::image_view& frame, std::uint32_t clear_rgb)
    {
        present(frame);
        for (int y = 0; y < frame.height; ++y) render::fill_pixels(frame.row(y), frame.width, clear_rgb);
    }

    // True when present() itself waits for the display (vsync or page flip),
    // so the game loop must not add its own frame timer.
    virtual bool paced() const { return false; }

    // One line describing the device and format, printed at start and stored
    // with dumps ("fb /dev/fb0: 1920x1080 ... -> xrgb8888").
    virtual std::string banner() const = 0;
};

}  // namespace host
