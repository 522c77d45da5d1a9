// Depth-ordered drawing of 3-D outlines and faces on top of the software painter.
//
// Primitives are collected in 3-D, cut at the camera's near plane, projected, and drawn far to
// near when flush() is called (the painter's algorithm, per primitive: the mean depth of its
// points is its key; equal keys keep their order, so a frame is a pure function of its input).
// Every primitive fades with its depth: its opacity is multiplied by
// 1 / (1 + (depth / fade)^2), so far parts of spacetime recede into the background.
//
// Lines are stroked as one ribbon each (mitred joins, butt ends): the polyline offset by half
// the width on both sides, filled once. A frame holds thousands of short thin outlines, and
// one ribbon has a few edges per vertex where a union of round-capped segments has dozens.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "render/painter.h"
#include "spacetime/camera.h"

namespace spacetime {

class scene {
public:
    scene(const camera& c, double fade) : camera_(c), fade_(fade) {}

    const spacetime::camera& view() const { return camera_; }

    // A line through the points (closed: back to the first); `width` in pixels.
    void polyline(std::span<const vec3> points, render::colour c, double width, bool closed = false);
    // A filled convex or simple polygon (a face of a block), with an optional outline.
    void face(std::span<const vec3> points, render::colour fill, render::colour outline, double width);
    // A disc of `radius` pixels at a point (markers, object centres).
    void dot(vec3 at, double radius, render::colour c);

    std::size_t size() const { return items_.size(); }
    // Draws everything far to near and empties the scene.
    void flush(render::painter& p);

private:
    enum class kind : std::uint8_t { line, closed_line, face, dot };
    struct item {
        double depth;
        kind what;
        render::colour colour, outline;
        double width;
        std::uint32_t first, count;
    };
    void add(kind k, std::span<const vec3> view_points, render::colour c, render::colour outline, double width);
    void add_cut_line(std::span<const vec3> view_points, render::colour c, double width, bool closed);
    render::colour faded(render::colour c, double depth) const;
    void stroke(render::painter& p, std::span<const render::point> points, double width, render::colour c, bool closed);
    void fill_ribbon(render::painter& p, render::colour c);

    spacetime::camera camera_;
    double fade_;
    std::vector<item> items_;
    std::vector<render::point> points_;
    std::vector<vec3> scratch_, cut_;
    std::vector<std::uint32_t> order_;
    struct xy {
        double x, y;
    };
    std::vector<xy> at_, normal_;
    std::vector<render::point> left_, right_, piece_;
};

}  // namespace spacetime
