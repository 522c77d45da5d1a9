// Output conversion: the working-format canvas into the bytes of a screen.
//
// This is the last copy of every frame (into a framebuffer's back page, a
// DRM dumb buffer, a dump), so it also carries the screen rotation of
// vertical arcade monitors: the destination is the rotated image.
#pragma once

#include <cstddef>
#include <cstdint>

#include "render/canvas.h"

namespace render {

// Clockwise rotation of the picture on the screen. For 90 and 270 the
// destination is src.height pixels wide and src.width pixels tall.
enum class rotation { r0, r90, r180, r270 };

// Writes src into dst (rows dst_stride bytes apart, dst_stride >= the
// destination width times bytes_per_pixel(format)) in `format`; `dither`
// applies ordered (Bayer 4x4) dithering when the format has fewer than
// 8 bits per channel, and is ignored otherwise.
void convert(const image_view& src, pixel_format format, void* dst, std::size_t dst_stride, bool dither,
             rotation rot = rotation::r0);

// convert(), then every pixel of src set to clear_rgb: the end of one frame
// and the start of the next in one pass over the canvas (each row is
// cleared right after it is converted, while it is still in the cache).
// Same bytes in dst as convert().
void convert_and_clear(const image_view& src, pixel_format format, void* dst, std::size_t dst_stride, bool dither,
                       std::uint32_t clear_rgb, rotation rot = rotation::r0);

// The inverse, for reading dumps back: the bytes of a `format` screen (rows
// src_stride bytes apart, no rotation) into dst's width x height pixels.
// 16-bit channels widen by bit replication (31 -> 255, 63 -> 255).
void unpack(const void* src, std::size_t src_stride, pixel_format format, const image_view& dst);

// Names as in the kernel's fourcc list, lower case: "xrgb8888", "rgb565"...
const char* format_name(pixel_format format);
// Parses a name of format_name; false for anything else.
bool parse_format(const char* name, pixel_format& out);

}  // namespace render
