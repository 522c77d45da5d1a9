// The ship's hull, the rocks' and the turrets' outlines, and their convex pieces.
#include "ads/shapes.h"

#include <array>
#include <cmath>
#include <numbers>

#include "ads/world.h"

namespace ads {
namespace {

// The reference's ship outline in Klein coordinates of S at creature scale 1, x forward: nose,
// the cockpit's shoulders, the canards, the wings swept back to their tips, the tail;
// symmetric in y. Points 2, 5, 7, 10 and their mirrors 19, 16, 14, 11 are reflex.
constexpr std::array<std::array<double, 2>, 20> hull_klein = {{
    {0.0699706, 0},          {0.0509304, 0.019032},   {0.0056909, 0.023788},   {0.0318813, 0.0309258},
    {0.0330715, 0.0368693},  {0.00331668, 0.0380512}, {-0.0630665, 0.0699568}, {-0.0619577, 0.041535},
    {-0.0678691, 0.0415233}, {-0.0678946, 0.0261072}, {-0.0572505, 0.0237463}, {-0.0572505, -0.0237463},
    {-0.0678946, -0.0261072}, {-0.0678691, -0.0415233}, {-0.0619577, -0.041535}, {-0.0630665, -0.0699568},
    {0.00331668, -0.0380512}, {0.0330715, -0.0368693}, {0.0318813, -0.0309258}, {0.0056909, -0.023788},
}};

// The convex pieces, by index into hull_klein, counter-clockwise: the nose, the two canards,
// the fuselage, the two wings, the two tail blocks. Their diagonals are 2-19, 2-5, 5-10, 7-10
// and the mirrors.
const std::vector<std::vector<int>> hull_pieces = {
    {19, 0, 1, 2}, {2, 3, 4, 5}, {16, 17, 18, 19}, {2, 5, 10, 11, 16, 19},
    {5, 6, 7, 10}, {11, 14, 15, 16}, {7, 8, 9, 10}, {11, 12, 13, 14},
};

math::vec4 at_distance(double r, double angle)
{
    return {{std::sinh(r) * std::cos(angle), std::sinh(r) * std::sin(angle), 0, std::cosh(r)}};
}

// n points at the radius and `inner` of it in turn, from angle 0, and the fan about the centre.
outline star(int n, double radius, double inner)
{
    outline o;
    for (int k = 0; k < n; ++k)
        o.points.push_back(at_distance(radius * (k % 2 ? inner : 1.0), 2 * std::numbers::pi * k / n));
    for (int k = 0; k < n; ++k) o.pieces.push_back({math::ads_origin, o.points[k], o.points[(k + 1) % n]});
    return o;
}

}  // namespace

outline ship_outline(double scale)
{
    outline o;
    for (auto [x0, y0] : hull_klein) {
        double x = scale * x0, y = scale * y0;
        double n = std::sqrt(1 - x * x - y * y);
        o.points.push_back({{x / n, y / n, 0, 1 / n}});
    }
    for (const std::vector<int>& piece : hull_pieces) {
        std::vector<math::vec4> p;
        for (int i : piece) p.push_back(o.points[i]);
        o.pieces.push_back(p);
    }
    return o;
}

std::vector<math::vec4> ship_hull(double scale, double heading)
{
    math::mat4 turn = spin_to(heading);
    std::vector<math::vec4> out;
    for (const math::vec4& y : ship_outline(scale).points) out.push_back(turn * y);
    return out;
}

outline rock_outline(double radius) { return star(12, radius, 0.85); }
outline turret_outline(double radius) { return star(18, radius, 0.9); }
outline pickup_outline(double radius) { return star(12, radius, 1.0); }

}  // namespace ads
