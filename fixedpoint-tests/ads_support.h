// Shared helpers of the AdS game tests: settings, hand-placed rocks, common frames.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <utility>

#include "ads/collide.h"
#include "ads/world.h"
#include "shell/game_settings.h"
#include "shell/settings.h"

namespace ads_test {

inline shell::settings game_settings(std::initializer_list<std::pair<const char*, const char*>> changes = {})
{
    shell::settings s;
    shell::define_game_settings(s);
    for (auto [key, value] : changes) {
        std::string error = s.set(key, value);
        EXPECT_EQ(error, "") << key;
    }
    return s;
}

// Starts a game; `open` leaves out walls and gates, for tests of the physics in open space.
inline void start(ads::world& w, std::initializer_list<std::pair<const char*, const char*>> changes = {},
                  std::uint64_t seed = 1, bool open = true)
{
    ads::rules r = ads::rules::from(game_settings(changes));
    r.terrain = !open;
    ads::reset(w, r, seed);
}

inline math::vec4 slice_point(double r, double angle)
{
    return {{std::sinh(r) * std::cos(angle), std::sinh(r) * std::sin(angle), 0, std::cosh(r)}};
}

// Puts a rock into the origin tile with the given frame; returns its index.
inline std::int32_t place_rock(ads::world& w, const math::shift_matrix& at)
{
    ads::object rock;
    rock.where = {tiling::origin_tile, at};
    std::int32_t i = ads::add_object(w, rock);
    ads::refresh_near(w);
    return i;
}

// An anchored frame as a matrix of R^4 relative to the origin tile (for flights near it).
inline math::mat4 in_origin_frame(ads::world& w, const tiling::anchored& a)
{
    return math::wrapped(tiling::frame_from_origin(w.tiles, a.tile) * a.at);
}

inline input::tick_command command(std::initializer_list<input::action> held, double sx = 0, double sy = 0)
{
    input::tick_command c;
    for (input::action a : held) c.buttons |= input::bit(a);
    c.stick_x = static_cast<std::int16_t>(sx * 32767);
    c.stick_y = static_cast<std::int16_t>(sy * 32767);
    return c;
}

// Makes the first tile at least `steps` from the origin on the path F M^s O (F relative to
// `start`, s in [0, pi]) a filled solid wall tile; returns it and where the path enters it (the
// tile is -1 when the path never gets that far).
struct wall_on_path {
    tiling::tile_id tile = -1;
    double enter = 0;
};
inline wall_on_path solid_wall_on_path(ads::world& w, tiling::tile_id start, const math::shift_matrix& f, int steps)
{
    wall_on_path found;
    ads::walk_path(w.tiles, start, f, 0, 3.141592653589793, [&](const ads::path_tile& p) {
        if (w.tiles.distance(p.tile) < steps) return false;
        found = {p.tile, p.enter};
        return true;
    });
    if (found.tile < 0) return found;
    ads::tile_state solid;
    solid.generated = true;
    solid.kind = ads::wall::solid;
    w.tile_info[found.tile] = solid;
    return found;
}

// The game's only event is `missile` stopped by the solid `wall` where its path enters it
// (to 1e-9), its life ending there; `label` names the case in failures.
inline void expect_wall_hit(const ads::world& w, std::int32_t missile, tiling::tile_id wall, double enter, const std::string& label)
{
    ASSERT_EQ(w.events.size(), 1u) << label;
    const ads::event& e = w.events[0];
    EXPECT_EQ(e.what, ads::event::type::wall_hit) << label;
    EXPECT_EQ(e.a, missile) << label;
    EXPECT_EQ(e.b, wall) << label;
    EXPECT_NEAR(e.time_a, enter, 1e-9) << label;
    EXPECT_EQ(w.objects[missile].life_end, e.time_a) << label;
}

}  // namespace ads_test
