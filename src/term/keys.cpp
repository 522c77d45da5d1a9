// Terminal key decoding (ANSI/xterm and the kitty keyboard protocol) and the
// held-key guess that stands in for key-up events.
#include "term/keys.h"

#include <algorithm>

namespace term {
namespace {

constexpr char esc = 0x1b;
constexpr std::size_t max_sequence = 32;  // longer "sequences" are garbage

std::uint8_t lower(std::uint8_t c) { return c >= 'A' && c <= 'Z' ? static_cast<std::uint8_t>(c - 'A' + 'a') : c; }

// A plain byte: 0 when it is no key we use.
std::uint8_t code_of_byte(std::uint8_t b)
{
    switch (b) {
    case 0x03: return key_ctrl_c;
    case '\r':
    case '\n': return key_enter;
    case '\t': return key_tab;
    case 0x7f:
    case 0x08: return key_backspace;
    default: break;
    }
    return b >= 0x20 && b < 0x7f ? lower(b) : 0;
}

std::uint8_t arrow_of(char final)
{
    switch (final) {
    case 'A': return key_up;
    case 'B': return key_down;
    case 'C': return key_right;
    case 'D': return key_left;
    default: return 0;
    }
}

// The numbers of a CSI parameter string "a:b;c:d": params[i][j].
struct csi_params {
    int value[4][3] = {};
    int count = 0;
};

csi_params parse_params(const std::string& s, std::size_t from, std::size_t to)
{
    csi_params p;
    int i = 0, j = 0;
    bool any = false;
    for (std::size_t k = from; k < to; ++k) {
        char c = s[k];
        if (c >= '0' && c <= '9') {
            any = true;
            int& v = p.value[i][j];
            v = std::min(v * 10 + (c - '0'), 1 << 20);
        } else if (c == ';') {
            i = std::min(i + 1, 3);
            j = 0;
        } else if (c == ':') {
            j = std::min(j + 1, 2);
        }
    }
    p.count = any ? i + 1 : 0;
    return p;
}

key_phase phase_of(int event_type)
{
    return event_type == 2 ? key_phase::repeat : event_type == 3 ? key_phase::release : key_phase::press;
}

// Kitty "CSI code ; mods:event u" and xterm "CSI 1 ; mods:event A".
void decode_csi(const std::string& s, std::size_t params_end, char final, std::vector<key_event>& out)
{
    csi_params p = parse_params(s, 2, params_end);
    int mods = p.count >= 2 && p.value[1][0] > 0 ? p.value[1][0] - 1 : 0;
    key_phase phase = p.count >= 2 ? phase_of(p.value[1][1]) : key_phase::press;
    std::uint8_t code = 0;
    if (final == 'u') {
        int cp = p.value[0][0];
        if (cp == 'c' && (mods & 4) != 0)
            code = key_ctrl_c;
        else if (cp == 27)
            code = key_escape;
        else if (cp > 0 && cp < 0x80)
            code = code_of_byte(static_cast<std::uint8_t>(cp));
    } else {
        code = arrow_of(final);
    }
    if (code != 0)
        out.push_back({code, phase});
}

}  // namespace

std::size_t key_decoder::decode_one(std::vector<key_event>& out, bool at_end)
{
    const std::string& s = pending_;
    if (s[0] != esc) {
        std::uint8_t code = code_of_byte(static_cast<std::uint8_t>(s[0]));
        if (code != 0)
            out.push_back({code, key_phase::press});
        return 1;
    }
    if (s.size() == 1) {
        if (!at_end)
            return 0;
        out.push_back({key_escape, key_phase::press});
        return 1;
    }
    if (s[1] == 'O') {  // SS3 arrows (application cursor mode)
        if (s.size() < 3)
            return at_end ? s.size() : 0;
        if (std::uint8_t code = arrow_of(s[2]))
            out.push_back({code, key_phase::press});
        return 3;
    }
    if (s[1] != '[') {  // Esc, then an ordinary key (or Alt+key)
        out.push_back({key_escape, key_phase::press});
        return 1;
    }
    // CSI: parameter bytes 0x30..0x3f, intermediates 0x20..0x2f, one final 0x40..0x7e.
    for (std::size_t k = 2; k < s.size(); ++k) {
        auto c = static_cast<unsigned char>(s[k]);
        if (c >= 0x40 && c <= 0x7e) {
            decode_csi(s, k, static_cast<char>(c), out);
            return k + 1;
        }
        if (c < 0x20 || c > 0x3f || k >= max_sequence)
            return k;  // not a sequence: drop what was read
    }
    return at_end ? s.size() : 0;
}

void key_decoder::feed(const char* bytes, std::size_t n, std::vector<key_event>& out)
{
    pending_.append(bytes, n);
    std::size_t used = 0;
    while (!pending_.empty()) {
        used = decode_one(out, false);
        if (used == 0)
            break;
        pending_.erase(0, used);
    }
}

void key_decoder::flush(std::vector<key_event>& out)
{
    while (!pending_.empty())
        pending_.erase(0, decode_one(out, true));
}

void key_hold::apply(const key_event& e, std::int64_t now_ns)
{
    constexpr std::int64_t ms = 1'000'000;
    key_state& k = keys_[e.code];
    if (e.phase == key_phase::release) {
        exact_ = true;
        k = key_state{};
        return;
    }
    k.down = true;
    bool repeat = e.phase == key_phase::repeat || now_ns < k.until_ns;
    if (!repeat) {
        k.first_ns = k.last_ns = now_ns;
        k.repeats = 0;
        k.until_ns = now_ns + delay_ns_;
        return;
    }
    if (k.repeats == 0 && k.first_ns >= 0) {
        // The first repeat measures this terminal's auto-repeat delay.
        delay_ns_ = std::clamp((now_ns - k.first_ns) * 5 / 4 + 20 * ms, 150 * ms, 800 * ms);
        k.until_ns = now_ns + 150 * ms;
    } else {
        k.until_ns = now_ns + std::clamp(3 * (now_ns - k.last_ns), 60 * ms, 250 * ms);
    }
    ++k.repeats;
    k.last_ns = now_ns;
}

bool key_hold::held(std::uint8_t code, std::int64_t now_ns) const
{
    const key_state& k = keys_[code];
    return exact_ ? k.down : now_ns < k.until_ns;
}

input::tick_command to_command(const key_hold& keys, std::int64_t now_ns)
{
    using input::action;
    struct binding {
        std::uint8_t code;
        action first;
        action second;
    };
    static constexpr binding table[] = {
        {key_up, action::thrust_up, action::menu_up},
        {'w', action::thrust_up, action::menu_up},
        {key_down, action::thrust_down, action::menu_down},
        {'s', action::thrust_down, action::menu_down},
        {key_left, action::thrust_left, action::menu_left},
        {'a', action::thrust_left, action::menu_left},
        {key_right, action::thrust_right, action::menu_right},
        {'d', action::thrust_right, action::menu_right},
        {'z', action::rotate_left, action::rotate_left},
        {'x', action::rotate_right, action::rotate_right},
        {key_space, action::fire, action::fire},
        {key_enter, action::menu_ok, action::start},
        {key_escape, action::menu_back, action::menu_back},
        {key_backspace, action::menu_back, action::menu_back},
        {'p', action::pause, action::pause},
        {'v', action::view, action::view},
        {key_tab, action::projection, action::projection},
        {'c', action::coin, action::coin},
        {'q', action::quit, action::quit},
        {key_ctrl_c, action::quit, action::quit},
    };
    input::tick_command cmd;
    for (const binding& b : table)
        if (keys.held(b.code, now_ns))
            cmd.buttons |= input::bit(b.first) | input::bit(b.second);
    return cmd;
}

}  // namespace term
