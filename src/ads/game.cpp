// The AdS game's shell interface: settings in, hashed state and trace records out.
#include "ads/game.h"

#include "ads/spacetime_view.h"
#include "shell/state_hash.h"

namespace ads {
namespace {

void add_matrix(shell::state_hash& h, const math::shift_matrix& a)
{
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) h.add(a.T[i][j]);
    h.add(a.h.half_turns);
    h.add(a.h.rest);
}

}  // namespace

void game::reset(const shell::settings& s, std::uint64_t seed)
{
    ads::reset(world_, rules::from(s), seed);
    view_.model = projection::poincare;
    view_.mode = view_mode::present;
    read_view_settings(view_, s);
    view_.space = shell::frame_background, view_.cleared = true;
    added_.reset(s);
    last_buttons_ = 0;
    double tick_rate = static_cast<double>(s.integer("game.tick_rate"));
    camera_rules_ = {world_.r.tick_time(), world_.r.accel, s.real("view.pause_speed"), 1 / tick_rate, view_.time_unit};
    camera_.stop();
    watching_ = -1;
}

void game::step(const input::tick_command& command)
{
    view_keys(command);
    ads::step(world_, command);
}

void game::camera_tick(const input::tick_command& command)
{
    if (!camera_.active()) {
        camera_.start(world_, view_);  // from the picture on screen (turned when view.auto_angle is on)
        last_buttons_ = command.buttons;  // the key that handed over the controls is not a press
    }
    view_keys(command);
    camera_.tick(command, camera_rules_);
}

// The projection and view keys, on their presses; they never reach the simulation.
void game::view_keys(const input::tick_command& command)
{
    std::uint32_t pressed = command.buttons & ~last_buttons_;
    last_buttons_ = command.buttons;
    if ((pressed & input::bit(input::action::projection)) && added_.shown()) added_.toggle_projection();
    else if (pressed & input::bit(input::action::projection))
        view_.model = view_.model == projection::poincare ? projection::klein : projection::poincare;
    if (pressed & input::bit(input::action::view)) {
        // The slice modes (present, past cone, future cone), then the added spacetime views.
        if (added_.shown() || next_mode(view_.mode) == view_mode::present) {
            added_.next();
            view_.mode = view_mode::present;
        } else {
            view_.mode = next_mode(view_.mode);
        }
    }
}

std::uint64_t game::state_hash() const
{
    const world& w = world_;
    shell::state_hash h;
    w.random.gameplay.hash_into(h);
    h.add(w.map_key);
    h.add(w.tiles.key(w.ship.tile));  // the tile, not its id (ids change when tiles are forgotten)
    add_matrix(h, w.ship.at);
    for (double v : {w.heading, w.ship_pt, w.hp, w.ammo, w.fuel, w.oxygen, w.invincible_until, w.treasure[0],
                     w.treasure[1], w.treasure[2]})
        h.add(v);
    h.add(w.ticks);
    h.add(w.fire_held);
    h.add(w.game_over);
    h.add(std::string_view(w.reason));
    h.add(std::string_view(w.last_crash));
    h.add(static_cast<std::uint64_t>(w.objects.size()));
    h.add(w.made_digest);
    h.add(static_cast<std::uint64_t>(w.events.size()));
    h.add(w.events_digest);
    for (std::int32_t k : w.flying) h.add(k), h.add(w.objects[k].s_at);
    return h.value();
}

void game::trace(shell::trace_record& r) const
{
    const world& w = world_;
    r.game = "ads";
    r.ship_pt = w.ship_pt;
    r.hp = w.hp, r.ammo = w.ammo, r.fuel = w.fuel, r.oxygen = w.oxygen;
    r.score = {w.treasure[0], w.treasure[1], w.treasure[2]};
    r.tile = w.tiles.address(w.ship.tile);
    r.tile_dist = w.tiles.distance(w.ship.tile);
    r.objects = w.live_near;
    r.game_over = w.game_over;
    r.reason = w.reason;
    // hits: rocks and turrets destroyed; crashes: hull points lost; collected: pickups;
    // walls_hit: missiles stopped by walls; tiles: tiles filled so far.
    double hits = 0, turrets_hit = 0, crashes = 0, collected = 0, walls_hit = 0, tiles = 0;
    for (const event& e : w.events) switch (e.what) {
        case event::type::missile_hit:
            hits += 1;
            turrets_hit += w.objects[e.b].what == kind::turret;
            break;
        case event::type::ship_crash:
        case event::type::ship_hit:
        case event::type::wall_crash: crashes += 1; break;
        case event::type::pickup: collected += 1; break;
        case event::type::wall_hit: walls_hit += 1; break;
        }
    tiles = static_cast<double>(w.tiles_filled);
    r.extra = {{"hits", hits},           {"turrets_hit", turrets_hit}, {"crashes", crashes},
               {"collected", collected}, {"walls_hit", walls_hit},     {"tiles", tiles}};
}

void game::draw(render::painter& p) const
{
    if (added_.shown()) {
        // From the paused camera or a watched object when there is one near the ship.
        std::optional<observer> eye;
        if (camera_.active()) eye = camera_.eye();
        else if (watching_ >= 0) eye = object_observer(world_, watching_);
        const math::shift_matrix* tile = eye ? near_frame(world_, eye->tile) : nullptr;
        if (tile) return draw_spacetime(p, world_, added_.opts, added_.shown() == 2, *tile * eye->frame, false);
        return draw_spacetime(p, world_, added_.opts, added_.shown() == 2);
    }
    if (camera_.active()) {
        view_marks marks{false, true, true, true, camera_.status(camera_rules_), "the camera", true};
        draw_view(p, world_, view_, camera_.eye(), marks);
        return;
    }
    if (watching_ >= 0)
        if (std::optional<observer> eye = object_observer(world_, watching_)) {
            draw_view(p, world_, view_, *eye, {false, false, false, true, {}, "object " + std::to_string(watching_)});
            return;
        }
    draw_world(p, world_, view_);
}

std::unique_ptr<shell::game> make_game() { return std::make_unique<game>(); }

}  // namespace ads
