// The de Sitter game as the shell runs it: settings in, tick commands in, state hash, trace
// and the drawn frame out, and a camera that can leave the ship.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ds/draw.h"
#include "ds/texture.h"
#include "ds/world.h"
#include "shell/drawable.h"
#include "shell/game.h"
#include "spacetime/views.h"

namespace ds {

params params_from(const shell::settings& s);
view_options view_from(const shell::settings& s);

class game final : public shell::game, public shell::drawable, public shell::movable_view, public shell::watchable {
public:
    std::string_view id() const override { return "ds"; }
    void reset(const shell::settings& s, std::uint64_t seed) override;
    void step(const input::tick_command& command) override;
    std::uint64_t state_hash() const override;
    void trace(shell::trace_record& r) const override;
    bool over() const override { return ds::over(world_); }
    void draw(render::painter& p) const override;
    std::unique_ptr<shell::game> clone() const override { return std::make_unique<game>(*this); }
    std::size_t footprint() const override { return sizeof(*this) + world_.objects.capacity() * sizeof(object); }

    void move_camera(const shell::camera_move& m) override;
    void follow_player() override { camera_detached_ = false; }
    bool follows_player() const override { return !camera_detached_; }
    void next_view() override;

    // Watching a replay from elsewhere (watch.cpp): the main star, then the bullets and
    // missiles that cross the ship's present slice; a free camera; the frame each one sees.
    std::size_t object_count() const override { return 1 + watch_list().size(); }
    std::vector<std::size_t> object_ids() const override;
    std::string observer_name(const shell::observer& o) const override;
    std::unique_ptr<shell::camera> make_camera(const shell::observer& from) const override;
    void draw_from(render::painter& p, const shell::observer& o, const shell::camera* c) const override;
    // The world's object indices of the bullets and missiles one can ride now (observer ids
    // are the objects' ids; 0 is the star).
    std::vector<std::size_t> watch_list() const;
    // Observer `o`'s frame at its present event (where its worldline meets the ship's present
    // slice), if it still exists.
    std::optional<math::ds_frame> frame_of(const shell::observer& o) const;

    const world& state() const { return world_; }
    world& state() { return world_; }
    const ds::params& parameters() const { return params_; }
    view_options& view() { return view_; }
    // The in-game paused camera (the projection action toggles it): the simulation stands
    // still and the controls move the camera. It follows from the commands, so it is
    // simulated state (hashed), unlike the camera's position.
    bool looking() const { return looking_; }
    // Who looks now: the ship, or the detached camera.
    observer eye() const;
    // The player's picture for the background (decoded by the platform); without one, and
    // with view.ds_texture on, each game generates its own. Takes effect at the next reset.
    void set_texture_image(std::shared_ptr<const texture_image> image) { player_image_ = std::move(image); }
    const texture& background() const { return texture_; }
    spacetime::added_views& added() { return added_; }

private:
    void camera_tick(const input::tick_command& command);
    void draw_seen_by(render::painter& p, const math::ds_frame& eye) const;

    ds::params params_;
    world world_;
    view_options view_;
    double pause_speed_ = 0.5;       // view.pause_speed: camera distance per real second
    bool camera_detached_ = false;
    math::ds_frame camera_;
    bool looking_ = false;
    bool projection_held_ = false;   // for the press of the projection action
    bool view_held_ = false;         // for the press of the view action (cosmetic)
    std::shared_ptr<const texture_image> player_image_;
    texture texture_;
    spacetime::added_views added_{2, true};  // the spacetime and H^3 dual views, after the slice
    std::uint32_t ghost_rgba_ = 0x800080FF;
};

// The game; the object is also a shell::drawable and a shell::movable_view (dynamic_cast).
std::unique_ptr<shell::game> make_game();

// The thrust a tick command asks for: the direction buttons plus the stick, at most 1 long.
controls controls_from(const input::tick_command& c);

}  // namespace ds
