// Lands and rocks per tile, from the map key and the tile's address.
#include "ads/generate.h"

#include <cmath>
#include <numbers>
#include <string>

#include "shell/state_hash.h"

namespace ads {
namespace {

constexpr double tau = 2 * std::numbers::pi;
constexpr std::uint64_t tile_stream = 7;
constexpr int region_rings = 3;

shell::rng generator_for(const world& w, const std::string& address, std::uint64_t purpose)
{
    shell::state_hash h;
    h.add(w.map_key);
    h.add(purpose);
    h.add(std::string_view(address));
    return shell::rng(h.value(), tile_stream);
}

// The addresses "o.a.b..." of the region roots on the way to a tile, outermost last.
std::vector<std::string> region_roots(const std::string& address)
{
    std::vector<std::string> roots;
    int parts = 0;
    for (std::size_t i = 0; i <= address.size(); ++i) {
        if (i < address.size() && address[i] != '.') continue;
        if (parts > 0 && parts % region_rings == 0) roots.push_back(address.substr(0, i));
        ++parts;
    }
    return roots;
}

// {7,3} circumradius in H^2: cosh R = cot(pi/7) cot(pi/3).
double circumradius()
{
    return std::acosh(1 / std::tan(std::numbers::pi / 7) / std::tan(std::numbers::pi / 3));
}

// A point of S uniform by area in the tile centred at O: uniform in the H^2 disk of the
// circumradius (area grows as cosh r - 1), kept only inside the heptagon.
math::vec4 point_in_tile(shell::rng& g)
{
    double big = std::cosh(circumradius()) - 1;
    for (;;) {
        double r = std::acosh(1 + g.uniform01() * big) / 2;  // slice distance: half the H^2 one
        double a = g.uniform(0, tau);
        math::vec4 y{{std::sinh(r) * std::cos(a), std::sinh(r) * std::sin(a), 0, std::cosh(r)}};
        if (tiling::exit_edge(y) < 0) return y;
    }
}

}  // namespace

land land_of(const world& w, tiling::tile_id t)
{
    if (tile_at(w, t).generated) return tile_at(w, t).where;
    land current = land::space_roads;
    for (const std::string& root : region_roots(w.tiles.address(t))) {
        shell::rng g = generator_for(w, root, 1);
        int pick = static_cast<int>(g.below(3));
        int other = pick >= static_cast<int>(current) ? pick + 1 : pick;
        current = static_cast<land>(other);
    }
    return current;
}

void generate_tile(world& w, tiling::tile_id t)
{
    std::size_t need = static_cast<std::size_t>(t) + 1;
    if (w.tile_info.size() < need) w.tile_info.resize(need);
    if (w.tile_info[t].generated) return;
    w.tile_info[t].where = land_of(w, t);
    w.tile_info[t].generated = true;
    if (w.tile_info[t].where != land::asteroid_field) return;
    shell::rng g = generator_for(w, w.tiles.address(t), 2);
    std::int64_t count = g.poisson(w.r.rock_density);
    for (std::int64_t i = 0; i < count; ++i) {
        math::vec4 y = point_in_tile(g);
        double phase = g.uniform(0, tau), orientation = g.uniform(0, tau);
        double rapidity = g.uniform(0, 1) * w.r.rock_rapidity;
        object rock;
        rock.what = kind::rock;
        rock.holds = static_cast<content>(g.below(6));
        rock.where.tile = t;
        rock.where.at = math::lift(math::left_translation(y)) * math::time_shift(phase) *
                        math::lift(tiling::turn(orientation)) * math::lift(math::boost(0, 2, rapidity));
        add_object(w, rock);
    }
}

}  // namespace ads
