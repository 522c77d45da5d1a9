// The settings registry: every gameplay and view parameter, with its key,
// type, default, range and one line of help, and its current value.
//
// Keys are "section.name" (ads.simspeed, view.auto_angle). Values of every
// type are held as doubles (integers up to 2^53 are exact) and have one
// canonical text form, which the configuration file, --set, replays and the
// high-score variant key all use.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace shell {

// A path is text (a file name), held apart from the numbers; it is empty or ends with its
// definition's suffix, and has no control characters.
enum class setting_type { real, integer, boolean, choice, path };

// Gameplay settings change what happens in a game, so a run with any of
// them changed is marked on the high-score table; view settings do not.
enum class setting_scope { gameplay, view };

struct setting_def {
    std::string key;
    setting_type type = setting_type::real;
    setting_scope scope = setting_scope::view;
    double default_value = 0;
    double min = 0, max = 0;           // inclusive; for a choice 0..choices-1
    std::vector<std::string> choices;  // names of a choice's values
    std::string help;
    double step = 0;  // a menu's increment; 0: automatic (see menu_step)
    std::string default_text{};  // a path's default ("": none)
    std::string suffix{};        // a path's required ending, any case (".png"); "" for any
};

// The increment of one left/right press in the settings menu: the defined
// step, else 1 for integers and a fiftieth of the range for reals.
double menu_step(const setting_def& def);

class settings {
public:
    void define_real(std::string key, double def, double min, double max, setting_scope scope, std::string help);
    void define_integer(std::string key, std::int64_t def, std::int64_t min, std::int64_t max, setting_scope scope,
                        std::string help);
    void define_bool(std::string key, bool def, setting_scope scope, std::string help);
    void define_choice(std::string key, std::vector<std::string> choices, std::size_t def, setting_scope scope,
                       std::string help);
    void define_path(std::string key, std::string def, std::string suffix, setting_scope scope, std::string help);

    // Sets the menu increment of a defined key.
    void set_step(std::string_view key, double step);

    // nullptr for an unknown key.
    const setting_def* find(std::string_view key) const;
    std::size_t size() const { return defs_.size(); }
    const setting_def& def(std::size_t i) const { return defs_[i]; }

    // Typed reads; an unknown key is a programmer error (asserted) and
    // reads 0 / false / "".
    double real(std::string_view key) const { return value(key); }
    std::int64_t integer(std::string_view key) const { return static_cast<std::int64_t>(value(key)); }
    bool flag(std::string_view key) const { return value(key) != 0; }
    std::string_view choice(std::string_view key) const;
    std::string_view path(std::string_view key) const;

    // Sets from text. Returns "" or the reason the text was refused (the
    // value is then left as it was).
    std::string set(std::string_view key, std::string_view text);
    void reset(std::string_view key);
    void reset_all();

    // Sets a value directly (clamped to the range); for the settings menu.
    void set_value(std::string_view key, double v);

    std::string text(std::string_view key) const;  // canonical form of the value
    bool is_default(std::string_view key) const;

    // "" when every gameplay setting of `game` (keys "GAME." and "game.")
    // has its default; otherwise "key=value;key=value" of those changed,
    // sorted by key. High-score entries carry it, so scores of changed runs
    // are marked and kept apart.
    std::string variant(std::string_view game) const;

private:
    void add(setting_def def);
    double value(std::string_view key) const;
    std::size_t index(std::string_view key) const;

    std::vector<setting_def> defs_;
    std::vector<double> values_;
    std::vector<std::string> texts_;  // the paths' values ("" for the other types)
};

// Canonical text of a value of `def`'s type: shortest decimal that reads
// back to the same double, an integer, true/false, or the choice's name; for a
// path (whose value is text, see settings::text) its default.
std::string format_value(const setting_def& def, double v);

// Parses text for `def`: reals accept a decimal or a multiple or fraction of
// tau or pi ("0.25", "12tau", "12*tau", "tau/4", "3*pi/10"); integers a
// decimal or 0x hex; booleans true/false/on/off/yes/no/1/0; a choice its
// name; a path is only checked (its text is the value). Range-checked.
// Returns "" and sets `out`, or the reason.
std::string parse_value(const setting_def& def, std::string_view text, double& out);

}  // namespace shell
