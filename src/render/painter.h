// Drawing into a canvas: the light context the game renders a frame with.
//
// A painter targets one image_view and owns only scratch memory (the
// rasterizer's cells and outline points), so after the first frame drawing
// allocates nothing. No state lives in globals; use one painter per thread.
// Coordinates are 26.6 sub-pixel points (fixed.h); pixel (i, j) covers the
// square [i, i+1) x [j, j+1). Angles are radians measured from +x towards +y
// (clockwise on the screen, whose y axis points down).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "render/canvas.h"
#include "render/fixed.h"
#include "render/raster.h"

namespace render {

// A colour in the working format (0x00RRGGBB) with an opacity.
struct colour {
    std::uint32_t rgb = 0;
    std::uint8_t alpha = 255;
};

class painter {
public:
    explicit painter(image_view target) : target_(target) {}

    const image_view& target() const { return target_; }
    void set_target(image_view target) { target_ = target; }

    void clear(std::uint32_t rgb);
    // Pixel-aligned rectangle, clipped; blended when alpha < 255.
    void fill_rect(int x, int y, int w, int h, colour c);

    // Polygons: one contour, or several (holes) combined by `rule`.
    void fill_polygon(std::span<const point> contour, colour c, fill_rule rule = fill_rule::nonzero);
    void fill_contours(std::span<const std::span<const point>> contours, colour c, fill_rule rule);

    // Strokes of `width` pixels with round caps and joins.
    void line(point a, point b, fixed width, colour c);
    void polyline(std::span<const point> points, fixed width, colour c, bool closed = false);
    // The outline line() fills: a capsule around ab, its half circles
    // flattened to within 0.06 px. Valid until the next drawing call.
    std::span<const point> capsule_outline(point a, point b, fixed width);

    // Circles: filled discs, rings, and arcs from angle `from` to `to`
    // (increasing; a span of 2*pi or more is the whole circle). Only the part
    // near the canvas is ever flattened, so radii of 10^7 px are cheap.
    void fill_circle(point centre, fixed radius, colour c);
    void stroke_circle(point centre, fixed radius, fixed width, colour c);
    void arc(point centre, fixed radius, double from, double to, fixed width, colour c);

    // Custom paths: begin_path() empties the path (clipped to the target)
    // and returns it; add contours or edges to it, then fill_path().
    rasterizer& begin_path();
    void fill_path(colour c, fill_rule rule);

    // Blends one pixel run (used by text and by the sweep); no clipping.
    void blend_run(int x, int y, int length, colour c);
    // On one row from x, `length` pixels: those whose mask byte is not zero
    // (fill_mask), or whose bit is set (fill_bits: pixel x + k is bit k % 8
    // of bits[k / 8], the low bit leftmost; (length + 7) / 8 bytes are read),
    // get the colour, blended when alpha < 255; no clipping. Glyphs are drawn
    // with them.
    void fill_mask(int x, int y, const std::uint8_t* mask, int length, colour c);
    void fill_bits(int x, int y, const std::uint8_t* bits, int length, colour c);

private:
    void add_capsule(point a, point b, double radius);
    void build_capsule(point a, point b, double radius);  // into scratch_
    const std::vector<double>& half_turn(int n);
    // Half circles of up to this many steps (radii up to some 500 px) use
    // cached tables of directions.
    static constexpr std::size_t max_cached_turn = 128;

    image_view target_;
    rasterizer raster_;
    std::vector<point> scratch_;
    std::vector<std::vector<double>> half_turns_;  // by step count, see half_turn
};

}  // namespace render
