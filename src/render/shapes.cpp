// Painter strokes and circles: outlines built in double (per shape, never per
// pixel), flattened to a fixed deviation, clipped to the canvas's neighbourhood
// before flattening so huge radii cost only what is visible.
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <vector>

#include "render/painter.h"

namespace render {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2 * std::numbers::pi;

// Largest chord deviation from the true curve, in pixels: below what the
// 8-bit coverage of an anti-aliased edge can show.
constexpr double flatness = 0.06;
constexpr int max_steps = 1 << 15;

// Angle step whose chord stays within `flatness` of a circle of radius r:
// the sagitta r * (1 - cos(step / 2)) equals flatness.
double flatten_step(double r)
{
    if (r <= 2 * flatness)
        return pi / 4;
    return std::min(pi / 4, 2 * std::acos(1 - flatness / r));
}

int steps_for(double span, double r) { return std::clamp(static_cast<int>(std::ceil(span / flatten_step(r))), 1, max_steps); }

struct box {
    double x0, y0, x1, y1;
    bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

struct interval {
    double from, to;
};

// The arcs of the circle (cx, cy, r) that lie inside `b`, as increasing angle
// intervals within [base, base + 2pi) where base is an angle outside `b`.
// Returns false when the whole circle is inside.
bool visible_arcs(double cx, double cy, double r, const box& b, std::vector<interval>& out)
{
    out.clear();
    double cuts[9];
    int n = 0;
    auto cut_vertical = [&](double x) {
        const double c = (x - cx) / r;
        if (c > -1 && c < 1) {
            const double a = std::acos(c);
            cuts[n++] = a;
            cuts[n++] = two_pi - a;
        }
    };
    auto cut_horizontal = [&](double y) {
        const double s = (y - cy) / r;
        if (s > -1 && s < 1) {
            const double a = std::asin(s);
            cuts[n++] = a < 0 ? a + two_pi : a;
            cuts[n++] = pi - a;
        }
    };
    cut_vertical(b.x0);
    cut_vertical(b.x1);
    cut_horizontal(b.y0);
    cut_horizontal(b.y1);
    if (n == 0)
        return !b.contains(cx + r, cy);
    for (int i = 1; i < n; ++i)  // insertion sort of at most 8 angles
        for (int j = i; j > 0 && cuts[j - 1] > cuts[j]; --j)
            std::swap(cuts[j - 1], cuts[j]);
    cuts[n] = cuts[0] + two_pi;
    auto inside = [&](int i) {
        const double m = 0.5 * (cuts[i] + cuts[i + 1]);
        return b.contains(cx + r * std::cos(m), cy + r * std::sin(m));
    };
    int start = -1;
    for (int i = 0; i < n && start < 0; ++i)
        if (!inside(i))
            start = i;
    if (start < 0)
        return false;
    for (int k = 1; k <= n; ++k) {
        const int i = (start + k) % n;
        if (!inside(i))
            continue;
        const double shift = i < start ? two_pi : 0;
        const double from = cuts[i] + shift, to = cuts[i + 1] + shift;
        if (!out.empty() && std::abs(out.back().to - from) < 1e-15)
            out.back().to = to;
        else
            out.push_back({from, to});
    }
    return true;
}

// fixed::from_double's rounding (to nearest, ties to even) without its
// library call, for the usual coordinates: adding and then subtracting
// 1.5 * 2^52 leaves a double below 2^51 in magnitude rounded to an integer
// in the (nearest, ties to even) rounding mode, as nearbyint does. Others
// take from_double.
fixed rounded(double v)
{
    const double t = v * fixed::one;
    if (!(t > -fixed::limit && t < fixed::limit))
        return fixed::from_double(v);
    constexpr double shifter = 6755399441055744.0;
    return fixed{static_cast<std::int32_t>((t + shifter) - shifter)};
}

void push(std::vector<point>& pts, double x, double y) { pts.push_back({rounded(x), rounded(y)}); }

// Points of the arc from `from` to `to` (either direction), ends included.
// The point is rotated by the step's (cos, sin) rather than recomputed: two
// trigonometric pairs per arc, and the drift after the at most 2^15 steps
// stays below 1e-11 of the radius.
void append_arc(std::vector<point>& pts, double cx, double cy, double r, double from, double to)
{
    const int n = steps_for(std::abs(to - from), r);
    const double step = (to - from) / n;
    const double cs = std::cos(step), sn = std::sin(step);
    double ux = std::cos(from), uy = std::sin(from);
    for (int i = 0; i <= n; ++i) {
        push(pts, cx + r * ux, cy + r * uy);
        const double nx = ux * cs - uy * sn;
        uy = ux * sn + uy * cs;
        ux = nx;
    }
}

// The canvas grown by `margin` pixels on every side.
box grown(const image_view& v, double margin) { return {-margin, -margin, v.width + margin, v.height + margin}; }

// Whether a circle of radius r fits well inside the canvas's neighbourhood,
// where flattening it whole is cheap and exact clipping is unnecessary.
bool near_canvas(const image_view& v, double cx, double cy, double r)
{
    const double slack = v.width + v.height;
    return cx - r > -slack && cy - r > -slack && cx + r < v.width + slack && cy + r < v.height + slack;
}

// Angle, around the centre of `b`, of a point; increases with the angle
// convention of the circles, so walking corners in increasing order follows
// the orientation of the disc's arcs.
double around(const box& b, double x, double y) { return std::atan2(y - 0.5 * (b.y0 + b.y1), x - 0.5 * (b.x0 + b.x1)); }

// Appends the corners of `b` passed when walking its border from angle `from`
// to angle `to` (increasing, modulo 2pi).
void append_corners(std::vector<point>& pts, const box& b, double from, double to)
{
    struct corner {
        double x, y;
    };
    const corner corners[4] = {{b.x1, b.y1}, {b.x0, b.y1}, {b.x0, b.y0}, {b.x1, b.y0}};
    double span = to - from;
    while (span < 0)
        span += two_pi;
    std::vector<std::pair<double, corner>> passed;
    for (const corner& c : corners) {
        double d = around(b, c.x, c.y) - from;
        while (d < 0)
            d += two_pi;
        if (d < span)
            passed.push_back({d, c});
    }
    std::sort(passed.begin(), passed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& p : passed)
        push(pts, p.second.x, p.second.y);
}

}  // namespace

// A stroke of radius r around segment ab: a half circle around a on the side
// away from b, then one around b, both traversed with increasing angle so
// every capsule (and so every piece of a polyline) has the same orientation.
// The half circles are the n-step arcs append_arc would give, their points
// the unit direction of ab turned by the table of k*pi/n (no trigonometry
// per stroke once a table is made).
void painter::build_capsule(point a, point b, double radius)
{
    const double ax = a.x.to_double(), ay = a.y.to_double(), bx = b.x.to_double(), by = b.y.to_double();
    const double dx = bx - ax, dy = by - ay;
    const double len = std::sqrt(dx * dx + dy * dy);
    const double ux = len > 1e-9 ? dx / len : 1.0, uy = len > 1e-9 ? dy / len : 0.0;
    const int n = steps_for(pi, radius);
    scratch_.clear();
    if (n >= static_cast<int>(max_cached_turn)) {
        const double dir = std::atan2(uy, ux);
        append_arc(scratch_, ax, ay, radius, dir + pi / 2, dir + 3 * pi / 2);
        append_arc(scratch_, bx, by, radius, dir - pi / 2, dir + pi / 2);
        return;
    }
    const double* turn = half_turn(n).data();
    const double px = -uy * radius, py = ux * radius;  // radius towards dir + pi/2
    scratch_.resize(2 * static_cast<std::size_t>(n + 1));
    point* around_a = scratch_.data();
    point* around_b = around_a + n + 1;
    for (int k = 0; k <= n; ++k) {
        const double c = turn[2 * k], s = turn[2 * k + 1];
        around_a[k] = {rounded(ax + px * c - py * s), rounded(ay + px * s + py * c)};
        // From dir - pi/2: the opposite radius.
        around_b[k] = {rounded(bx - px * c + py * s), rounded(by - px * s - py * c)};
    }
}

void painter::add_capsule(point a, point b, double radius)
{
    build_capsule(a, b, radius);
    raster_.add_contour(scratch_);
}

std::span<const point> painter::capsule_outline(point a, point b, fixed width)
{
    build_capsule(a, b, 0.5 * width.to_double());
    return scratch_;
}

// cos and sin of k*pi/n for k = 0..n, interleaved, made on first use.
const std::vector<double>& painter::half_turn(int n)
{
    if (half_turns_.size() <= static_cast<std::size_t>(n))
        half_turns_.resize(static_cast<std::size_t>(n) + 1);
    std::vector<double>& t = half_turns_[static_cast<std::size_t>(n)];
    if (t.empty()) {
        for (int k = 0; k <= n; ++k) {
            t.push_back(std::cos(k * pi / n));
            t.push_back(std::sin(k * pi / n));
        }
    }
    return t;
}

void painter::line(point a, point b, fixed width, colour c)
{
    raster_.reset(target_.width, target_.height);
    add_capsule(a, b, 0.5 * width.to_double());
    fill_path(c, fill_rule::nonzero);
}

// Capsules of all segments in one nonzero path: overlaps at the joins count
// once, and the round caps make round joins.
void painter::polyline(std::span<const point> points, fixed width, colour c, bool closed)
{
    raster_.reset(target_.width, target_.height);
    const double r = 0.5 * width.to_double();
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        add_capsule(points[i], points[i + 1], r);
    if (closed && points.size() > 2)
        add_capsule(points.back(), points.front(), r);
    fill_path(c, fill_rule::nonzero);
}

// A disc far larger than the canvas is replaced by its intersection with the
// canvas grown by a margin: visible arcs joined along that box's border.
// The intersection of two convex sets is convex and its border keeps one
// orientation, so the box's border is walked the same way round as the arcs.
void painter::fill_circle(point centre, fixed radius, colour c)
{
    const double cx = centre.x.to_double(), cy = centre.y.to_double(), r = radius.to_double();
    if (!(r > 0))
        return;
    raster_.reset(target_.width, target_.height);
    scratch_.clear();
    std::vector<interval> arcs;
    const box b = grown(target_, 2);
    if (near_canvas(target_, cx, cy, r) || !visible_arcs(cx, cy, r, b, arcs)) {
        append_arc(scratch_, cx, cy, r, 0, two_pi);
    } else if (arcs.empty()) {
        if (std::hypot(cx - b.x0, cy - b.y0) > r)
            return;  // neither contains the other: disjoint
        push(scratch_, b.x0, b.y0);
        push(scratch_, b.x1, b.y0);
        push(scratch_, b.x1, b.y1);
        push(scratch_, b.x0, b.y1);
    } else {
        for (std::size_t i = 0; i < arcs.size(); ++i) {
            append_arc(scratch_, cx, cy, r, arcs[i].from, arcs[i].to);
            const interval& next = arcs[(i + 1) % arcs.size()];
            const double ex = cx + r * std::cos(arcs[i].to), ey = cy + r * std::sin(arcs[i].to);
            const double nx = cx + r * std::cos(next.from), ny = cy + r * std::sin(next.from);
            append_corners(scratch_, b, around(b, ex, ey), around(b, nx, ny));
        }
    }
    raster_.add_contour(scratch_);
    fill_path(c, fill_rule::nonzero);
}

void painter::stroke_circle(point centre, fixed radius, fixed width, colour c) { arc(centre, radius, 0, two_pi, width, c); }

// The stroke of an arc is an annular sector with round caps: the outer arc
// forwards, a half circle around the end, the inner arc backwards, a half
// circle around the start. A whole ring is two opposite circles instead.
void painter::arc(point centre, fixed radius, double from, double to, fixed width, colour c)
{
    const double cx = centre.x.to_double(), cy = centre.y.to_double(), r = radius.to_double();
    const double h = 0.5 * width.to_double();
    if (!(r > 0) || !(h > 0) || !(to > from))
        return;
    raster_.reset(target_.width, target_.height);
    const bool whole = to - from >= two_pi;
    // Only the angles modulo 2pi matter: start in [0, 2pi).
    if (whole) {
        from = 0;
        to = two_pi;
    } else {
        const double turns = std::floor(from / two_pi) * two_pi;
        from -= turns;
        to -= turns;
    }
    std::vector<interval> pieces;
    std::vector<interval> arcs;
    if (near_canvas(target_, cx, cy, r + h) || !visible_arcs(cx, cy, r, grown(target_, h + 2), arcs)) {
        pieces.push_back({from, to});
    } else {
        // Visible arcs repeat every 2pi; keep their overlaps with [from, to].
        for (const interval& v : arcs) {
            for (double k = std::floor((from - v.to) / two_pi); v.from + k * two_pi < to; k += 1) {
                const double a = std::max(from, v.from + k * two_pi), b = std::min(to, v.to + k * two_pi);
                if (b > a)
                    pieces.push_back({a, b});
            }
        }
        if (whole)
            pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [&](const interval& p) { return p.from >= from + two_pi; }),
                         pieces.end());
    }
    const double inner = std::max(0.0, r - h);
    for (const interval& p : pieces) {
        scratch_.clear();
        if (whole && pieces.size() == 1 && p.to - p.from >= two_pi) {
            append_arc(scratch_, cx, cy, r + h, 0, two_pi);
            raster_.add_contour(scratch_);
            scratch_.clear();
            append_arc(scratch_, cx, cy, inner, two_pi, 0);
            raster_.add_contour(scratch_);
            continue;
        }
        append_arc(scratch_, cx, cy, r + h, p.from, p.to);
        append_arc(scratch_, cx + r * std::cos(p.to), cy + r * std::sin(p.to), h, p.to, p.to + pi);
        append_arc(scratch_, cx, cy, inner, p.to, p.from);
        append_arc(scratch_, cx + r * std::cos(p.from), cy + r * std::sin(p.from), h, p.from + pi, p.from + two_pi);
        raster_.add_contour(scratch_);
    }
    fill_path(c, fill_rule::nonzero);
}

}  // namespace render
