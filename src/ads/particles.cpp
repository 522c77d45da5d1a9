// Debris and exhaust: cosmetic particles drawn from the cosmetic stream only, so they can never
// change what happens in the game (they are not hashed, and nothing in a tick reads them).
#include <cmath>
#include <numbers>

#include "ads/world_parts.h"

namespace ads {
namespace {

constexpr double tau = 2 * std::numbers::pi;
constexpr double prune_after = 4;  // ship proper time; longer than any particle is seen
constexpr std::uint32_t exhaust_colour = 0xFFC040;

// The reference's particle: from spin(U tau spread) boost((0.5 + 0.5 U) rapidity), life U life.
void emit(world& w, tiling::tile_id tile, const math::shift_matrix& from, std::uint32_t colour, double spread,
          double rapidity, double life)
{
    shell::rng& g = w.random.cosmetic;
    double angle = (g.uniform01() - 0.5) * tau * spread;
    double speed = (0.5 + 0.5 * g.uniform01()) * rapidity;
    particle p;
    p.where = {tile, from * math::lift(spin_to(angle) * math::boost(0, 2, speed))};
    p.life_end = g.uniform01() * life;
    p.born_pt = w.ship_pt;
    p.colour = colour;
    w.particles.push_back(p);
}

}  // namespace

void emit_debris(world& w, tiling::tile_id tile, const math::shift_matrix& from, std::uint32_t colour, double mean)
{
    std::int64_t n = w.random.cosmetic.poisson(mean);
    for (std::int64_t i = 0; i < n; ++i) emit(w, tile, from, colour, 1, w.r.crash_rapidity, w.r.crash_life);
}

// Backwards from the ship, in a narrow cone (spread 0.02 of a turn), Poisson(count dv).
void emit_exhaust(world& w, double dv)
{
    std::int64_t n = w.random.cosmetic.poisson(w.r.fuel_count * dv);
    math::shift_matrix back = w.ship.at * math::lift(spin_to(w.heading + std::numbers::pi));
    for (std::int64_t i = 0; i < n; ++i)
        emit(w, w.ship.tile, back, exhaust_colour, 0.02, w.r.fuel_rapidity, w.r.fuel_life);
}

void prune_particles(world& w)
{
    std::size_t kept = 0;
    for (const particle& p : w.particles)
        if (w.ship_pt - p.born_pt < prune_after) w.particles[kept++] = p;
    w.particles.resize(kept);
}

}  // namespace ads
