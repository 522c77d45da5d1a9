// Terminal byte stream to key codes (VT100/xterm sequences).
#include "input/term_keys.h"

#include "input/action_map.h"

namespace input {

namespace {

constexpr std::int64_t first_hold_ns = 600'000'000;
constexpr std::int64_t repeat_hold_ns = 120'000'000;
constexpr std::size_t max_sequence = 32;  // CSI 57442;5:3u is 13

// Plain bytes: letters (either case), digits, space, enter, tab, backspace.
int plain_key(std::uint8_t c)
{
    if (c >= 'A' && c <= 'Z') c = static_cast<std::uint8_t>(c - 'A' + 'a');
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) return key_of_name(std::string_view(reinterpret_cast<const char*>(&c), 1));
    switch (c) {
    case ' ': return ev::key_space;
    case '\r': case '\n': return ev::key_enter;
    case '\t': return key_of_name("tab");
    case 0x7f: case 0x08: return key_of_name("backspace");
    default: return -1;
    }
}

// Final byte of ESC [ x or ESC O x: arrows, home/end, F1-F4.
int final_key(std::uint8_t c)
{
    switch (c) {
    case 'A': return ev::key_up;
    case 'B': return ev::key_down;
    case 'C': return ev::key_right;
    case 'D': return ev::key_left;
    case 'H': return key_of_name("home");
    case 'F': return key_of_name("end");
    case 'P': return key_of_name("f1");
    case 'Q': return key_of_name("f2");
    case 'R': return key_of_name("f3");
    case 'S': return key_of_name("f4");
    default: return -1;
    }
}

// ESC [ n ~ keys.
int tilde_key(int n)
{
    switch (n) {
    case 1: case 7: return key_of_name("home");
    case 2: return key_of_name("insert");
    case 3: return key_of_name("delete");
    case 13: return key_of_name("f3");  // the kitty protocol's F3
    case 4: case 8: return key_of_name("end");
    case 5: return key_of_name("page_up");
    case 6: return key_of_name("page_down");
    case 15: return key_of_name("f5");
    case 17: return key_of_name("f6");
    case 18: return key_of_name("f7");
    case 19: return key_of_name("f8");
    case 20: return key_of_name("f9");
    case 21: return key_of_name("f10");
    case 23: return key_of_name("f11");
    case 24: return key_of_name("f12");
    default: return -1;
    }
}

}  // namespace

// A CSI sequence, parsed: the private marker ('?', '>', '<', '=' or 0),
// up to four parameters of up to three sub-parameters each (';' and ':'
// separated; absent ones 0), and the final byte.
struct term_decoder::csi {
    std::uint8_t marker = 0;
    std::uint32_t param[4][3] = {};
    std::uint8_t final = 0;
    bool empty = true;  // no parameter bytes at all
};

namespace {

constexpr std::uint32_t largest_param = 0x10ffff;  // the last Unicode code point

// Kitty's key numbers: Unicode code points for text keys, a few C0 codes,
// and private-use code points for the modifier keys.
int kitty_key(std::uint32_t code)
{
    switch (code) {
    case 13: return ev::key_enter;
    case 27: return ev::key_esc;
    case 57441: return key_of_name("left_shift");
    case 57442: return key_of_name("left_ctrl");
    case 57443: return key_of_name("left_alt");
    case 57447: return key_of_name("right_shift");
    case 57448: return key_of_name("right_ctrl");
    case 57449: return key_of_name("right_alt");
    default: break;
    }
    switch (code) {
    case '-': return key_of_name("minus");
    case '=': return key_of_name("equal");
    case ',': return key_of_name("comma");
    case '.': return key_of_name("dot");
    case '/': return key_of_name("slash");
    default: return code < 0x80 ? plain_key(static_cast<std::uint8_t>(code)) : -1;
    }
}

}  // namespace

void term_decoder::press(int code, std::int64_t now_ns)
{
    if (code <= 0 || code >= ev::key_count) {
        ++unknown_;
        return;
    }
    seen& k = keys_[code];
    bool still_held = k.last != INT64_MIN && now_ns - k.last < (k.repeating ? repeat_hold_ns : first_hold_ns);
    k.repeating = still_held;
    if (!still_held) pressed_[code] = true;
    k.last = now_ns;
}

// A key event of the kitty protocol: 1 press, 2 repeat, 3 release. Until the
// terminal has said that it reports releases, presses are taken as legacy
// ones (held while they repeat).
void term_decoder::key_event(int code, int event, std::int64_t now_ns)
{
    if (code <= 0 || code >= ev::key_count) {
        ++unknown_;
        return;
    }
    seen& k = keys_[code];
    if (event == 3) {
        k = seen{};
        ++let_go_;
        return;
    }
    if (!releases_) {
        press(code, now_ns);
        return;
    }
    if (!k.down) pressed_[code] = true;
    k.down = true;
    k.last = now_ns;
}

void term_decoder::apply(const csi& c, std::int64_t now_ns)
{
    if (c.marker == '?') {
        // CSI ? flags u: the kitty protocol's answer; bit 2 is "report event types".
        if (c.final != 'u') {
            ++unknown_;
            return;
        }
        releases_ = (c.param[0][0] & 2u) != 0;
        if (!releases_)  // no releases will come: held keys time out as legacy ones
            for (seen& k : keys_) k.down = false;
        return;
    }
    if (c.marker != 0) {
        ++unknown_;
        return;
    }
    if ((c.final == 'I' || c.final == 'O') && c.empty) {
        if (c.final == 'O') {  // focus lost: the releases go to another window
            for (seen& k : keys_) k = seen{};
            ++let_go_;
        }
        return;
    }
    // Modifiers are 1 + a bit mask (shift 1, alt 2, ctrl 4); the event type
    // is their sub-parameter (absent: a press).
    std::uint32_t modifiers = c.param[1][0] > 0 ? c.param[1][0] - 1 : 0;
    int event = c.param[1][1] == 0 ? 1 : static_cast<int>(c.param[1][1]);
    int code = c.final == 'u' ? kitty_key(c.param[0][0]) : c.final == '~' ? tilde_key(static_cast<int>(c.param[0][0]))
                                                                           : final_key(c.final);
    if (c.final == 'u' && c.param[0][0] == 'c' && (modifiers & 4u) && event != 3) interrupted_ = true;  // Ctrl-C
    if (event < 1 || event > 3) {
        ++unknown_;
        return;
    }
    key_event(code, event, now_ns);
}

// Decodes one escape sequence at the start of b (b[0] == ESC). Returns the
// bytes used, or 0 when b ends inside the sequence.
std::size_t term_decoder::sequence(std::span<const std::uint8_t> b, std::int64_t now_ns)
{
    if (b.size() < 2) return 0;
    if (b[1] == 'O') {  // SS3: F1-F4 and the arrows in application mode
        if (b.size() < 3) return 0;
        press(final_key(b[2]), now_ns);
        return 3;
    }
    if (b[1] != '[') {
        press(ev::key_esc, now_ns);  // ESC then an ordinary byte: Escape, the byte follows
        return 1;
    }
    // Parameter bytes (digits, ':', ';', a private marker first), then a
    // final byte in 0x40..0x7e.
    csi c;
    int field = 0, sub = 0;
    bool bad = false;
    for (std::size_t i = 2; i < b.size(); ++i) {
        std::uint8_t ch = b[i];
        if (ch >= '0' && ch <= '9') {
            std::uint32_t& v = c.param[field][sub];
            v = v * 10 + (ch - '0');
            bad = bad || v > largest_param;
            if (bad) v = 0;
            c.empty = false;
        } else if (ch == ';') {
            field = field < 3 ? field + 1 : field, sub = 0;
            c.empty = false;
        } else if (ch == ':') {
            sub = sub < 2 ? sub + 1 : sub;
            c.empty = false;
        } else if (ch >= '<' && ch <= '?' && i == 2) {
            c.marker = ch;
        } else if (ch >= 0x40 && ch <= 0x7e) {
            c.final = ch;
            if (bad) ++unknown_;
            else apply(c, now_ns);
            return i + 1;
        } else {
            ++unknown_;
            return i;  // not a sequence: drop what was read
        }
        if (i + 1 >= max_sequence) {
            ++unknown_;
            return i + 1;
        }
    }
    return 0;
}

void term_decoder::feed(std::span<const std::uint8_t> bytes, std::int64_t now_ns)
{
    std::vector<std::uint8_t> b = std::move(partial_);
    partial_.clear();
    b.insert(b.end(), bytes.begin(), bytes.end());
    std::size_t at = 0;
    while (at < b.size()) {
        std::uint8_t c = b[at];
        if (c == 0x1b) {
            std::span<const std::uint8_t> rest(b.data() + at, b.size() - at);
            std::size_t used = sequence(rest, now_ns);
            if (used == 0 && rest.size() == 1) {
                press(ev::key_esc, now_ns);  // a lone ESC at the end of a read
                used = 1;
            } else if (used == 0) {
                partial_.assign(rest.begin(), rest.end());
                return;
            }
            at += used;
            continue;
        }
        if (c == 0x03) interrupted_ = true;
        else press(plain_key(c), now_ns);
        ++at;
    }
}

std::bitset<ev::key_count> term_decoder::held(std::int64_t now_ns) const
{
    std::bitset<ev::key_count> h;
    for (int k = 0; k < ev::key_count; ++k) {
        const seen& s = keys_[k];
        if (s.down || (s.last != INT64_MIN && now_ns - s.last < (s.repeating ? repeat_hold_ns : first_hold_ns))) h[k] = true;
    }
    return h;
}

std::bitset<ev::key_count> term_decoder::take_pressed()
{
    std::bitset<ev::key_count> p = pressed_;
    pressed_.reset();
    return p;
}

}  // namespace input
