// Default bindings, configuration overrides and the pad-to-command step.
#include "input/action_map.h"

#include <cmath>
#include <cstdlib>

namespace input {

namespace {

constexpr const char* action_names[] = {
    "thrust_up", "thrust_down", "thrust_left", "thrust_right", "rotate_left", "rotate_right", "fire", "pause",
    "view", "projection", "menu_up", "menu_down", "menu_left", "menu_right", "menu_ok", "menu_back", "start",
    "coin", "quit",
};
static_assert(sizeof action_names / sizeof *action_names == static_cast<std::size_t>(action::count));

constexpr const char* pad_target_names[pad_target_count] = {
    "a", "b", "x", "y", "back", "guide", "start", "leftstick", "rightstick", "leftshoulder", "rightshoulder",
    "dpup", "dpdown", "dpleft", "dpright", "misc1", "lefttrigger", "righttrigger",
};

struct named_key {
    const char* name;
    int code;
};

constexpr named_key special_keys[] = {
    {"esc", 1}, {"minus", 12}, {"equal", 13}, {"backspace", 14}, {"tab", 15}, {"enter", 28},
    {"left_ctrl", 29}, {"left_shift", 42}, {"right_shift", 54}, {"left_alt", 56}, {"space", 57},
    {"comma", 51}, {"dot", 52}, {"slash", 53}, {"right_ctrl", 97}, {"right_alt", 100}, {"home", 102},
    {"up", 103}, {"page_up", 104}, {"left", 105}, {"right", 106}, {"end", 107}, {"down", 108},
    {"page_down", 109}, {"insert", 110}, {"delete", 111}, {"f11", 87}, {"f12", 88},
};

// Letters sit in three runs in the kernel's numbering (the PC keyboard rows).
int letter_code(char c)
{
    static constexpr const char* rows[] = {"qwertyuiop", "asdfghjkl", "zxcvbnm"};
    static constexpr int first[] = {16, 30, 44};
    for (int r = 0; r < 3; ++r)
        for (int i = 0; rows[r][i]; ++i)
            if (rows[r][i] == c) return first[r] + i;
    return -1;
}

bool parse_int(std::string_view s, long lo, long hi, long& out)
{
    if (s.empty() || s.size() > 9) return false;
    long v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return false;
        v = v * 10 + (c - '0');
    }
    if (v < lo || v > hi) return false;
    out = v;
    return true;
}

bool parse_bool(std::string_view s, bool& out)
{
    if (s == "yes" || s == "true" || s == "on" || s == "1") return out = true, true;
    if (s == "no" || s == "false" || s == "off" || s == "0") return out = false, true;
    return false;
}

// "0.15" or "15%" into permille 0..900.
bool parse_fraction(std::string_view s, int& permille)
{
    std::string text(s.substr(0, 16));
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str()) return false;
    if (*end == '%') {
        v /= 100;
        ++end;
    }
    if (*end != '\0' || !(v >= 0 && v <= 0.9)) return false;
    permille = static_cast<int>(std::lround(v * 1000));
    return true;
}

struct binder {
    input_config& config;
    std::vector<std::string>& errors;
    std::string_view origin;
    const ini_entry* e = nullptr;

    // The shell's format for every line of the configuration file
    // (shell/config.h): FILE:LINE: SECTION.KEY: what is wrong with the value.
    void fail(const std::string& why)
    {
        errors.push_back(std::string(origin) + ":" + std::to_string(e->line) + ": " + e->section + "." + e->key + ": " + why);
    }
    // ... and FILE:LINE: unknown key 'SECTION.KEY' for a key nobody reads.
    void unknown()
    {
        errors.push_back(std::string(origin) + ":" + std::to_string(e->line) + ": unknown key '" + e->section + "." + e->key + "'");
    }

    void keys(std::uint32_t bit)
    {
        std::vector<int> codes;
        for (const std::string& name : split_list(e->value)) {
            int code = key_of_name(name);
            if (code < 0) return fail("no key named '" + name + "'");
            codes.push_back(code);
        }
        for (auto& k : config.map.keys) k &= ~bit;
        for (int code : codes) config.map.keys[code] |= bit;
    }

    void pad(std::uint32_t bit)
    {
        std::vector<int> targets;
        for (const std::string& name : split_list(e->value)) {
            int t = -1;
            for (int i = 0; i < pad_target_count; ++i)
                if (name == pad_target_names[i]) t = i;
            if (t < 0) return fail("unknown pad button '" + name + "'");
            targets.push_back(t);
        }
        for (auto& p : config.map.pad) p &= ~bit;
        for (int t : targets) config.map.pad[t] |= bit;
    }

    void gpio(std::uint32_t bit)
    {
        pin_map& g = config.gpio;
        for (const std::string& item : split_list(e->value)) {
            gpio_pin pin;
            long n = 0;
            std::string_view label = item;
            bool named = label.substr(0, 6) == "label:";
            if (named) label.remove_prefix(6);
            bool digits = item.find_first_not_of("0123456789") == std::string::npos;
            if (!named && digits && parse_int(item, 0, 1023, n))
                pin.line = static_cast<int>(n);
            else if ((named || !digits) && !label.empty() && label.size() <= 31 && label.find(' ') == std::string_view::npos)
                pin.label = std::string(label);
            else
                return fail("bad GPIO line '" + item + "' (a number 0..1023 or a label)");
            gpio_pin* same = nullptr;
            for (gpio_pin& p : g.pins)
                if (p.line == pin.line && p.label == pin.label) same = &p;
            if (same) {
                same->actions |= bit;
                continue;
            }
            if (g.pins.size() >= 64) return fail("more than 64 GPIO lines");
            pin.actions = bit;
            g.pins.push_back(pin);
        }
    }

    void input_setting()
    {
        if (e->key == "dead_zone") {
            if (!parse_fraction(e->value, config.map.dead_zone_permille)) fail("expected 0..0.9 or 0%..90%");
        } else if (e->key == "grab") {
            if (!parse_bool(e->value, config.grab)) fail("expected yes or no");
        } else if (e->key == "stick") {
            if (e->value != "left" && e->value != "right") return fail("expected left or right");
            config.map.right_stick = e->value == "right";
        } else if (e->key == "hid") {
            if (e->value == "off") config.hid = input_config::hid_mode::off;
            else if (e->value == "fallback") config.hid = input_config::hid_mode::fallback;
            else if (e->value == "only") config.hid = input_config::hid_mode::only;
            else fail("expected off, fallback or only");
        } else {
            unknown();
        }
    }

    void gpio_setting()
    {
        long n = 0;
        pin_map& g = config.gpio;
        if (e->key == "chip") {
            if (e->value.empty() || e->value.size() > 64) return fail("expected a chip name, path or number");
            g.chip = e->value;
        } else if (e->key == "debounce_ms") {
            if (!parse_int(e->value, 0, 100, n)) return fail("expected 0..100");
            g.debounce_ns = n * 1'000'000;
        } else if (e->key == "active_low") {
            if (!parse_bool(e->value, g.active_low)) fail("expected yes or no");
        } else if (e->key == "bias") {
            if (e->value == "pull-up") g.bias = pin_map::bias_kind::pull_up;
            else if (e->value == "pull-down") g.bias = pin_map::bias_kind::pull_down;
            else if (e->value == "disabled") g.bias = pin_map::bias_kind::disabled;
            else if (e->value == "as-is") g.bias = pin_map::bias_kind::as_is;
            else fail("expected pull-up, pull-down, disabled or as-is");
        } else {
            unknown();
        }
    }

    void apply(const ini_entry& entry)
    {
        e = &entry;
        int a = action_of_name(entry.key);
        std::uint32_t bit = a >= 0 ? input::bit(static_cast<action>(a)) : 0;
        if (entry.section == "input") input_setting();
        else if (entry.section == "keys" && a >= 0) keys(bit);
        else if (entry.section == "pad" && a >= 0) pad(bit);
        else if (entry.section == "gpio" && a >= 0) gpio(bit);
        else if (entry.section == "gpio") gpio_setting();
        else if (entry.section == "keys" || entry.section == "pad") unknown();
    }
};

void bind_key(action_map& m, const char* key, std::initializer_list<action> actions)
{
    for (action a : actions) m.keys[key_of_name(key)] |= bit(a);
}

void bind_pad(action_map& m, pad_button b, std::initializer_list<action> actions)
{
    for (action a : actions) m.pad[static_cast<int>(b)] |= bit(a);
}

}  // namespace

const char* action_name(action a)
{
    return a < action::count ? action_names[static_cast<int>(a)] : "?";
}

int action_of_name(std::string_view name)
{
    for (int i = 0; i < static_cast<int>(action::count); ++i)
        if (name == action_names[i]) return i;
    return -1;
}

int key_of_name(std::string_view name)
{
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return letter_code(name[0]);
    if (name.size() == 1 && name[0] >= '1' && name[0] <= '9') return name[0] - '1' + 2;
    if (name == "0") return 11;
    if (name.size() >= 2 && name.size() <= 3 && name[0] == 'f') {
        long n = 0;
        if (parse_int(name.substr(1), 1, 10, n)) return static_cast<int>(58 + n);
    }
    for (const named_key& k : special_keys)
        if (name == k.name) return k.code;
    long n = 0;
    if (name.substr(0, 5) == "code:" && parse_int(name.substr(5), 1, ev::key_max, n)) return static_cast<int>(n);
    return -1;
}

std::string key_name(int code)
{
    for (char c = 'a'; c <= 'z'; ++c)
        if (letter_code(c) == code) return std::string(1, c);
    if (code >= 2 && code <= 10) return std::string(1, static_cast<char>('1' + code - 2));
    if (code == 11) return "0";
    if (code >= 59 && code <= 68) return "f" + std::to_string(code - 58);
    for (const named_key& k : special_keys)
        if (k.code == code) return k.name;
    return "code:" + std::to_string(code);
}

const char* pad_target_name(int target)
{
    return target >= 0 && target < pad_target_count ? pad_target_names[target] : "?";
}

action_map default_action_map()
{
    using enum action;
    action_map m;
    bind_key(m, "up", {thrust_up, menu_up});
    bind_key(m, "down", {thrust_down, menu_down});
    bind_key(m, "left", {thrust_left, menu_left});
    bind_key(m, "right", {thrust_right, menu_right});
    bind_key(m, "w", {thrust_up, menu_up});
    bind_key(m, "s", {thrust_down, menu_down});
    bind_key(m, "a", {thrust_left, menu_left});
    bind_key(m, "d", {thrust_right, menu_right});
    bind_key(m, "q", {rotate_left});
    bind_key(m, "e", {rotate_right});
    bind_key(m, "space", {fire});
    bind_key(m, "left_ctrl", {fire});
    bind_key(m, "enter", {menu_ok, start});
    bind_key(m, "esc", {menu_back, pause});
    bind_key(m, "p", {pause});
    bind_key(m, "v", {view});
    bind_key(m, "tab", {projection});
    bind_key(m, "1", {start});   // arcade encoders: 1 is player 1 start,
    bind_key(m, "5", {coin});    // 5 the coin slot
    bind_key(m, "f10", {quit});
    bind_pad(m, pad_button::dpup, {thrust_up, menu_up});
    bind_pad(m, pad_button::dpdown, {thrust_down, menu_down});
    bind_pad(m, pad_button::dpleft, {thrust_left, menu_left});
    bind_pad(m, pad_button::dpright, {thrust_right, menu_right});
    bind_pad(m, pad_button::a, {fire, menu_ok});
    bind_pad(m, pad_button::b, {view, menu_back});
    bind_pad(m, pad_button::x, {projection});
    bind_pad(m, pad_button::leftshoulder, {rotate_left});
    bind_pad(m, pad_button::rightshoulder, {rotate_right});
    bind_pad(m, pad_button::start, {pause, start});
    bind_pad(m, pad_button::back, {coin});
    m.pad[pad_button_count + 1] |= bit(fire);  // right trigger
    return m;
}

input_config default_config()
{
    input_config c;
    c.map = default_action_map();
    return c;
}

void apply_config(const std::vector<ini_entry>& entries, std::string_view origin, input_config& config,
                  std::vector<std::string>& errors)
{
    binder b{config, errors, origin};
    for (const ini_entry& e : entries) b.apply(e);
}

tick_command command_from_pad(const gamepad_state& pad, const action_map& map)
{
    tick_command c;
    for (int b = 0; b < pad_button_count; ++b)
        if (pad.buttons >> b & 1u) c.buttons |= map.pad[b];
    if (pad.axis(pad_axis::lefttrigger) > 16384) c.buttons |= map.pad[pad_button_count];
    if (pad.axis(pad_axis::righttrigger) > 16384) c.buttons |= map.pad[pad_button_count + 1];
    double x = map.right_stick ? pad.axis(pad_axis::rightx) : pad.axis(pad_axis::leftx);
    double y = -(map.right_stick ? pad.axis(pad_axis::righty) : pad.axis(pad_axis::lefty));
    // Radial dead zone: |v| <= d reads 0; beyond it the magnitude is
    // rescaled from (d, 1] onto (0, 1], keeping the direction.
    double length = std::hypot(x, y) / 32767;
    double dead = map.dead_zone_permille / 1000.0;
    if (length <= dead || length == 0) return c;
    double scale = std::fmin((length - dead) / (1 - dead), 1.0) / length;
    c.stick_x = static_cast<std::int16_t>(std::lround(std::fmax(-32767.0, std::fmin(32767.0, x * scale))));
    c.stick_y = static_cast<std::int16_t>(std::lround(std::fmax(-32767.0, std::fmin(32767.0, y * scale))));
    return c;
}

}  // namespace input
