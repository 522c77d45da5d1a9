// Every parameter of the games and the shell: key, default, range, help.
//
// Times are in the ship's proper time unless stated; the reference writes
// many defaults as fractions of tau = 2 pi (AdS: one full rotation of the
// world every tau units of proper time), kept here in the same form.
// Deviations from the reference: its editor range 0..10 for the resource
// maxima cannot hold its own fuel and oxygen defaults (12 tau, 20 tau), so
// the ranges are widened; dS uses ds.missile_rapidity (the reference used
// the AdS value there); the tie budget for drawing has its own key.
#include "shell/game_settings.h"

#include <numbers>

namespace shell {
namespace {

constexpr double tau = 2 * std::numbers::pi;
constexpr auto play = setting_scope::gameplay;
constexpr auto view = setting_scope::view;

struct resources {
    double hp, ammo, fuel, oxygen;
};

void define_resources(settings& s, const std::string& game, const char* kind, resources r, const std::string& what)
{
    std::string prefix = game + "." + kind + "_", label = game == "ads" ? "AdS: " : "dS: ";
    s.define_real(prefix + "hp", r.hp, 0, 100, play, label + "hull " + what);
    s.define_real(prefix + "ammo", r.ammo, 0, 1000, play, label + "missiles " + what);
    s.define_real(prefix + "fuel", r.fuel, 0, 100 * tau, play, label + "fuel, in proper time of thrust, " + what);
    s.define_real(prefix + "oxygen", r.oxygen, 0, 100 * tau, play, label + "oxygen, in proper time, " + what);
}

void define_ads(settings& s)
{
    s.define_real("ads.simspeed", tau / 10, 0, 2 * tau, play, "AdS: ship proper time per real second");
    s.define_real("ads.accel", 6 * tau / 10, 0, 30, play, "AdS: thrust, in rapidity per unit of proper time");
    s.define_real("ads.invincibility", tau / 4, 0, tau, play, "AdS: proper time of invincibility after a crash");
    s.define_real("ads.missile_rapidity", 3, 0, 5, play, "AdS: rapidity of missiles (the ship's and the turrets')");
    s.define_real("ads.rock_rapidity", 1.5, 0, 5, play, "AdS: largest rock rapidity (turrets 1/10, gate resources 1/100)");
    s.define_real("ads.rock_density", 0.25, 0, 5, play, "AdS: multiplies the mean number of rocks and turrets per tile");
    s.define_integer("ads.gen_per_tick", 3, 1, 100, play, "AdS: new tiles filled per simulation tick, nearest first");
    s.define_bool("ads.auto_rotate", false, play, "AdS: the ship's frame turns with the spacetime (M^t), so the map stops spinning");
    define_resources(s, "ads", "max", {3, 50, 12 * tau, 20 * tau}, "at the start and at most");
    define_resources(s, "ads", "tank", {1, 20, 4 * tau, 5 * tau}, "in one pickup");
}

void define_ds(settings& s)
{
    s.define_real("ds.simspeed", std::numbers::pi / 10, 0, 2 * tau, play, "dS: ship proper time per real second");
    s.define_real("ds.accel", 15 * std::numbers::pi / 10, 0, 30, play, "dS: thrust, in rapidity per unit of proper time");
    s.define_real("ds.invincibility", tau / 8, 0, tau, play, "dS: proper time of invincibility after a crash");
    s.define_real("ds.missile_rapidity", 3, 0, 5, play, "dS: rapidity of the ship's missiles");
    s.define_bool("ds.waves", true, play, "dS: bullet waves (off for teaching and exhibits)");
    s.define_real("ds.lost_after", 10, 0.5, 100, play,
                  "dS: ship proper time beyond reach of the home star before the game ends");
    define_resources(s, "ds", "max", {5, 10, 12 * tau, 20 * tau}, "at the start and at most");
    define_resources(s, "ds", "tank", {1, 2, 8 * tau, 15 * tau}, "in one pickup");
}

void define_common(settings& s)
{
    s.define_real("game.creature_scale", 1, 0.1, 10, play, "size of the ship, rocks and missiles");
    s.define_integer("game.tick_rate", 120, 30, 1000, play, "simulation ticks per real second");
    s.define_integer("replay.hash_every", 60, 1, 100000, view, "ticks between the state hashes kept in a replay");
    s.define_integer("replay.rewind_memory", 16, 0, 1024, view,
                     "MB of game snapshots kept for stepping a watched replay back (0: re-simulate from the start)");
}

void define_view(settings& s)
{
    s.define_choice("display.rotate", {"0", "90", "180", "270"}, 0, view,
                    "clockwise screen rotation in degrees, for vertical monitors (--rotate overrides)");
    s.define_bool("view.auto_angle", true, view, "AdS: turn the map with the ship's heading");
    s.define_bool("view.auto_rotate", false, view, "AdS: show the ship's frame rotating with the spacetime");
    s.define_bool("view.proper_times", false, view, "label objects with their proper times");
    s.define_real("view.ads_time_unit", tau, 0, 2 * tau, view, "AdS: proper time shown as 1 in the labels");
    s.define_real("view.ds_time_unit", 1, 0, 2 * tau, view, "dS: proper time shown as 1 in the labels");
    s.define_real("view.pause_speed", 0.5, 0, 30, view, "camera speed while paused, in units per real second");
    s.define_real("view.label_scale", 0.5, 0, 1, view, "size of the proper-time labels");
    s.define_real("view.label_shift", 0, 0, 1, view, "vertical offset of the proper-time labels");
    s.define_real("view.spacetime_step", 0.1, 0, 1, view, "time between worldline copies in the spacetime views");
    s.define_integer("view.spacetime_copies", 30, 0, 100, view, "worldline copies on each side in the spacetime views");
    s.define_integer("view.ghost_color", 0x800080FF, 0, 0xFFFFFFFF, view, "dS dual view: colour of ghost outlines (0xRRGGBBAA)");
    s.define_integer("view.draw_per_frame", 200, 0, 3000, view, "AdS: tiles drawn per frame");
    s.define_integer("view.draw_per_frame_equal", 200, 0, 3000, view, "AdS: extra tiles drawn at the same distance");
    s.define_bool("view.ds_texture", true, view, "dS: the background picture flying out from the home star");
    s.define_integer("view.ds_texture_x", 48, 4, 512, view, "dS: texture grid columns");
    s.define_integer("view.ds_texture_y", 48, 4, 512, view, "dS: texture grid rows");
    s.define_integer("view.ds_texture_alpha", 32, 0, 255, view, "dS: texture opacity");
    s.define_path("view.ds_texture_file", "", ".png", view,
                  "dS: the background picture, an equirectangular PNG (empty: the built-in planet)");
}

void define_particles(settings& s)
{
    s.define_real("particles.crash_rapidity", 1, 0, 5, view, "rapidity of crash debris");
    s.define_integer("particles.crash_count", 8, 0, 100, view, "debris particles per crash");
    s.define_real("particles.crash_life", 0.5, 0, 5, view, "proper time a debris particle lives");
    s.define_real("particles.fuel_rapidity", 1, 0, 5, view, "rapidity of exhaust particles");
    s.define_integer("particles.fuel_count", 20, 0, 100, view, "exhaust particles per unit of thrust");
    s.define_real("particles.fuel_life", 0.15, 0, 5, view, "proper time an exhaust particle lives");
}

void define_shell(settings& s)
{
    s.define_choice("scores.sort_by", {"platinum", "plasteel", "uranium", "total"}, 3, view,
                    "AdS: which treasure orders the high-score table");
    s.define_real("kiosk.attract_after", 60, 5, 3600, view, "kiosk: seconds on the title before the attract mode");
    s.define_real("kiosk.idle_timeout", 90, 10, 3600, view, "kiosk: seconds idle before a game or the service screen ends");
    s.define_real("kiosk.scores_page", 10, 2, 120, view, "kiosk: seconds each high-score page shows in the attract mode");
    s.define_bool("kiosk.credits", false, view, "kiosk: a coin is needed to start a game");
    s.define_bool("kiosk.attract_tour", true, view, "kiosk: the guided tour is part of the attract mode");
}

// The menu increments the reference gives; the others are automatic.
void define_steps(settings& s)
{
    s.set_step("ads.invincibility", tau / 16);
    s.set_step("ads.accel", 1);
    s.set_step("ds.accel", 1);
    s.set_step("ads.rock_density", 0.05);
    s.set_step("view.ads_time_unit", 1);
    s.set_step("view.spacetime_step", 0.05);
    s.set_step("view.spacetime_copies", 5);
    s.set_step("view.ds_texture_x", 8);
    s.set_step("view.ds_texture_y", 8);
    s.set_step("view.ds_texture_alpha", 16);
    s.set_step("view.ghost_color", 0x10101000);
    for (const char* key : {"particles.crash_rapidity", "particles.crash_life", "particles.fuel_rapidity",
                            "particles.fuel_life", "ads.missile_rapidity", "ds.missile_rapidity", "ads.rock_rapidity"})
        s.set_step(key, 0.1);
    for (const char* game : {"ads", "ds"})
        for (const char* kind : {"max", "tank"}) {
            std::string prefix = std::string(game) + "." + kind + "_";
            s.set_step(prefix + "hp", 1);
            s.set_step(prefix + "ammo", 1);
            s.set_step(prefix + "fuel", tau);
            s.set_step(prefix + "oxygen", tau);
        }
}

}  // namespace

void define_game_settings(settings& s)
{
    define_ads(s);
    define_ds(s);
    define_common(s);
    define_view(s);
    define_particles(s);
    define_shell(s);
    define_steps(s);
}

}  // namespace shell
