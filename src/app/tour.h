// The guided tour: a sequence of pages, each a live scene of one of the games with a caption
// that says what to look at (the paper's "Visualizations and Insights", one idea per page).
//
// A page's scene is a real game, reset with the page's settings and seed and driven by a
// scripted command each tick, shown in the page's view; it starts again after `scene_seconds`.
// The player only turns pages (left/right or ok, back leaves), with any device, so the scenes
// are the same on every run. In the kiosk's attract mode the pages turn themselves every
// `attract_seconds` and the tour ends after the last page.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "input/actions.h"
#include "render/painter.h"
#include "shell/game.h"
#include "shell/menu_input.h"
#include "shell/settings.h"
#include "shell/startup.h"

namespace app {

// What a page's ship does, tick by tick.
enum class tour_script : std::uint8_t {
    coast,          // nothing: the ship falls freely
    fire_around,    // turns and fires a missile every quarter turn, once: a ring of geodesics
    thrust_pulses,  // short thrusts in turn along four directions, then coasting
    drift_away,     // thrusts away from the main star, then coasts
    dodge,          // gentle thrusts in slowly turning directions
};

// A turret the page puts into an AdS scene at its start, at rest in the ship's frame (slice
// distance and direction from the ship), and whether the page is seen by it: the turret is then
// the observer, riding its worldline, instead of the ship.
struct tour_turret {
    double distance = 0;  // 0: no turret
    double angle = 0;
    bool seen_by = false;
};

struct tour_page {
    const char* title;
    const char* caption;
    const char* game;  // "ads" or "ds"
    std::uint64_t seed;
    std::vector<std::pair<const char*, const char*>> settings;
    int added_view = 0;        // 0: the game's own view; 1: spacetime; 2: dual spacetime / H^3 dual
    bool alternate = false;    // Klein disk (own AdS view), outside camera (spacetime), Klein ball (H^3)
    tour_script script = tour_script::coast;
    int warm_up_ticks = 0;     // ticks run before the page is shown
    int own_view = 0;          // the game's own view: 0 present slice, 1 past light cone, 2 future light cone
    tour_turret turret{};
};

const std::vector<tour_page>& tour_pages();

// The scripted command of tick `t` (0-based) for `script` at `tick_rate`.
input::tick_command tour_command(tour_script script, std::int64_t t, int tick_rate);

class tour {
public:
    tour(const shell::settings& s, shell::game_factory factory, int tick_rate, bool attract);

    void tick(const std::vector<shell::menu_key>& keys);
    void draw(render::painter& p) const;

    bool done() const { return done_; }
    std::size_t page() const { return page_; }
    const shell::game* scene() const { return scene_.get(); }
    // The id of the turret the page placed (shell::observer::object), if it has one.
    std::optional<std::size_t> turret() const { return turret_; }

    static constexpr int scene_seconds = 24;
    static constexpr int attract_seconds = 14;

private:
    void open(std::size_t page);
    void run_tick();

    const shell::settings& settings_;
    shell::game_factory factory_;
    int tick_rate_;
    bool attract_;
    std::size_t page_ = 0;
    std::unique_ptr<shell::game> scene_;
    std::int64_t scene_ticks_ = 0, page_ticks_ = 0;
    bool done_ = false;
    std::optional<std::size_t> turret_;
};

}  // namespace app
