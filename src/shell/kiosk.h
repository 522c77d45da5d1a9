// The kiosk supervisor (--kiosk): which screen a cabinet shows, in whole
// ticks. The title waits for a player; after kiosk.attract_after seconds
// without input it plays the attract mode (AdS demo, AdS scores, dS demo,
// dS scores, round again); any input returns to the title. A game left
// without input for kiosk.idle_timeout seconds is abandoned. Quit and the
// settings live in a service screen reached only by holding start and back
// together for three seconds; left without input for kiosk.idle_timeout
// seconds it gives way to the title again. With kiosk.credits, a coin is
// needed per game.
// Pure logic: the shell feeds it every tick's command and acts on what it
// returns.
#pragma once

#include <cstdint>

#include "input/actions.h"
#include "shell/settings.h"

namespace shell {

enum class kiosk_screen { title, attract, playing, service };
enum class attract_item { demo_ads, scores_ads, demo_ds, scores_ds, tour };

// What the shell must do after a tick.
enum class kiosk_event {
    none,
    show_title,       // leave the attract mode or the idle service screen for the title
    start_attract,    // begin the attract mode with item()
    next_attract,     // move on to item()
    abandon_game,     // end the current game: nobody is playing it
    enter_service,    // pause everything and show the service screen
};

struct kiosk_config {
    std::int64_t attract_after = 60 * 120;  // ticks on the title before the attract mode
    std::int64_t idle_timeout = 90 * 120;   // ticks without input before a game is abandoned
    std::int64_t scores_page = 10 * 120;    // ticks a high-score page is shown
    std::int64_t demo_limit = 120 * 120;    // longest a demo plays
    std::int64_t service_hold = 3 * 120;    // ticks start and back must be held
    bool credits_required = false;
    bool tour = false;                      // the guided tour follows the dS scores (kiosk.attract_tour)
    std::int64_t tour_limit = 300 * 120;    // longest the tour plays
};

// The kiosk.* settings turned into ticks at `tick_rate`.
kiosk_config kiosk_config_from(const settings& s, int tick_rate);

class kiosk {
public:
    explicit kiosk(const kiosk_config& config) : config_(config) {}

    kiosk_event tick(const input::tick_command& command);

    // The title's menu asks to start a game: true (and a credit used, when
    // credits are required) or false when there is no credit.
    bool start_game();
    // The game is over (after the name entry, if any): back to the title.
    void game_finished();
    // The attract demo has played to its end (or there is none).
    kiosk_event demo_finished();
    // The service screen was closed.
    void leave_service();

    kiosk_screen screen() const { return screen_; }
    attract_item item() const { return item_; }
    int credits() const { return credits_; }
    // Quit and the settings menu are offered only on the service screen.
    bool quit_allowed() const { return screen_ == kiosk_screen::service; }

private:
    static bool active(const input::tick_command& c);
    kiosk_event next_item();
    kiosk_event update_service(const input::tick_command& c);

    kiosk_config config_;
    kiosk_screen screen_ = kiosk_screen::title;
    attract_item item_ = attract_item::demo_ads;
    std::int64_t idle_ = 0;        // ticks without input on the current screen
    std::int64_t item_ticks_ = 0;  // ticks into the current attract item
    std::int64_t held_ = 0;        // ticks the service combination has been held
    std::uint32_t previous_buttons_ = 0;
    int credits_ = 0;
};

}  // namespace shell
