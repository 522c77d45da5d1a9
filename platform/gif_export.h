// A replay as an animated GIF (giflib): every frame dithered onto one fixed palette, with
// the frame delays of the replay's own pace.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "render/canvas.h"

namespace platform {

// The 256 colours every frame uses: a 6x7x6 cube of red, green and blue levels (green, which
// the eye resolves best, gets the seventh) and four greys between the cube's.
std::vector<std::uint32_t> gif_palette();

// Palette indices of `frame` (xrgb pixels): each channel dithered onto its levels with an
// 8x8 ordered (Bayer) threshold, so flat areas keep their mean colour and frames compress.
void dither_to_palette(const render::image_view& frame, std::vector<unsigned char>& out);

// Frame delays in hundredths of a second for frames `every` ticks apart at `tick_rate`: whole
// numbers whose running sum stays within half a hundredth of the exact time.
class gif_clock {
public:
    gif_clock(int every, int tick_rate) : every_(every), rate_(tick_rate > 0 ? tick_rate : 1) {}
    int next_delay();

private:
    int every_, rate_;
    long long frames_ = 0;
};

// Writes FILE.gif: frames are appended as they come, into FILE.gif.part, renamed to FILE.gif
// by finish() (a failed or interrupted export leaves no half GIF under the name asked for).
class gif_writer {
public:
    gif_writer();
    ~gif_writer();
    // False with a one-line `error` naming the file when it cannot be created.
    bool open(const std::string& path, int width, int height, std::string& error);
    bool add(const render::image_view& frame, int delay_hundredths, std::string& error);
    bool finish(std::string& error);
    long long frames() const { return frames_; }

private:
    struct state;
    std::unique_ptr<state> s_;
    std::string path_;
    int width_ = 0, height_ = 0;
    long long frames_ = 0;
};

}  // namespace platform
