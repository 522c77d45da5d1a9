// The settings menu's model: a list of settings (those of one section or
// all), a cursor, and edits by the six menu keys. up/down move, left/right
// change the value by its step (booleans toggle, choices cycle), ok puts
// the value back to its default, back leaves. Pure logic; the UI draws
// rows() and saves the settings (save_config) when dirty() on leaving.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shell/menu_input.h"
#include "shell/settings.h"

namespace shell {

class settings_menu {
public:
    // Shows the keys that start with one of `prefixes` ("ads.", "view."),
    // or every key when `prefixes` is empty, in definition order.
    settings_menu(settings& s, std::vector<std::string> prefixes = {});

    void press(menu_key key);

    struct row {
        std::string key, value, help;
        std::string range;       // "0..30", "true/false", or the choices
        std::string default_value;
        bool changed = false;    // differs from its default
    };
    std::vector<row> rows() const;

    std::size_t cursor() const { return cursor_; }
    std::size_t size() const { return keys_.size(); }
    bool done() const { return done_; }
    bool dirty() const { return dirty_; }

private:
    void change(int direction);

    settings& settings_;
    std::vector<std::string> keys_;
    std::size_t cursor_ = 0;
    bool done_ = false, dirty_ = false;
};

}  // namespace shell
