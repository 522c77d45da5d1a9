// The {4,3,5} honeycomb (see honeycomb.h).
#include "spacetime/honeycomb.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <tuple>

namespace spacetime {

namespace {

constexpr double cell_radius = 2.6;  // centres of the listed cells, from e3

using key = std::tuple<std::int64_t, std::int64_t, std::int64_t>;

key key_of(const math::vec4& x)
{
    auto q = [&](int i) { return static_cast<std::int64_t>(std::llround(x[i] / x[3] * 1e5)); };
    return {q(0), q(1), q(2)};
}

math::vec4 klein_point(double a, double b, double c)
{
    double n = 1 / std::sqrt(1 - a * a - b * b - c * c);
    return {{a * n, b * n, c * n, n}};
}

}  // namespace

math::mat4 honeycomb::reflection(int axis, int side) const
{
    // R x = x - 2 g(x, n) / g(n, n) n with n = e_axis + side b e3, so g(x, n) = x_axis - side b x3.
    math::vec4 n{};
    n[axis] = 1;
    n[3] = side * b;
    math::vec4 gn = n;
    gn[3] = -n[3];
    double nn = 1 - b * b;
    math::mat4 r = math::mat4::identity();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] -= 2 * n[i] * gn[j] / nn;
    return r;
}

const honeycomb& honeycomb::around_origin()
{
    static const honeycomb h = [] {
        honeycomb out;
        double c = std::cos(2 * std::numbers::pi / 5);
        out.b = std::sqrt(c / (1 + c));
        std::vector<std::array<math::vec4, 2>> cube;
        double b = out.b;
        for (int axis = 0; axis < 3; ++axis)
            for (int s1 : {-1, 1})
                for (int s2 : {-1, 1}) {
                    double p[3], q[3];
                    int o1 = (axis + 1) % 3, o2 = (axis + 2) % 3;
                    p[axis] = -b, q[axis] = b, p[o1] = q[o1] = s1 * b, p[o2] = q[o2] = s2 * b;
                    cube.push_back({klein_point(p[0], p[1], p[2]), klein_point(q[0], q[1], q[2])});
                }
        std::map<key, int> cells, edges;
        std::vector<math::mat4> todo{math::mat4::identity()};
        cells[key_of(math::vec4{{0, 0, 0, 1}})] = 0;
        for (std::size_t next = 0; next < todo.size(); ++next) {
            math::mat4 g = todo[next];
            for (const auto& e : cube) {
                math::vec4 a = g * e[0], z = g * e[1];
                if (edges.emplace(key_of(a + z), 0).second) out.edges.push_back({a, z});
            }
            for (int axis = 0; axis < 3; ++axis)
                for (int side : {-1, 1}) {
                    math::mat4 n = g * out.reflection(axis, side);
                    math::vec4 centre = n.column(3);
                    if (centre[3] > std::cosh(cell_radius)) continue;
                    if (cells.emplace(key_of(centre), 0).second) todo.push_back(n);
                }
        }
        return out;
    }();
    return h;
}

void honeycomb::reduce(math::mat4& view) const
{
    math::vec4 p = math::isometry_inverse(math::ds_signature, view).column(3);
    for (int step = 0; step < 200; ++step) {
        int axis = -1;
        double worst = b * p[3];
        for (int i = 0; i < 3; ++i)
            if (std::fabs(p[i]) > worst) worst = std::fabs(p[i]), axis = i;
        if (axis < 0) return;
        math::mat4 r = reflection(axis, p[axis] > 0 ? 1 : -1);
        view = view * r;
        p = r * p;
    }
}

}  // namespace spacetime
