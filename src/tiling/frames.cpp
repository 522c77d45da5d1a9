// Edge transforms of the {7,3} tiles lifted to the AdS cover (see frames.h for the geometry).
#include "tiling/frames.h"

#include <array>
#include <cmath>
#include <unordered_set>

namespace tiling {

namespace {

constexpr double pi = 3.141592653589793116;

// All 49 lifted edge transforms, made once. turn(pi - theta_j) = turn_steps(7 - 2 j).
std::array<math::shift_matrix, sides * sides> make_edge_table()
{
    std::array<math::shift_matrix, sides * sides> table;
    math::mat4 out = slide(centre_distance() / 2);
    for (int i = 0; i < sides; ++i)
        for (int j = 0; j < sides; ++j) {
            math::mat4 t = turn_steps(2 * i) * out * turn_steps(7 - 2 * j);
            // T O = turn(theta_i) slide O lies in S, so this is canonical with shift 0.
            table[i * sides + j] = math::canonical(t);
        }
    return table;
}

}  // namespace

double centre_distance()
{
    static const double d = 2 * std::acosh(std::cos(pi / 3) / std::sin(pi / 7));
    return d;
}

namespace {

math::mat4 turn_cs(double c, double s)
{
    // y1 <- y1 cos phi - y2 sin phi, y2 <- y2 cos phi + y1 sin phi.
    math::mat4 r = math::mat4::identity();
    r[0][0] = c;
    r[0][1] = -s;
    r[1][0] = s;
    r[1][1] = c;
    return r;
}

}  // namespace

math::mat4 turn(double phi) { return turn_cs(std::cos(phi), std::sin(phi)); }

math::mat4 turn_steps(int m)
{
    int k = ((m % 14) + 14) % 14;
    double c, s;
    if (k == 0) {
        c = 1, s = 0;
    } else if (k == 7) {
        c = -1, s = 0;
    } else {
        c = std::cos(k * pi / 7), s = std::sin(k * pi / 7);
    }
    return turn_cs(c, s);
}

math::mat4 slide(double s) { return math::boost(0, 3, s) * math::boost(1, 2, -s); }

const math::shift_matrix& edge_transform(int i, int j)
{
    static const auto table = make_edge_table();
    return table[i * sides + j];
}

math::shift level_shift(std::int32_t n)
{
    // n = 14 q + r with 0 <= r < 14: q half turns exactly, plus r pi / 14.
    std::int32_t q = n >= 0 ? n / 14 : -((-n + 13) / 14);
    std::int32_t r = n - 14 * q;
    return math::shift{q, 0} + math::shift::of(r * (pi / 14));
}

math::shift_matrix crossing(tessellation& tiles, tile_id t, int e)
{
    math::shift_matrix a = edge_transform(e, tiles.back_edge(t, e));
    a.h = a.h + level_shift(tiles.level(t, e));
    return a;
}

math::shift_matrix crossing_back(tessellation& tiles, tile_id t, int e)
{
    // The inverse of E(e, j) M^l is M^-l E(j, e): M^l commutes with the tile symmetries, and
    // E(j, e) E(e, j) = turn(theta_j) slide turn(pi) slide turn(-theta_j) = Id in the cover.
    math::shift_matrix a = edge_transform(tiles.back_edge(t, e), e);
    a.h = a.h - level_shift(tiles.level(t, e));
    return a;
}

math::shift_matrix frame_from_origin(tessellation& tiles, tile_id t)
{
    // Up the tree to the origin, then compose the crossings downwards.
    std::vector<tile_id> path;
    for (; t != origin_tile; t = tiles.neighbour(t, 0)) path.push_back(t);
    math::shift_matrix f = math::time_shift(0);
    for (auto it = path.rbegin(); it != path.rend(); ++it) f = f * crossing_back(tiles, *it, 0);
    return f;
}

tiles_nearby::tiles_nearby(tessellation& tiles, tile_id centre, int radius) : tiles_(tiles)
{
    nodes_.push_back({centre, 0, -1, 0, true, math::time_shift(0)});
    std::unordered_set<tile_id> seen{centre};
    for (std::size_t next = 0; next < nodes_.size(); ++next) {
        if (nodes_[next].steps == radius) continue;
        for (int e = 0; e < sides; ++e) {
            tile_id u = tiles.neighbour(nodes_[next].tile, e);
            if (!seen.insert(u).second) continue;
            nodes_.push_back({u, nodes_[next].steps + 1, static_cast<std::int32_t>(next), e, false, {}});
        }
    }
}

const math::shift_matrix& tiles_nearby::frame(std::size_t i)
{
    node& n = nodes_[i];
    if (!n.framed) {
        const math::shift_matrix& above = frame(static_cast<std::size_t>(n.parent));
        n.frame = above * crossing(tiles_, nodes_[static_cast<std::size_t>(n.parent)].tile, n.edge);
        n.framed = true;
    }
    return n.frame;
}

std::vector<placed_tile> tiles_around(tessellation& tiles, tile_id centre, int radius)
{
    tiles_nearby near(tiles, centre, radius);
    std::vector<placed_tile> out;
    out.reserve(near.size());
    for (std::size_t i = 0; i < near.size(); ++i) out.push_back({near.tile(i), near.steps(i), near.frame(i)});
    return out;
}

}  // namespace tiling
