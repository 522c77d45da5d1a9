// Per-vertex projection of dS objects onto the observer's slice or light cones.
#include "ds/view.h"

#include <cmath>

namespace ds {

const char* slice_name(slice s)
{
    switch (s) {
    case slice::present: return "present";
    case slice::past: return "past light cone";
    case slice::future: return "future light cone";
    }
    return "?";
}

std::optional<flat> stereographic(const math::vec4& x)
{
    double d = 1 + x[2];
    if (!(d > 1e-9)) return std::nullopt;
    return flat{x[0] / d, x[1] / d};
}

worldline worldline_of(const math::mat4& a) { return {a.column(2), a.column(3)}; }

namespace {

// x3(t) = p3 cosh t + q3 sinh t = 0: tanh t = -p3 / q3. With c = cosh t = 1 / sqrt(1 - tanh^2)
// and sinh t = c tanh t the event costs a square root, no exponential.
struct present_point {
    double cosh_t, sinh_t;
    math::vec4 event;
};
std::optional<present_point> present_crossing(const worldline& w)
{
    double h = -w.p[3] / w.q[3];
    if (!(std::fabs(h) < 1)) return std::nullopt;
    double c = 1 / std::sqrt(1 - h * h), s = c * h;
    return present_point{c, s, {{c * w.p[0] + s * w.q[0], c * w.p[1] + s * w.q[1], c * w.p[2] + s * w.q[2], 0}}};
}

std::optional<math::ds_crossing> meet_present(const worldline& w)
{
    auto m = present_crossing(w);
    if (!m) return std::nullopt;
    return math::ds_crossing{std::atanh(m->sinh_t / m->cosh_t), m->event};
}

std::optional<math::ds_crossing> meet_cone(const worldline& w, math::ds_cone which)
{
    math::mat4 a = math::mat4::identity();
    for (int i = 0; i < 4; ++i) a[i][2] = w.p[i], a[i][3] = w.q[i];
    auto c = math::ds_cone_crossing(a, which);
    if (!c) return std::nullopt;
    math::vec4& x = c->event;
    double n = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    x = {{x[0] / n, x[1] / n, x[2] / n, 0}};
    return c;
}

}  // namespace

std::optional<math::ds_crossing> meet(const worldline& w, slice s)
{
    switch (s) {
    case slice::present: return meet_present(w);
    case slice::past: return meet_cone(w, math::ds_cone::past);
    case slice::future: return meet_cone(w, math::ds_cone::future);
    }
    return std::nullopt;
}

shape make_shape(std::span<const flat> outline, double scale)
{
    shape s;
    s.outline.assign(outline.begin(), outline.end());
    for (const flat& v : outline) {
        s.points.push_back((math::rotation(0, 2, v.x * scale) * math::rotation(1, 2, v.y * scale)).column(2));
        s.radius = std::fmax(s.radius, scale * std::hypot(v.x, v.y));
    }
    return s;
}

bool project_shape(const math::mat4& a, const shape& s, slice which, std::vector<flat>& out, int step)
{
    out.clear();
    double ch = 0, sh = 0;
    if (which == slice::present) {
        auto centre = present_crossing(worldline_of(a));
        if (!centre) return false;
        ch = centre->cosh_t, sh = centre->sinh_t;
    } else {
        auto centre = meet(worldline_of(a), which);
        if (!centre) return false;
        ch = std::cosh(centre->t), sh = std::sinh(centre->t);
    }
    // The object's frame at its centre's crossing, A L^s: only its columns 0..2 (which carry
    // the vertex points) and 3 (the common time direction) are needed.
    math::mat4 at = a;
    for (int i = 0; i < 4; ++i) {
        at[i][2] = ch * a[i][2] + sh * a[i][3];
        at[i][3] = sh * a[i][2] + ch * a[i][3];
    }
    math::vec4 q = at.column(3);
    for (std::size_t k = 0; k < s.points.size(); k += static_cast<std::size_t>(step)) {
        worldline vertex{at * s.points[k], q};
        std::optional<math::vec4> x;
        if (which == slice::present) {
            if (auto c = present_crossing(vertex)) x = c->event;
        } else if (auto c = meet(vertex, which)) {
            x = c->event;
        }
        if (!x) return false;
        auto f = stereographic(*x);
        if (!f || !std::isfinite(f->x) || !std::isfinite(f->y)) return false;
        out.push_back(*f);
    }
    double area = 0;
    for (std::size_t i = 0, n = out.size(); i < n; ++i) {
        const flat &p = out[i], &r = out[(i + 1) % n];
        area += p.x * r.y - r.x * p.y;
    }
    return area > 0;
}

std::vector<flat> disc_shape(double r, int n)
{
    std::vector<flat> v;
    for (int i = 0; i < n; ++i) {
        double a = 6.283185307179586 * i / n;
        v.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return v;
}

std::vector<flat> star_shape(double outer, double inner, int points)
{
    std::vector<flat> v;
    for (int i = 0; i < 2 * points; ++i) {
        double a = 3.141592653589793 * i / points, r = i % 2 == 0 ? outer : inner;
        v.push_back({r * std::cos(a), r * std::sin(a)});
    }
    return v;
}

}  // namespace ds
