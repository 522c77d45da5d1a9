// The settings menu's edits (see settings_menu.h).
#include "shell/settings_menu.h"

#include <cmath>

namespace shell {
namespace {

std::string range_of(const setting_def& d)
{
    if (d.type == setting_type::boolean) return "true/false";
    if (d.type == setting_type::path) return "a " + d.suffix + " file (set in the configuration file)";
    if (d.type == setting_type::choice) {
        std::string names;
        for (const auto& c : d.choices) names += (names.empty() ? "" : "/") + c;
        return names;
    }
    return format_value(d, d.min) + ".." + format_value(d, d.max);
}

}  // namespace

settings_menu::settings_menu(settings& s, std::vector<std::string> prefixes) : settings_(s)
{
    for (std::size_t i = 0; i < s.size(); ++i) {
        const std::string& key = s.def(i).key;
        bool shown = prefixes.empty();
        for (const auto& p : prefixes) shown |= key.starts_with(p);
        if (shown) keys_.push_back(key);
    }
}

// Steps from the current value; a value that lands within a billionth of
// a step of the default becomes the default exactly, so stepping away and
// back does not leave a rounding error that would mark the run as changed.
void settings_menu::change(int direction)
{
    const setting_def& d = *settings_.find(keys_[cursor_]);
    if (d.type == setting_type::path) return;  // text: no steps
    double v = settings_.real(d.key);
    if (d.type == setting_type::boolean) {
        v = v != 0 ? 0 : 1;
    } else if (d.type == setting_type::choice) {
        double count = static_cast<double>(d.choices.size());
        v = std::fmod(v + direction + count, count);
    } else {
        double step = menu_step(d);
        v += direction * step;
        if (std::fabs(v - d.default_value) < step * 1e-9) v = d.default_value;
        if (d.type == setting_type::integer) v = std::round(v);
    }
    settings_.set_value(d.key, v);
    dirty_ = true;
}

void settings_menu::press(menu_key key)
{
    if (done_ || keys_.empty()) {
        done_ = done_ || key == menu_key::back;
        return;
    }
    switch (key) {
    case menu_key::up: cursor_ = (cursor_ + keys_.size() - 1) % keys_.size(); break;
    case menu_key::down: cursor_ = (cursor_ + 1) % keys_.size(); break;
    case menu_key::left: change(-1); break;
    case menu_key::right: change(+1); break;
    case menu_key::ok:
        if (!settings_.is_default(keys_[cursor_])) dirty_ = true;
        settings_.reset(keys_[cursor_]);
        break;
    case menu_key::back: done_ = true; break;
    }
}

std::vector<settings_menu::row> settings_menu::rows() const
{
    std::vector<row> out;
    for (const auto& key : keys_) {
        const setting_def& d = *settings_.find(key);
        out.push_back({key, settings_.text(key), d.help, range_of(d), format_value(d, d.default_value),
                       !settings_.is_default(key)});
    }
    return out;
}

}  // namespace shell
