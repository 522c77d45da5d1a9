// GameControllerDB parsing and mapping (the format of SDL's
// SDL_gamecontrollerdb.h and the community gamecontrollerdb.txt).
#include "input/gamecontrollerdb.h"

#include <algorithm>
#include <cstdio>

#include "input/evdev_codes.h"

namespace input {

namespace {

constexpr std::string_view button_names[pad_button_count] = {
    "a", "b", "x", "y", "back", "guide", "start", "leftstick", "rightstick",
    "leftshoulder", "rightshoulder", "dpup", "dpdown", "dpleft", "dpright", "misc1",
};
constexpr std::string_view axis_names[pad_axis_count] = {
    "leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger",
};

// Built-in lines, in our decoders' numbering (which is the kernel drivers'
// numbering, so these also match the same pads seen through evdev).
constexpr std::string_view builtin_lines[] = {
    "030000004c050000c405000000000000,PS4 Controller,a:b0,b:b1,back:b8,dpdown:h0.4,dpleft:h0.8,dpright:h0.2,"
    "dpup:h0.1,guide:b10,leftshoulder:b4,leftstick:b11,lefttrigger:a2,leftx:a0,lefty:a1,rightshoulder:b5,"
    "rightstick:b12,righttrigger:a5,rightx:a3,righty:a4,start:b9,x:b3,y:b2,platform:Linux,",
    "030000004c050000cc09000000000000,PS4 Controller,a:b0,b:b1,back:b8,dpdown:h0.4,dpleft:h0.8,dpright:h0.2,"
    "dpup:h0.1,guide:b10,leftshoulder:b4,leftstick:b11,lefttrigger:a2,leftx:a0,lefty:a1,rightshoulder:b5,"
    "rightstick:b12,righttrigger:a5,rightx:a3,righty:a4,start:b9,x:b3,y:b2,platform:Linux,",
    "030000004c050000e60c000000000000,PS5 Controller,a:b0,b:b1,back:b8,dpdown:h0.4,dpleft:h0.8,dpright:h0.2,"
    "dpup:h0.1,guide:b10,leftshoulder:b4,leftstick:b11,lefttrigger:a2,leftx:a0,lefty:a1,rightshoulder:b5,"
    "rightstick:b12,righttrigger:a5,rightx:a3,righty:a4,start:b9,x:b3,y:b2,platform:Linux,",
    "030000007e0500000920000000000000,Nintendo Switch Pro Controller,a:b0,b:b1,back:b9,dpdown:h0.4,dpleft:h0.8,"
    "dpright:h0.2,dpup:h0.1,guide:b11,leftshoulder:b5,leftstick:b12,lefttrigger:b7,leftx:a0,lefty:a1,misc1:b4,"
    "rightshoulder:b6,rightstick:b13,righttrigger:b8,rightx:a2,righty:a3,start:b10,x:b3,y:b2,platform:Linux,",
    "030000005e0400008e02000000000000,X360 Controller,a:b0,b:b1,back:b6,dpdown:h0.4,dpleft:h0.8,dpright:h0.2,"
    "dpup:h0.1,guide:b8,leftshoulder:b4,leftstick:b9,lefttrigger:a2,leftx:a0,lefty:a1,rightshoulder:b5,"
    "rightstick:b10,righttrigger:a5,rightx:a3,righty:a4,start:b7,x:b2,y:b3,platform:Linux,",
};

int hex_digit(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

bool parse_number(std::string_view s, int limit, int& out)
{
    if (s.empty() || s.size() > 3) return false;
    int v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return false;
        v = v * 10 + (c - '0');
    }
    if (v >= limit) return false;
    out = v;
    return true;
}

bool parse_source(std::string_view s, db_source& out)
{
    out = db_source{};
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
        out.half = s[0] == '+' ? 1 : -1;
        s.remove_prefix(1);
    }
    if (!s.empty() && s.back() == '~') {
        out.invert = true;
        s.remove_suffix(1);
    }
    if (s.size() < 2) return false;
    char kind = s[0];
    s.remove_prefix(1);
    int n = 0;
    if (kind == 'b' && out.half == 0 && !out.invert && parse_number(s, max_buttons, n)) {
        out.type = db_source::kind::button;
    } else if (kind == 'a' && parse_number(s, max_axes, n)) {
        out.type = db_source::kind::axis;
    } else if (kind == 'h' && out.half == 0 && !out.invert) {
        std::size_t dot = s.find('.');
        int mask = 0;
        if (dot == std::string_view::npos || !parse_number(s.substr(0, dot), max_hats, n) ||
            !parse_number(s.substr(dot + 1), 16, mask) || mask == 0)
            return false;
        out.type = db_source::kind::hat;
        out.hat_mask = static_cast<std::uint8_t>(mask);
    } else {
        return false;
    }
    out.index = static_cast<std::uint8_t>(n);
    return true;
}

template <std::size_t N>
int name_index(const std::string_view (&names)[N], std::string_view s)
{
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == s) return static_cast<int>(i);
    return -1;
}

// Reads source s of joystick j as an axis value -32767..32767 (a button or
// hat reads 32767 when held).
int read_source(const db_source& s, const joystick_state& j)
{
    switch (s.type) {
    case db_source::kind::button: return j.button(s.index) ? 32767 : 0;
    case db_source::kind::hat: return s.index < max_hats && (j.hats[s.index] & s.hat_mask) == s.hat_mask ? 32767 : 0;
    case db_source::kind::axis: {
        int v = j.axes[s.index];
        if (s.invert) v = -v;
        if (s.half > 0) v = std::max(v, 0) * 2 - 32767;  // positive half spread over the whole range
        if (s.half < 0) v = -std::min(v, 0) * 2 - 32767;
        return std::clamp(v, -32767, 32767);
    }
    case db_source::kind::none: break;
    }
    return 0;
}

// Value of one target axis from source s; `half` is the target's half
// (-1, 0, +1). Buttons and hats give full deflection; a source axis feeding
// a trigger or a half target spreads its -32767..32767 over 0..32767.
int axis_value(const db_source& s, int half, bool trigger, const joystick_state& j)
{
    if (s.type == db_source::kind::none) return 0;
    int r = read_source(s, j);
    if (s.type != db_source::kind::axis) return r > 0 ? (half < 0 ? -32767 : 32767) : 0;
    if (trigger) return (r + 32767) / 2;
    if (half != 0) return (r + 32767) / 2 * half;
    return r;
}

bool source_is_axis_half(const db_source& s) { return s.type == db_source::kind::axis && s.half != 0; }

}  // namespace

pad_guid make_guid(std::uint16_t bus, std::uint16_t vendor, std::uint16_t product, std::uint16_t version)
{
    pad_guid g{};
    const std::uint16_t words[8] = {bus, 0, vendor, 0, product, 0, version, 0};
    for (int i = 0; i < 8; ++i) {
        g[2 * i] = static_cast<std::uint8_t>(words[i]);
        g[2 * i + 1] = static_cast<std::uint8_t>(words[i] >> 8);
    }
    return g;
}

std::string guid_text(const pad_guid& g)
{
    std::string s;
    char two[3];
    for (std::uint8_t b : g) {
        std::snprintf(two, sizeof two, "%02x", b);
        s += two;
    }
    return s;
}

bool parse_db_line(std::string_view line, pad_mapping& out, std::string& error)
{
    error.clear();
    while (!line.empty() && (line.back() == '\r' || line.back() == '\n' || line.back() == ' ')) line.remove_suffix(1);
    while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
    if (line.empty() || line.front() == '#') return false;
    out = pad_mapping{};
    std::size_t comma = line.find(',');
    if (comma != 32) {
        error = "GUID is not 32 hex digits";
        return false;
    }
    for (int i = 0; i < 16; ++i) {
        int hi = hex_digit(line[2 * i]), lo = hex_digit(line[2 * i + 1]);
        if (hi < 0 || lo < 0) {
            error = "GUID is not 32 hex digits";
            return false;
        }
        out.guid[i] = static_cast<std::uint8_t>(hi << 4 | lo);
    }
    line.remove_prefix(33);
    comma = line.find(',');
    if (comma == std::string_view::npos || comma == 0) {
        error = "no name after the GUID";
        return false;
    }
    out.name = std::string(line.substr(0, std::min<std::size_t>(comma, 128)));
    line.remove_prefix(comma + 1);
    while (!line.empty()) {
        comma = line.find(',');
        std::string_view field = line.substr(0, comma);
        line.remove_prefix(comma == std::string_view::npos ? line.size() : comma + 1);
        if (field.empty()) continue;
        std::size_t colon = field.find(':');
        if (colon == std::string_view::npos) {
            error = "field '" + std::string(field.substr(0, 40)) + "' has no ':'";
            return false;
        }
        std::string_view target = field.substr(0, colon), value = field.substr(colon + 1);
        if (target == "platform") {
            out.platform = std::string(value.substr(0, 32));
            continue;
        }
        std::int8_t target_half = 0;
        if (!target.empty() && (target[0] == '+' || target[0] == '-')) {
            target_half = target[0] == '+' ? 1 : -1;
            target.remove_prefix(1);
        }
        int b = name_index(button_names, target), a = name_index(axis_names, target);
        if (b < 0 && a < 0) continue;
        db_source src;
        if (!parse_source(value, src)) {
            error = "target '" + std::string(target) + "' has a bad source '" + std::string(value.substr(0, 16)) + "'";
            return false;
        }
        if (b >= 0) {
            out.buttons[b] = src;
        } else if (target_half < 0) {
            out.axes_negative[a] = src;
        } else {
            out.axes[a] = src;
            out.axis_half[a] = target_half;
        }
    }
    return true;
}

gamepad_state apply_mapping(const pad_mapping& m, const joystick_state& j)
{
    gamepad_state g;
    for (int b = 0; b < pad_button_count; ++b) {
        const db_source& s = m.buttons[b];
        if (s.type == db_source::kind::none) continue;
        int v = read_source(s, j);
        // An axis read as a button is held past half way of its travel.
        bool held = s.type == db_source::kind::axis ? v > (source_is_axis_half(s) ? 0 : 16384) : v > 0;
        if (held) g.buttons |= 1u << b;
    }
    for (int a = 0; a < pad_axis_count; ++a) {
        bool trigger = a >= static_cast<int>(pad_axis::lefttrigger);
        int v = axis_value(m.axes[a], m.axis_half[a], trigger, j);
        int negative = axis_value(m.axes_negative[a], -1, trigger, j);
        if (negative != 0) v = negative;
        g.axes[a] = static_cast<std::int16_t>(std::clamp(v, -32767, 32767));
    }
    return g;
}

void controller_db::add_builtin()
{
    std::vector<std::string> errors;
    for (std::string_view line : builtin_lines) add_text(line, "built-in", errors);
}

int controller_db::add_text(std::string_view text, std::string_view origin, std::vector<std::string>& errors)
{
    int added = 0, number = 0;
    while (!text.empty()) {
        std::size_t nl = text.find('\n');
        std::string_view line = text.substr(0, nl);
        text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
        ++number;
        pad_mapping m;
        std::string error;
        if (!parse_db_line(line, m, error)) {
            if (!error.empty()) errors.push_back(std::string(origin) + ":" + std::to_string(number) + ": " + error);
            continue;
        }
        if (!m.platform.empty() && m.platform != "Linux") continue;
        auto same = std::find_if(mappings_.begin(), mappings_.end(), [&](const pad_mapping& o) { return o.guid == m.guid; });
        if (same != mappings_.end())
            *same = std::move(m);
        else
            mappings_.push_back(std::move(m));
        ++added;
    }
    return added;
}

const pad_mapping* controller_db::find(const pad_guid& g) const
{
    for (auto it = mappings_.rbegin(); it != mappings_.rend(); ++it)
        if (it->guid == g) return &*it;
    // Bus (bytes 0-1), vendor (4-5) and product (8-9) equal: the same pad
    // with another firmware version or CRC.
    auto same_pad = [&](const pad_mapping& m) {
        for (int i : {0, 1, 4, 5, 8, 9})
            if (m.guid[i] != g[i]) return false;
        return true;
    };
    for (auto it = mappings_.rbegin(); it != mappings_.rend(); ++it)
        if (same_pad(*it)) return &*it;
    return nullptr;
}

pad_mapping mapping_from_kernel_codes(const std::int16_t* button_of_key, int key_count, const std::int16_t* axis_of_abs,
                                      int abs_count, int hats)
{
    pad_mapping m;
    m.name = "kernel gamepad layout";
    // BTN_SOUTH, EAST, NORTH, WEST, TL, TR, SELECT, START, MODE, THUMBL, THUMBR.
    const std::pair<int, pad_button> codes[] = {
        {0x130, pad_button::a}, {0x131, pad_button::b}, {0x133, pad_button::y}, {0x134, pad_button::x},
        {0x136, pad_button::leftshoulder}, {0x137, pad_button::rightshoulder}, {0x13a, pad_button::back},
        {0x13b, pad_button::start}, {0x13c, pad_button::guide}, {0x13d, pad_button::leftstick},
        {0x13e, pad_button::rightstick}, {0x220, pad_button::dpup}, {0x221, pad_button::dpdown},
        {0x222, pad_button::dpleft}, {0x223, pad_button::dpright},
    };
    for (auto [code, button] : codes) {
        if (code >= key_count || button_of_key[code] < 0 || button_of_key[code] >= max_buttons) continue;
        db_source& s = m.buttons[static_cast<int>(button)];
        s.type = db_source::kind::button;
        s.index = static_cast<std::uint8_t>(button_of_key[code]);
    }
    // ABS_X, ABS_Y, ABS_RX, ABS_RY sticks; ABS_Z, ABS_RZ triggers.
    const std::pair<int, pad_axis> axes[] = {
        {0, pad_axis::leftx}, {1, pad_axis::lefty}, {3, pad_axis::rightx}, {4, pad_axis::righty},
        {2, pad_axis::lefttrigger}, {5, pad_axis::righttrigger},
    };
    for (auto [code, axis] : axes) {
        if (code >= abs_count || axis_of_abs[code] < 0 || axis_of_abs[code] >= max_axes) continue;
        db_source& s = m.axes[static_cast<int>(axis)];
        s.type = db_source::kind::axis;
        s.index = static_cast<std::uint8_t>(axis_of_abs[code]);
    }
    if (hats > 0) {
        const std::pair<pad_button, std::uint8_t> dirs[] = {
            {pad_button::dpup, hat_up}, {pad_button::dpright, hat_right},
            {pad_button::dpdown, hat_down}, {pad_button::dpleft, hat_left},
        };
        for (auto [button, mask] : dirs) {
            db_source& s = m.buttons[static_cast<int>(button)];
            s.type = db_source::kind::hat;
            s.hat_mask = mask;
        }
    }
    return m;
}

}  // namespace input
