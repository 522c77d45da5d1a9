// The AdS game as the shell runs it: the simulation (shell::game) and its view (shell::drawable).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ads/camera.h"
#include "ads/view.h"
#include "ads/world.h"
#include "shell/drawable.h"
#include "shell/game.h"
#include "spacetime/views.h"

namespace ads {

class game final : public shell::game, public shell::drawable, public shell::watchable {
public:
    std::string_view id() const override { return "ads"; }
    void reset(const shell::settings& s, std::uint64_t seed) override;
    void step(const input::tick_command& command) override;
    std::uint64_t state_hash() const override;
    void trace(shell::trace_record& r) const override;
    bool over() const override { return world_.game_over; }
    void draw(render::painter& p) const override;
    void camera_tick(const input::tick_command& command) override;
    void camera_end() override { camera_.stop(); }
    void watch(std::int64_t subject) override { watching_ = static_cast<std::int32_t>(subject); }
    std::unique_ptr<shell::game> clone() const override { return std::make_unique<game>(*this); }

    // Watching a replay from elsewhere (watch.cpp): the rocks, missiles and turrets that can be
    // ridden now, a free camera of the game's own kind, and the frame as each of them sees it.
    std::size_t object_count() const override { return watch_list().size(); }
    std::vector<std::size_t> object_ids() const override;
    std::string observer_name(const shell::observer& o) const override;
    std::unique_ptr<shell::camera> make_camera(const shell::observer& from) const override;
    void draw_from(render::painter& p, const shell::observer& o, const shell::camera* c) const override;
    // The world's object indices of the objects one can ride now, in index order.
    std::vector<std::int32_t> watch_list() const;
    // The index of the object with id `id` if one can ride it now.
    std::optional<std::int32_t> ridden(std::size_t id) const;
    // The vectors' contents, hash-table entries at about 64 bytes each, the tiles.
    std::size_t footprint() const override
    {
        const ads::world& w = world_;
        return sizeof(*this) + w.objects.capacity() * sizeof(object) + w.events.capacity() * sizeof(event) +
               w.land_memo.capacity() + (w.tile_info.size() + w.at_tile.size() + w.near_index.size() + w.parked.size()) * 64 +
               w.objects.size() * 4 + w.near.capacity() * sizeof(tiling::placed_tile) +
               w.bodies_near.capacity() * sizeof(world::near_body) +
               w.walls_near.capacity() * sizeof(world::near_wall) + w.flying.capacity() * 4 +
               w.history.capacity() * sizeof(ship_record) + w.particles.capacity() * sizeof(particle) +
               w.tiles.size() * tiling::tessellation::bytes_per_tile();
    }

    const ads::world& state() const { return world_; }
    ads::world& state() { return world_; }
    view_options& view() { return view_; }
    const view_options& view() const { return view_; }
    const ads::camera& free_camera() const { return camera_; }
    spacetime::added_views& added() { return added_; }

private:
    void view_keys(const input::tick_command& command);
    void draw_seen_by(render::painter& p, const observer& eye, const std::string& status,
                      const std::string& seer, bool camera) const;

    ads::world world_;
    view_options view_;
    spacetime::added_views added_{2};  // the spacetime and dual spacetime views, after the slice
    std::uint32_t last_buttons_ = 0;  // for the view keys, which are not part of the simulation
    // View-side state, outside the simulation and its hash: the paused camera, the object
    // watched from (-1: the ship).
    ads::camera camera_;
    camera_rules camera_rules_;
    std::int32_t watching_ = -1;
};

std::unique_ptr<shell::game> make_game();

}  // namespace ads
