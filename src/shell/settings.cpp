// The settings registry and the text form of values (see settings.h).
#include "shell/settings.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cctype>
#include <cmath>
#include <numbers>

namespace shell {
namespace {

constexpr double tau = 2 * std::numbers::pi;

bool consume(std::string_view& s, std::string_view prefix)
{
    if (s.substr(0, prefix.size()) != prefix) return false;
    s.remove_prefix(prefix.size());
    return true;
}

bool read_number(std::string_view& s, double& v)
{
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end == s.data()) return false;
    s.remove_prefix(static_cast<std::size_t>(end - s.data()));
    return true;
}

// [number] [*] [tau|pi] [/ number], with at least a number or a constant.
bool parse_real(std::string_view s, double& out)
{
    double factor = 1, divisor = 1;
    bool has_number = read_number(s, factor);
    if (has_number) consume(s, "*");
    double constant = 1;
    bool has_constant = false;
    if (consume(s, "tau")) constant = tau, has_constant = true;
    else if (consume(s, "pi")) constant = std::numbers::pi, has_constant = true;
    if (!has_number && !has_constant) return false;
    if (consume(s, "/") && (!read_number(s, divisor) || divisor == 0)) return false;
    if (!s.empty()) return false;
    out = factor * constant / divisor;
    return std::isfinite(out);
}

bool parse_integer(std::string_view s, double& out)
{
    bool negative = consume(s, "-");
    int base = consume(s, "0x") || consume(s, "0X") ? 16 : 10;
    std::int64_t v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, base);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty() || s[0] == '-') return false;
    out = static_cast<double>(negative ? -v : v);
    return true;
}

bool parse_bool(std::string_view s, double& out)
{
    for (std::string_view yes : {"true", "on", "yes", "1"})
        if (s == yes) return out = 1, true;
    for (std::string_view no : {"false", "off", "no", "0"})
        if (s == no) return out = 0, true;
    return false;
}

// Empty, or at most 4096 bytes without control characters ending with the suffix.
std::string check_path(const setting_def& def, std::string_view text, const std::string& quoted)
{
    if (text.empty()) return {};
    if (text.size() > 4096) return "a file name of " + std::to_string(text.size()) + " bytes is too long";
    for (char c : text)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) return quoted + " has a control character";
    std::string_view end = text.substr(text.size() - std::min(text.size(), def.suffix.size()));
    bool same = end.size() == def.suffix.size() && std::equal(end.begin(), end.end(), def.suffix.begin(), [](char a, char b) {
                    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
                });
    if (!same) return quoted + " is not a " + def.suffix + " file";
    return {};
}

std::string range_text(const setting_def& def)
{
    return format_value(def, def.min) + ".." + format_value(def, def.max);
}

}  // namespace

std::string format_value(const setting_def& def, double v)
{
    switch (def.type) {
    case setting_type::boolean: return v != 0 ? "true" : "false";
    case setting_type::choice: {
        auto i = static_cast<std::size_t>(v);
        return i < def.choices.size() ? def.choices[i] : std::string();
    }
    case setting_type::integer: return std::to_string(static_cast<std::int64_t>(v));
    case setting_type::path: return def.default_text;
    case setting_type::real: break;
    }
    char text[32];
    auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return ec == std::errc() ? std::string(text, end) : std::string("nan");
}

std::string parse_value(const setting_def& def, std::string_view text, double& out)
{
    std::string quoted = "'" + std::string(text) + "'";
    double v = 0;
    switch (def.type) {
    case setting_type::real:
        if (!parse_real(text, v)) return quoted + " is not a number (write e.g. 0.5, 12tau, tau/4)";
        break;
    case setting_type::integer:
        if (!parse_integer(text, v)) return quoted + " is not an integer";
        break;
    case setting_type::boolean:
        if (!parse_bool(text, v)) return quoted + " is not true or false";
        break;
    case setting_type::choice: {
        auto it = std::find(def.choices.begin(), def.choices.end(), text);
        if (it == def.choices.end()) {
            std::string names;
            for (const auto& c : def.choices) names += (names.empty() ? "" : ", ") + c;
            return quoted + " is not one of " + names;
        }
        v = static_cast<double>(it - def.choices.begin());
        break;
    }
    case setting_type::path:
        if (std::string e = check_path(def, text, quoted); !e.empty()) return e;
        break;
    }
    if (v < def.min || v > def.max) return quoted + " is outside " + range_text(def);
    out = v;
    return {};
}

double menu_step(const setting_def& def)
{
    if (def.step > 0) return def.step;
    return def.type == setting_type::real ? (def.max - def.min) / 50 : 1;
}

void settings::set_step(std::string_view key, double step)
{
    std::size_t i = index(key);
    assert(i < defs_.size());
    if (i < defs_.size()) defs_[i].step = step;
}

void settings::set_value(std::string_view key, double v)
{
    std::size_t i = index(key);
    assert(i < defs_.size());
    if (i < defs_.size() && defs_[i].type != setting_type::path) values_[i] = std::clamp(v, defs_[i].min, defs_[i].max);
}

void settings::add(setting_def def)
{
    assert(def.key.find('.') != std::string::npos && !find(def.key));
    assert(def.min <= def.default_value && def.default_value <= def.max);
    values_.push_back(def.default_value);
    texts_.push_back(def.default_text);
    defs_.push_back(std::move(def));
}

void settings::define_real(std::string key, double def, double min, double max, setting_scope scope, std::string help)
{
    add({std::move(key), setting_type::real, scope, def, min, max, {}, std::move(help)});
}

void settings::define_integer(std::string key, std::int64_t def, std::int64_t min, std::int64_t max,
                              setting_scope scope, std::string help)
{
    add({std::move(key), setting_type::integer, scope, static_cast<double>(def), static_cast<double>(min),
         static_cast<double>(max), {}, std::move(help)});
}

void settings::define_bool(std::string key, bool def, setting_scope scope, std::string help)
{
    add({std::move(key), setting_type::boolean, scope, def ? 1.0 : 0.0, 0, 1, {}, std::move(help)});
}

void settings::define_choice(std::string key, std::vector<std::string> choices, std::size_t def,
                             setting_scope scope, std::string help)
{
    double last = static_cast<double>(choices.size()) - 1;
    add({std::move(key), setting_type::choice, scope, static_cast<double>(def), 0, last, std::move(choices),
         std::move(help)});
}

void settings::define_path(std::string key, std::string def, std::string suffix, setting_scope scope,
                           std::string help)
{
    setting_def d{std::move(key), setting_type::path, scope, 0, 0, 0, {}, std::move(help)};
    d.default_text = std::move(def);
    d.suffix = std::move(suffix);
    assert(check_path(d, d.default_text, d.default_text).empty());
    add(std::move(d));
}

const setting_def* settings::find(std::string_view key) const
{
    for (const auto& d : defs_)
        if (d.key == key) return &d;
    return nullptr;
}

std::size_t settings::index(std::string_view key) const
{
    for (std::size_t i = 0; i < defs_.size(); ++i)
        if (defs_[i].key == key) return i;
    return defs_.size();
}

double settings::value(std::string_view key) const
{
    std::size_t i = index(key);
    assert(i < defs_.size() && "unknown setting key");
    return i < defs_.size() ? values_[i] : 0.0;
}

std::string_view settings::choice(std::string_view key) const
{
    std::size_t i = index(key);
    assert(i < defs_.size() && defs_[i].type == setting_type::choice);
    if (i == defs_.size() || defs_[i].type != setting_type::choice) return {};
    return defs_[i].choices[static_cast<std::size_t>(values_[i])];
}

std::string_view settings::path(std::string_view key) const
{
    std::size_t i = index(key);
    assert(i < defs_.size() && defs_[i].type == setting_type::path);
    return i < defs_.size() ? std::string_view(texts_[i]) : std::string_view();
}

std::string settings::set(std::string_view key, std::string_view text)
{
    std::size_t i = index(key);
    if (i == defs_.size()) return "unknown key '" + std::string(key) + "'";
    double v = 0;
    std::string error = parse_value(defs_[i], text, v);
    if (!error.empty()) return std::string(key) + ": " + error;
    values_[i] = v;
    if (defs_[i].type == setting_type::path) texts_[i] = std::string(text);
    return {};
}

void settings::reset(std::string_view key)
{
    std::size_t i = index(key);
    if (i < defs_.size()) values_[i] = defs_[i].default_value, texts_[i] = defs_[i].default_text;
}

void settings::reset_all()
{
    for (std::size_t i = 0; i < defs_.size(); ++i) values_[i] = defs_[i].default_value, texts_[i] = defs_[i].default_text;
}

std::string settings::text(std::string_view key) const
{
    std::size_t i = index(key);
    if (i < defs_.size() && defs_[i].type == setting_type::path) return texts_[i];
    return i < defs_.size() ? format_value(defs_[i], values_[i]) : std::string();
}

bool settings::is_default(std::string_view key) const
{
    std::size_t i = index(key);
    return i == defs_.size() || (values_[i] == defs_[i].default_value && texts_[i] == defs_[i].default_text);
}

std::string settings::variant(std::string_view game) const
{
    std::vector<std::string> changed;
    std::string own = std::string(game) + ".";
    for (std::size_t i = 0; i < defs_.size(); ++i) {
        const auto& d = defs_[i];
        bool mine = d.key.starts_with(own) || d.key.starts_with("game.");
        if (mine && d.scope == setting_scope::gameplay && !is_default(d.key)) changed.push_back(d.key + "=" + text(d.key));
    }
    std::sort(changed.begin(), changed.end());
    std::string out;
    for (const auto& c : changed) out += (out.empty() ? "" : ";") + c;
    return out;
}

}  // namespace shell
