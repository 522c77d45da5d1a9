// The dS game behind the shell's interface: settings, commands, hash and trace.
#include "ds/game.h"

#include <cmath>

#include "ds/dual_view.h"
#include "shell/state_hash.h"

namespace ds {

namespace {

double real_or(const shell::settings& s, const char* key, double fallback)
{
    return s.find(key) ? s.real(key) : fallback;
}

}  // namespace

params params_from(const shell::settings& s)
{
    params p;
    p.simspeed = real_or(s, "ds.simspeed", p.simspeed);
    p.accel = real_or(s, "ds.accel", p.accel);
    p.invincibility = real_or(s, "ds.invincibility", p.invincibility);
    p.max_hp = real_or(s, "ds.max_hp", p.max_hp);
    p.max_ammo = real_or(s, "ds.max_ammo", p.max_ammo);
    p.max_fuel = real_or(s, "ds.max_fuel", p.max_fuel);
    p.max_oxygen = real_or(s, "ds.max_oxygen", p.max_oxygen);
    p.tank_hp = real_or(s, "ds.tank_hp", p.tank_hp);
    p.tank_ammo = real_or(s, "ds.tank_ammo", p.tank_ammo);
    p.tank_fuel = real_or(s, "ds.tank_fuel", p.tank_fuel);
    p.tank_oxygen = real_or(s, "ds.tank_oxygen", p.tank_oxygen);
    p.scale = real_or(s, "game.creature_scale", p.scale);
    p.tick_rate = s.find("game.tick_rate") ? s.integer("game.tick_rate") : p.tick_rate;
    p.waves = s.find("ds.waves") ? s.flag("ds.waves") : p.waves;
    p.lost_after = real_or(s, "ds.lost_after", p.lost_after);
    p.missile_rapidity = real_or(s, "ds.missile_rapidity", p.missile_rapidity);
    return p;
}

view_options view_from(const shell::settings& s)
{
    view_options v;
    v.space = shell::frame_background, v.cleared = true;
    v.labels = s.find("view.proper_times") ? s.flag("view.proper_times") : v.labels;
    v.time_unit = real_or(s, "view.ds_time_unit", v.time_unit);
    v.label_scale = real_or(s, "view.label_scale", v.label_scale);
    return v;
}

controls controls_from(const input::tick_command& c)
{
    using input::action;
    double x = c.stick_x / 32767.0, y = c.stick_y / 32767.0;
    x += (c.held(action::thrust_right) ? 1 : 0) - (c.held(action::thrust_left) ? 1 : 0);
    y += (c.held(action::thrust_up) ? 1 : 0) - (c.held(action::thrust_down) ? 1 : 0);
    double len = std::hypot(x, y);
    if (len > 1) x /= len, y /= len;
    return {x, y, c.held(action::fire)};
}

void game::reset(const shell::settings& s, std::uint64_t seed)
{
    params_ = params_from(s);
    world_ = new_world(params_, seed);
    slice which = view_.which;
    view_ = view_from(s);
    view_.which = which;
    pause_speed_ = real_or(s, "view.pause_speed", pause_speed_);
    bool textured = s.find("view.ds_texture") ? s.flag("view.ds_texture") : true;
    texture_ = {};
    if (textured) {
        texture_.image = player_image_ ? player_image_ : std::make_shared<const texture_image>(generated_image(seed));
        double aspect = static_cast<double>(texture_.image->width) / texture_.image->height;
        texture_.windows = texture_schedule(aspect, seed, 20000);
        if (s.find("view.ds_texture_x")) texture_.columns = static_cast<int>(s.integer("view.ds_texture_x"));
        if (s.find("view.ds_texture_y")) texture_.rows = static_cast<int>(s.integer("view.ds_texture_y"));
        if (s.find("view.ds_texture_alpha")) texture_.alpha = static_cast<int>(s.integer("view.ds_texture_alpha"));
        view_.background = &texture_;
    }
    camera_detached_ = false;
    looking_ = false;
    projection_held_ = view_held_ = false;
    added_.reset(s);
    if (s.find("view.ghost_color")) ghost_rgba_ = static_cast<std::uint32_t>(s.integer("view.ghost_color"));
}

void game::step(const input::tick_command& command)
{
    using input::action;
    bool view_press = command.held(action::view) && !view_held_;
    bool look_press = command.held(action::projection) && !projection_held_;
    view_held_ = command.held(action::view);
    projection_held_ = command.held(action::projection);
    if (view_press) next_view();
    if (look_press && added_.shown()) {
        added_.toggle_projection();  // the added views' own projection, not the paused camera
    } else if (look_press) {
        looking_ = !looking_;
        camera_detached_ = false;  // looking starts at the ship; leaving it returns there
    }
    if (looking_) camera_tick(command);
    else ds::step(world_, params_, controls_from(command));
}

// The slices (present, past cone, future cone), then the added spacetime and H^3 dual views.
void game::next_view()
{
    if (added_.shown() || static_cast<int>(view_.which) + 1 == slice_count) {
        added_.next();
        view_.which = slice::present;  // where the cycle goes on after the added views
        return;
    }
    view_.which = static_cast<slice>(static_cast<int>(view_.which) + 1);
}

observer game::eye() const { return camera_detached_ ? observer{camera_, false} : observer{world_.ship, true}; }

// While looking: thrust boosts the camera (as the ship's thrust, without fuel), thrust with
// fire held moves it on its slice at view.pause_speed, rotate left / right move it back / on
// in time at the game's speed.
void game::camera_tick(const input::tick_command& command)
{
    using input::action;
    controls c = controls_from(command);
    double dt = params_.tick_time();
    shell::camera_move m;
    if (c.fire) {
        double d = pause_speed_ / static_cast<double>(params_.tick_rate);
        m.shift_x = d * c.thrust_x, m.shift_y = d * c.thrust_y;
    } else {
        m.boost_x = params_.accel * dt * c.thrust_x, m.boost_y = params_.accel * dt * c.thrust_y;
    }
    m.time = ((command.held(action::rotate_right) ? 1 : 0) - (command.held(action::rotate_left) ? 1 : 0)) * dt;
    move_camera(m);
}

void game::move_camera(const shell::camera_move& m)
{
    if (!camera_detached_) camera_ = world_.ship;
    camera_detached_ = true;
    math::mat4& T = camera_.T;
    T = T * math::ds_time(m.time);
    if (double b = std::hypot(m.boost_x, m.boost_y); b > 0) T = T * thrust_boost(m.boost_x / b, m.boost_y / b, b);
    if (double d = std::hypot(m.shift_x, m.shift_y); d > 0) {
        double h = std::atan2(m.shift_y, m.shift_x);  // rotation(0, 1, -h) turns e0 to (cos h, sin h)
        T = T * math::rotation(0, 1, -h) * math::rotation(0, 2, d) * math::rotation(0, 1, h);
    }
    math::ds_renormalise(T);
    // As the ship: star time moves out of T into tb, so T stays near the identity.
    if (auto c = math::ds_slice_crossing(math::isometry_inverse(math::ds_signature, T))) {
        T = math::ds_time(-c->t) * T;
        camera_.tb += c->t;
    }
}

void game::draw(render::painter& p) const
{
    observer e = eye();
    if (added_.shown() == 1) return draw_spacetime(p, world_, params_, added_.opts, e.frame);
    if (added_.shown() == 2) return draw_dual(p, world_, params_, {added_.klein_ball, ghost_rgba_}, e.frame);
    draw_view(p, world_, params_, view_, e);
}

std::uint64_t game::state_hash() const
{
    shell::state_hash h;
    const world& w = world_;
    for (const auto& row : w.ship.T.m)
        for (double v : row) h.add(v);
    for (double v : {w.ship.tb, w.ship_time, w.score, w.hp, w.ammo, w.fuel, w.oxygen, w.invincible, w.heading,
                     w.lost_for, w.wave_cursor, w.pickup_cursor, w.last_crash_time, w.last_hit_time})
        h.add(v);
    h.add(w.star_visible);
    h.add(w.ticks);
    h.add(w.crashes);
    h.add(w.shots);
    h.add(w.hits);
    h.add(w.fire_held);
    h.add(looking_);
    h.add(projection_held_);
    h.add(std::string_view(w.reason));
    h.add(static_cast<std::uint64_t>(w.objects.size()));
    for (const object& o : w.objects) {
        for (const auto& row : o.T.m)
            for (double v : row) h.add(v);
        h.add(o.tb);
        h.add(o.before);
        h.add(o.after);
        h.add(static_cast<std::uint64_t>(o.pattern));
        h.add(static_cast<std::uint64_t>(o.kind));
        h.add(static_cast<std::uint64_t>(o.what));
        h.add(o.progress);
    }
    w.random.hash_into(h);
    return h.value();
}

void game::trace(shell::trace_record& r) const
{
    const world& w = world_;
    r.game = "ds";
    r.ship_pt = w.ship_time;
    r.hp = w.hp;
    r.ammo = w.ammo;
    r.fuel = w.fuel;
    r.oxygen = w.oxygen;
    r.score = {w.score};
    r.tile.reset();
    r.tile_dist.reset();
    std::int64_t live = 0;
    for (const object& o : w.objects) live += in_window(o, w.ship.tb) ? 1 : 0;
    r.objects = live;
    r.game_over = over();
    r.reason = w.reason;
    r.extra = {{"star_time", w.ship.tb}, {"crashes", static_cast<double>(w.crashes)},
               {"shots", static_cast<double>(w.shots)}, {"hits", static_cast<double>(w.hits)}};
}

std::unique_ptr<shell::game> make_game() { return std::make_unique<game>(); }

}  // namespace ds
