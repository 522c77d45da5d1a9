// Per-vertex projection of dS objects onto the ship's present slice.
#include "ds/view.h"

#include <cmath>

#include "math/ds.h"

namespace ds {

std::optional<flat> stereographic(const math::vec4& x)
{
    double d = 1 + x[2];
    if (!(d > 1e-9)) return std::nullopt;
    return flat{x[0] / d, x[1] / d};
}

bool project_shape(const math::mat4& a, std::span<const flat> shape, double scale, std::vector<flat>& out)
{
    out.clear();
    auto centre = math::ds_slice_crossing(a);
    if (!centre) return false;
    math::mat4 at = a * math::ds_time(centre->t);
    for (const flat& v : shape) {
        math::mat4 vertex = at * math::rotation(0, 2, v.x * scale) * math::rotation(1, 2, v.y * scale);
        auto c = math::ds_slice_crossing(vertex);
        if (!c) return false;
        auto f = stereographic(c->event);
        if (!f || !std::isfinite(f->x) || !std::isfinite(f->y)) return false;
        out.push_back(*f);
    }
    double area = 0;
    for (std::size_t i = 0, n = out.size(); i < n; ++i) {
        const flat &p = out[i], &q = out[(i + 1) % n];
        area += p.x * q.y - q.x * p.y;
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
