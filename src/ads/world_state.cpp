// The tile and object state the views read: gate clocks, walls in tile time, expiry.
#include <cmath>

#include "ads/world.h"

namespace ads {

bool gate_clock::closed_at(double tile_time) const
{
    double u = std::fmod(tile_time - phase, period);
    if (u < 0) u += period;
    return u < closed_for;
}

double gate_clock::next_closed(double t) const
{
    if (closed_at(t)) return t;
    double cycles = std::ceil((t - phase) / period);
    double start = phase + cycles * period;
    return start < t ? start + period : start;  // guards rounding of the division
}

double gate_clock::next_open(double t) const
{
    double cycles = std::floor((t - phase) / period);
    double open = phase + cycles * period + closed_for;
    return open <= t ? open + period : open;
}

bool wall_present(const tile_state& s, double tile_time)
{
    switch (s.kind) {
    case wall::none: return false;
    case wall::solid:
    case wall::great_wall: return true;
    case wall::destructible: return tile_time < s.destroyed_at;
    case wall::gate: return s.gate.closed_at(tile_time);
    }
    return false;
}

bool stops_missiles(wall k) { return k == wall::solid || k == wall::destructible || k == wall::great_wall; }

int treasure_slot(land l)
{
    switch (l) {
    case land::asteroid_field: return 0;
    case land::gate_zone: return 1;
    case land::war_zone: return 2;
    case land::space_roads: return -1;
    }
    return -1;
}

content treasure_of(int slot)
{
    static constexpr content by_slot[] = {content::platinum, content::plasteel, content::uranium};
    return slot >= 0 && slot < 3 ? by_slot[slot] : content::none;
}

content current_content(const object& o, const double treasure[3])
{
    if (o.slot >= 0 && o.slot < 3 && treasure[o.slot] > o.expires_above) return content::none;
    return o.holds;
}

const tile_state& tile_at(const world& w, tiling::tile_id t)
{
    static const tile_state unknown;
    auto found = w.tile_info.find(t);
    return found == w.tile_info.end() ? unknown : found->second;
}

double tile_time(const math::shift_matrix& tile_frame, const math::shift_point& event)
{
    return math::apply(math::inverse(tile_frame), event).h.value();
}

bool wall_stands(const world& w, tiling::tile_id t, double when)
{
    const tile_state& s = tile_at(w, t);
    return s.generated && wall_present(s, when);
}

const math::shift_matrix* near_frame(const world& w, tiling::tile_id t)
{
    auto found = w.near_index.find(t);
    return found == w.near_index.end() ? nullptr : &w.near[found->second].frame;
}

}  // namespace ads
