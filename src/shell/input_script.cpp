// Parsing of headless input scripts (format in input_script.h).
#include "shell/input_script.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "input/action_map.h"

namespace shell {
namespace {

constexpr std::size_t max_diagnostics = 20;
constexpr std::int64_t max_tick = std::int64_t{1} << 40;

std::vector<std::string_view> words(std::string_view line)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// Applies one ACTION=VALUE to `c`. Returns "" or the reason.
std::string apply(std::string_view word, input::tick_command& c)
{
    auto eq = word.find('=');
    if (eq == std::string_view::npos) return "expected ACTION=VALUE, not '" + std::string(word) + "'";
    std::string_view name = word.substr(0, eq), text = word.substr(eq + 1);
    double v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    bool number = ec == std::errc() && end == text.data() + text.size() && !text.empty() && std::isfinite(v);
    if (name == "stick_x" || name == "stick_y") {
        if (!number || v < -1 || v > 1) return std::string(name) + ": '" + std::string(text) + "' is not a number in -1..1";
        auto q = static_cast<std::int16_t>(std::lround(v * 32767));
        (name == "stick_x" ? c.stick_x : c.stick_y) = q;
        return {};
    }
    int index = input::action_of_name(name);
    if (index < 0) return "unknown action '" + std::string(name) + "'";
    auto a = static_cast<input::action>(index);
    if (!number || (v != 0 && v != 1)) return std::string(name) + ": '" + std::string(text) + "' is not 0 or 1";
    c.buttons = v != 0 ? c.buttons | input::bit(a) : c.buttons & ~input::bit(a);
    return {};
}

}  // namespace

input::tick_command input_script::at(std::int64_t tick) const
{
    auto it = std::upper_bound(changes.begin(), changes.end(), tick,
                               [](std::int64_t t, const change& c) { return t < c.tick; });
    return it == changes.begin() ? input::tick_command{} : std::prev(it)->command;
}

std::vector<std::string> parse_input_script(std::string_view text, std::string_view file, input_script& out)
{
    std::vector<std::string> diagnostics;
    input_script script;
    input::tick_command current;
    std::int64_t last_tick = 0;
    int number = 0;
    while (!text.empty() && diagnostics.size() < max_diagnostics) {
        auto eol = text.find('\n');
        std::string_view line = text.substr(0, eol);
        text.remove_prefix(eol == std::string_view::npos ? text.size() : eol + 1);
        ++number;
        line = line.substr(0, line.find('#'));
        auto w = words(line);
        if (w.empty()) continue;
        std::string where = std::string(file) + ":" + std::to_string(number) + ": ";
        std::int64_t tick = 0;
        auto [end, ec] = std::from_chars(w[0].data(), w[0].data() + w[0].size(), tick);
        if (ec != std::errc() || end != w[0].data() + w[0].size() || tick < 0 || tick > max_tick) {
            diagnostics.push_back(where + "expected a tick number, not '" + std::string(w[0]) + "'");
            continue;
        }
        if (tick < last_tick) {
            diagnostics.push_back(where + "tick " + std::to_string(tick) + " comes after tick " + std::to_string(last_tick));
            continue;
        }
        if (w.size() == 1) {
            diagnostics.push_back(where + "expected ACTION=VALUE after the tick");
            continue;
        }
        for (std::size_t i = 1; i < w.size(); ++i) {
            std::string error = apply(w[i], current);
            if (!error.empty()) diagnostics.push_back(where + error);
        }
        last_tick = tick;
        if (!script.changes.empty() && script.changes.back().tick == tick) script.changes.back().command = current;
        else script.changes.push_back({tick, current});
    }
    out = std::move(script);
    return diagnostics;
}

}  // namespace shell
