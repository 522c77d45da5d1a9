// The shell's screens and their menus, as a state machine over the six menu
// keys: title, game choice, help pages, credits, high scores, settings,
// playing, the pause menu, game over and name entry. Pure logic: the UI
// draws screen(), items() and cursor(); the shell acts on the events.
// In kiosk mode quit and settings are not offered (kiosk.h opens them from
// the service screen instead).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "shell/menu_input.h"

namespace shell {

enum class screen { title, choose_game, help, credits, scores, settings, playing, pause_menu, game_over, name_entry, tour, replays };

enum class flow_event {
    none,
    start_game,     // start game() from its beginning
    resume,         // leave the pause menu; the game goes on
    end_game,       // the player gave up: end the game (then game_over() follows)
    open_settings,  // show the settings menu (settings_menu.h); call settings_closed() after
    enter_name,     // show the name picker (name_picker.h); call name_entered() after
    quit,           // leave the program
    start_tour,     // show the guided tour; call tour_closed() after
    watch_replay,   // show the last replay of game() (the Replays menu; the title stays behind it)
    review,         // show the running game so far as a replay (the pause menu stays behind it)
};

class flow {
public:
    explicit flow(bool kiosk = false);

    flow_event press(menu_key key);

    // The menu opens over a running game (the menu key while playing).
    void open_pause_menu();
    // The game has ended; `qualifies`: its score makes the high-score table.
    void game_over(bool qualifies);
    void settings_closed();
    void name_entered();
    void tour_closed();

    screen current() const { return screen_; }
    const std::vector<std::string>& items() const { return items_; }
    std::size_t cursor() const { return cursor_; }
    std::string_view game() const { return game_; }  // "ads" or "ds" once chosen
    std::size_t help_page() const { return help_page_; }

private:
    void show(screen s);
    flow_event choose(std::string item);  // a copy: show() replaces items_
    flow_event back();

    bool kiosk_;
    screen screen_ = screen::title;
    screen return_to_ = screen::title;  // where help and settings go back to
    std::vector<std::string> items_;
    std::size_t cursor_ = 0;
    std::string game_;
    std::size_t help_page_ = 0;
    bool qualifies_ = false;
};

// The help pages: what the controls do, and what the player is seeing in
// each spacetime.
struct help_page {
    const char* title;
    const char* text;
};
const std::vector<help_page>& help_pages();

}  // namespace shell
