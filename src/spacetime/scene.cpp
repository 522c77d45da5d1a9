// Depth-ordered 3-D outlines and faces (see scene.h).
#include "spacetime/scene.h"

#include <algorithm>
#include <cmath>

namespace spacetime {

namespace {

// The point of segment a-b (camera coordinates) on the near plane z = near.
vec3 on_near_plane(vec3 a, vec3 b, double near)
{
    double f = (near - a.z) / (b.z - a.z);
    return a + f * (b - a);
}

}  // namespace

render::colour scene::faded(render::colour c, double depth) const
{
    double k = fade_ > 0 ? 1 / (1 + (depth / fade_) * (depth / fade_)) : 1;
    return {c.rgb, static_cast<std::uint8_t>(std::lround(c.alpha * k))};
}

void scene::add(kind k, std::span<const vec3> v, render::colour c, render::colour outline, double width)
{
    if (v.empty()) return;
    double depth = 0;
    std::uint32_t first = static_cast<std::uint32_t>(points_.size());
    for (const vec3& q : v) {
        auto s = camera_.project_view(q);
        if (!s) s = projected{camera_.cx, camera_.cy, camera_.near};  // only for points on the plane
        points_.push_back(render::pt(s->x, s->y));
        depth += std::sqrt(spacetime::dot(q, q));
    }
    depth /= static_cast<double>(v.size());
    render::colour cf = faded(c, depth), of = faded(outline, depth);
    if (cf.alpha == 0 && of.alpha == 0) {
        points_.resize(first);
        return;
    }
    items_.push_back({depth, k, cf, of, width, first, static_cast<std::uint32_t>(v.size())});
}

// Splits a line at the near plane into the pieces in front of it.
void scene::add_cut_line(std::span<const vec3> v, render::colour c, double width, bool closed)
{
    double near = camera_.near * 1.0001;
    bool all_in = std::all_of(v.begin(), v.end(), [&](const vec3& q) { return q.z > near; });
    if (all_in) return add(closed ? kind::closed_line : kind::line, v, c, c, width);
    std::size_t n = v.size(), segments = closed ? n : n - 1;
    cut_.clear();
    for (std::size_t i = 0; i < segments; ++i) {
        vec3 a = v[i], b = v[(i + 1) % n];
        bool ina = a.z > near, inb = b.z > near;
        if (!ina && !inb) continue;
        if (!ina) a = on_near_plane(a, b, near);
        if (!inb) b = on_near_plane(a, b, near);
        if (cut_.empty() || !ina) {
            if (cut_.size() > 1) add(kind::line, cut_, c, c, width);
            cut_.clear();
            cut_.push_back(a);
        }
        cut_.push_back(b);
        if (!inb) {
            add(kind::line, cut_, c, c, width);
            cut_.clear();
        }
    }
    if (cut_.size() > 1) add(kind::line, cut_, c, c, width);
}

void scene::polyline(std::span<const vec3> points, render::colour c, double width, bool closed)
{
    if (points.size() < 2) return;
    scratch_.clear();
    for (const vec3& q : points) scratch_.push_back(camera_.to_view(q));
    add_cut_line(scratch_, c, width, closed);
}

// The polygon cut by the near plane (Sutherland-Hodgman against one plane).
void scene::face(std::span<const vec3> points, render::colour fill, render::colour outline, double width)
{
    double near = camera_.near * 1.0001;
    scratch_.clear();
    std::size_t n = points.size();
    for (std::size_t i = 0; i < n; ++i) {
        vec3 a = camera_.to_view(points[i]), b = camera_.to_view(points[(i + 1) % n]);
        bool ina = a.z > near, inb = b.z > near;
        if (ina) scratch_.push_back(a);
        if (ina != inb) scratch_.push_back(on_near_plane(a, b, near));
    }
    if (scratch_.size() >= 3) add(kind::face, scratch_, fill, outline, width);
}

void scene::dot(vec3 at, double radius, render::colour c)
{
    vec3 v = camera_.to_view(at);
    if (v.z > camera_.near) add(kind::dot, std::span<const vec3>(&v, 1), c, c, radius);
}

void scene::flush(render::painter& p)
{
    order_.resize(items_.size());
    for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
    std::stable_sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
        return items_[a].depth > items_[b].depth;
    });
    for (std::uint32_t i : order_) {
        const item& it = items_[i];
        std::span<const render::point> pts(points_.data() + it.first, it.count);
        render::fixed w = render::fixed::from_double(it.width);
        switch (it.what) {
        case kind::line: p.polyline(pts, w, it.colour, false); break;
        case kind::closed_line: p.polyline(pts, w, it.colour, true); break;
        case kind::face:
            p.fill_polygon(pts, it.colour);
            if (it.outline.alpha > 0 && it.width > 0) p.polyline(pts, w, it.outline, true);
            break;
        case kind::dot: p.fill_circle(pts[0], w, it.colour); break;
        }
    }
    items_.clear();
    points_.clear();
}

}  // namespace spacetime
