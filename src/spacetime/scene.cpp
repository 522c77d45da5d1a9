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

// The ribbon of half-width h around the polyline: at each vertex the offset along the mean of
// the two segments' normals, lengthened to keep the ribbon's width (h / cos of half the turn,
// at most 2h: sharper turns are cut short), at the ends along the end segment's normal. Closed:
// the two offset outlines, opposite ways round (nonzero: the ring between them; an outline
// smaller than the width fills). Open: one contour out along one side and back the other.
void scene::stroke(render::painter& p, std::span<const render::point> points, double width, render::colour c, bool closed)
{
    at_.clear();
    for (const render::point& q : points) {
        xy v{q.x.to_double(), q.y.to_double()};
        if (at_.empty() || std::fabs(v.x - at_.back().x) + std::fabs(v.y - at_.back().y) > 1e-3) at_.push_back(v);
    }
    if (closed && at_.size() > 1 && std::fabs(at_[0].x - at_.back().x) + std::fabs(at_[0].y - at_.back().y) <= 1e-3) at_.pop_back();
    std::size_t n = at_.size();
    double h = 0.5 * width;
    if (n == 1) return p.fill_circle(render::pt(at_[0].x, at_[0].y), render::fixed::from_double(h), c);
    if (n == 2) closed = false;
    std::size_t segments = closed ? n : n - 1;
    normal_.resize(segments);
    for (std::size_t j = 0; j < segments; ++j) {
        const xy &a = at_[j], &b = at_[(j + 1) % n];
        double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
        normal_[j] = {-dy / len, dx / len};
    }
    left_.clear(), right_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        bool end = !closed && (i == 0 || i == n - 1);
        xy a = normal_[closed ? (i + segments - 1) % segments : i == 0 ? 0 : i - 1];
        xy b = normal_[end && i == n - 1 ? segments - 1 : i % segments];
        xy m{a.x + b.x, a.y + b.y};
        double len = std::hypot(m.x, m.y);
        xy off{h * a.x, h * a.y};
        if (len > 1e-9) {
            double cos_half = (m.x * a.x + m.y * a.y) / len;
            double k = h / std::max(cos_half, 0.5) / len;
            off = {k * m.x, k * m.y};
        }
        left_.push_back(render::pt(at_[i].x + off.x, at_[i].y + off.y));
        right_.push_back(render::pt(at_[i].x - off.x, at_[i].y - off.y));
    }
    if (closed) left_.push_back(left_[0]), right_.push_back(right_[0]);
    fill_ribbon(p, c);
}

// Fills the ribbon between left_ and right_ in pieces of consecutive quads whose bounding box
// stays small: the rasterizer's cost grows with the box of what it fills, and an outline
// across the picture (a ring of the light cone) would otherwise cost a sweep of the whole
// picture for a few thousand pixels of line. Neighbouring pieces share their edge exactly.
void scene::fill_ribbon(render::painter& p, render::colour c)
{
    constexpr double piece_area = 64.0 * 64.0;  // square pixels of a piece's box
    std::size_t last = left_.size() - 1, start = 0;
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    auto grow = [&](const render::point& q) {
        double x = q.x.to_double(), y = q.y.to_double();
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    };
    auto restart = [&](std::size_t at) {
        start = at;
        x0 = x1 = left_[at].x.to_double(), y0 = y1 = left_[at].y.to_double();
        grow(right_[at]);
    };
    auto emit = [&](std::size_t end) {
        piece_.clear();
        for (std::size_t i = start; i <= end; ++i) piece_.push_back(left_[i]);
        for (std::size_t i = end + 1; i-- > start;) piece_.push_back(right_[i]);
        p.fill_polygon(piece_, c, render::fill_rule::nonzero);
    };
    restart(0);
    for (std::size_t i = 1; i <= last; ++i) {
        grow(left_[i]), grow(right_[i]);
        if (i < last && (x1 - x0) * (y1 - y0) > piece_area) {
            emit(i);
            restart(i);
        }
    }
    emit(last);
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
        switch (it.what) {
        case kind::line: stroke(p, pts, it.width, it.colour, false); break;
        case kind::closed_line: stroke(p, pts, it.width, it.colour, true); break;
        case kind::face:
            p.fill_polygon(pts, it.colour);
            if (it.outline.alpha > 0 && it.width > 0) stroke(p, pts, it.width, it.outline, true);
            break;
        case kind::dot: p.fill_circle(pts[0], render::fixed::from_double(it.width), it.colour); break;
        }
    }
    items_.clear();
    points_.clear();
}

}  // namespace spacetime
