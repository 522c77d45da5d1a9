// The screens' transitions (see flow.h).
#include "shell/flow.h"

namespace shell {
namespace {

constexpr const char* play = "Play";
constexpr const char* ads_item = "Anti-de Sitter: shoot rocks, mine resources, collect treasure";
constexpr const char* ds_item = "De Sitter: dodge the energy balls, stay near the main star";
constexpr const char* ads_replay = "The last anti-de Sitter game";
constexpr const char* ds_replay = "The last de Sitter game";

std::vector<std::string> menu_of(screen s, bool kiosk)
{
    switch (s) {
    case screen::title:
        if (kiosk) return {play, "High scores", "Help", "Credits", "Guided tour"};
        return {play, "High scores", "Settings", "Help", "Credits", "Guided tour", "Replays", "Quit"};
    case screen::choose_game: return {ads_item, ds_item};
    case screen::replays: return {ads_replay, ds_replay};
    case screen::pause_menu:
        if (kiosk) return {"Resume", "Review", "Help", "End this game"};
        return {"Resume", "Review", "Settings", "Help", "End this game", "Quit"};
    case screen::game_over: return {"Continue"};
    default: return {};
    }
}

}  // namespace

flow::flow(bool kiosk) : kiosk_(kiosk) { show(screen::title); }

void flow::show(screen s)
{
    screen_ = s;
    items_ = menu_of(s, kiosk_);
    cursor_ = 0;
}

void flow::open_pause_menu()
{
    if (screen_ == screen::playing) show(screen::pause_menu);
}

void flow::game_over(bool qualifies)
{
    qualifies_ = qualifies;
    show(screen::game_over);
}

void flow::settings_closed()
{
    if (screen_ == screen::settings) show(return_to_);
}

void flow::tour_closed()
{
    if (screen_ == screen::tour) show(screen::title);
}

void flow::name_entered()
{
    if (screen_ == screen::name_entry) show(screen::scores);
}

flow_event flow::choose(std::string item)
{
    if (item == play) return show(screen::choose_game), flow_event::none;
    if (item == ads_item || item == ds_item) {
        game_ = item == ads_item ? "ads" : "ds";
        show(screen::playing);
        return flow_event::start_game;
    }
    if (item == "High scores") return show(screen::scores), flow_event::none;
    if (item == "Replays") return show(screen::replays), flow_event::none;
    if (item == ads_replay || item == ds_replay) {
        game_ = item == ads_replay ? "ads" : "ds";
        return flow_event::watch_replay;
    }
    if (item == "Credits") return show(screen::credits), flow_event::none;
    if (item == "Guided tour") return show(screen::tour), flow_event::start_tour;
    if (item == "Help" || item == "Settings") {
        return_to_ = screen_;
        help_page_ = 0;
        show(item == "Help" ? screen::help : screen::settings);
        return item == "Help" ? flow_event::none : flow_event::open_settings;
    }
    if (item == "Resume") return show(screen::playing), flow_event::resume;
    if (item == "Review") return flow_event::review;
    if (item == "End this game") return flow_event::end_game;
    if (item == "Continue") {
        show(qualifies_ ? screen::name_entry : screen::scores);
        return qualifies_ ? flow_event::enter_name : flow_event::none;
    }
    if (item == "Quit") return flow_event::quit;
    return flow_event::none;
}

flow_event flow::back()
{
    switch (screen_) {
    case screen::choose_game:
    case screen::replays:
    case screen::scores:
    case screen::credits: show(screen::title); break;
    case screen::help: show(return_to_); break;
    case screen::pause_menu: show(screen::playing); return flow_event::resume;
    default: break;  // the title stays; settings and name entry close themselves
    }
    return flow_event::none;
}

flow_event flow::press(menu_key key)
{
    if (screen_ == screen::playing || screen_ == screen::settings || screen_ == screen::name_entry)
        return flow_event::none;  // the game, the settings menu or the picker has the keys
    std::size_t pages = help_pages().size();
    switch (key) {
    case menu_key::up:
        if (!items_.empty()) cursor_ = (cursor_ + items_.size() - 1) % items_.size();
        break;
    case menu_key::down:
        if (!items_.empty()) cursor_ = (cursor_ + 1) % items_.size();
        break;
    case menu_key::left:
        if (screen_ == screen::help) help_page_ = (help_page_ + pages - 1) % pages;
        break;
    case menu_key::right:
        if (screen_ == screen::help) help_page_ = (help_page_ + 1) % pages;
        break;
    case menu_key::ok:
        if (!items_.empty()) return choose(items_[cursor_]);
        return back();  // pages without a menu close on ok as on back
    case menu_key::back: return back();
    }
    return flow_event::none;
}

const std::vector<help_page>& help_pages()
{
    static const std::vector<help_page> pages = {
        {"Controls",
         "Thrust: arrows or WASD, the d-pad or the left stick. Fire: Space or Ctrl, a pad's A. Rotate: Q "
         "and E, the shoulder buttons."},
        {"Views",
         "View (V, a pad's B): present slice, past and future light cone, spacetime, dual view. Projection "
         "(Tab, a pad's X): the AdS disk, the dS paused camera."},
        {"Pause and menus",
         "Pause (P, Esc, Start): the pause menu. Review replays the game so far. Menus: ok is Enter, A or "
         "fire; back is Esc or B."},
        {"Anti-de Sitter space",
         "The world turns once around you every 2 pi of your proper time, and whatever you throw comes back."},
        {"Anti-de Sitter: play",
         "Shoot the rocks, collect the resources they hold, find the treasure."},
        {"Anti-de Sitter: clocks",
         "Your clock and every object's clock run at different rates: each shows its own proper time."},
        {"De Sitter space",
         "Space expands: a body that drifts too far from the main star can never come back. Keep close to "
         "the yellow star."},
        {"De Sitter: play",
         "Dodge or shoot the white energy balls, catch the items that refill you. Your score is the star's "
         "time you have seen."},
        {"What you see",
         "Nothing is faster than light, so you see objects as they were when their light left them."},
        {"What you see: motion",
         "Fast objects look contracted along their motion, and their clocks slow down."},
        {"What you see: views",
         "The views show the same spacetime cut in different ways: the present as you define it, or what "
         "your eyes receive."},
    };
    return pages;
}

}  // namespace shell
