// The canvas every frame is drawn into, and the pixel formats frames leave in.
//
// Working format: one uint32_t per pixel, 0x00RRGGBB with 8-bit sRGB
// channels (XRGB8888 as a little-endian machine stores it). Rows are
// `stride` pixels apart, stride >= width. Output conversion to the formats of
// Linux framebuffers happens once per frame, in the final copy.
#pragma once

#include <cstdint>
#include <vector>

#include "render/memory.h"

namespace render {

// A window onto pixels owned elsewhere (a canvas, a mapped buffer).
struct image_view {
    std::uint32_t* pixels = nullptr;
    int width = 0;
    int height = 0;
    int stride = 0;  // in pixels

    std::uint32_t* row(int y) const { return pixels + static_cast<std::ptrdiff_t>(y) * stride; }
};

// Pixels owned by the canvas.
class canvas {
public:
    canvas() = default;
    canvas(int width, int height, int stride = 0)
        : width_(width), height_(height), stride_(stride > width ? stride : width),
          pixels_(static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height))
    {
    }

    int width() const { return width_; }
    int height() const { return height_; }
    int stride() const { return stride_; }
    std::uint32_t* row(int y) { return pixels_.data() + static_cast<std::ptrdiff_t>(y) * stride_; }
    const std::uint32_t* row(int y) const { return pixels_.data() + static_cast<std::ptrdiff_t>(y) * stride_; }
    image_view view() { return {pixels_.data(), width_, height_, stride_}; }

private:
    int width_ = 0;
    int height_ = 0;
    int stride_ = 0;
    std::vector<std::uint32_t, buffer_allocator<std::uint32_t>> pixels_;
};

// Formats named as the kernel's DRM fourcc codes name them, by the order of
// the fields from the most significant bit of the little-endian pixel word.
enum class pixel_format {
    xrgb8888,  // 32 bpp, red in bits 16..23
    xbgr8888,  // 32 bpp, red in bits 0..7
    rgb565,    // 16 bpp, red in bits 11..15 (the Raspberry Pi default)
    bgr565,    // 16 bpp, red in bits 0..4
};

inline int bytes_per_pixel(pixel_format f) { return f == pixel_format::rgb565 || f == pixel_format::bgr565 ? 2 : 4; }

}  // namespace render
