// The dS game behind the shell's interface: settings, commands, hash and trace.
#include "ds/game.h"

#include <cmath>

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
    return p;
}

controls controls_from(const input::tick_command& c)
{
    using input::action;
    double x = c.stick_x / 32767.0, y = c.stick_y / 32767.0;
    x += (c.held(action::thrust_right) ? 1 : 0) - (c.held(action::thrust_left) ? 1 : 0);
    y += (c.held(action::thrust_up) ? 1 : 0) - (c.held(action::thrust_down) ? 1 : 0);
    double len = std::hypot(x, y);
    if (len > 1) x /= len, y /= len;
    return {x, y};
}

void game::reset(const shell::settings& s, std::uint64_t seed)
{
    params_ = params_from(s);
    world_ = new_world(params_, seed);
    added_.reset(s);
    view_buttons_ = 0;
    if (s.find("view.ghost_color")) ghost_rgba_ = static_cast<std::uint32_t>(s.integer("view.ghost_color"));
}

void game::step(const input::tick_command& command)
{
    std::uint32_t pressed = command.buttons & ~view_buttons_;
    view_buttons_ = command.buttons;
    if (pressed & input::bit(input::action::view)) added_.next();
    if ((pressed & input::bit(input::action::projection)) && added_.shown()) added_.toggle_projection();
    ds::step(world_, params_, controls_from(command));
}

std::uint64_t game::state_hash() const
{
    shell::state_hash h;
    const world& w = world_;
    for (const auto& row : w.ship.T.m)
        for (double v : row) h.add(v);
    for (double v : {w.ship.tb, w.ship_time, w.score, w.hp, w.ammo, w.fuel, w.oxygen, w.invincible, w.heading,
                     w.lost_for, w.wave_cursor, w.pickup_cursor, w.last_crash_time})
        h.add(v);
    h.add(w.star_visible);
    h.add(w.ticks);
    h.add(w.crashes);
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
    r.extra = {{"star_time", w.ship.tb}, {"crashes", static_cast<double>(w.crashes)}};
}

std::unique_ptr<shell::game> make_game() { return std::make_unique<game>(); }

}  // namespace ds
