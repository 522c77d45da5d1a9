// The double-precision reference the rasterizer's tests compare coverage
// with: the exact area of a polygon inside one pixel.
#pragma once

#include <cstddef>
#include <vector>

namespace area_reference {

struct dpoint {
    double x, y;
};

// Area of polygon `poly` inside the unit pixel (px, py), by clipping it
// against the pixel's four half-planes (Sutherland-Hodgman) in double.
inline double pixel_area(const std::vector<dpoint>& poly, int px, int py)
{
    std::vector<dpoint> cur = poly, next;
    auto clip = [&](auto inside, auto cross) {
        next.clear();
        for (std::size_t i = 0; i < cur.size(); ++i) {
            const dpoint a = cur[i], b = cur[(i + 1) % cur.size()];
            const bool ia = inside(a), ib = inside(b);
            if (ia)
                next.push_back(a);
            if (ia != ib)
                next.push_back(cross(a, b));
        }
        cur.swap(next);
    };
    auto at_x = [](double x) {
        return [x](dpoint a, dpoint b) { return dpoint{x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}; };
    };
    auto at_y = [](double y) {
        return [y](dpoint a, dpoint b) { return dpoint{a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}; };
    };
    clip([&](dpoint p) { return p.x >= px; }, at_x(px));
    clip([&](dpoint p) { return p.x <= px + 1; }, at_x(px + 1));
    clip([&](dpoint p) { return p.y >= py; }, at_y(py));
    clip([&](dpoint p) { return p.y <= py + 1; }, at_y(py + 1));
    double a = 0;
    for (std::size_t i = 0; i < cur.size(); ++i) {
        const dpoint p = cur[i], q = cur[(i + 1) % cur.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5 * a;
}

}  // namespace area_reference
