// Terminal byte stream to key codes (VT100/xterm sequences).
#include "input/term_keys.h"

#include "input/action_map.h"

namespace input {

namespace {

constexpr std::int64_t first_hold_ns = 600'000'000;
constexpr std::int64_t repeat_hold_ns = 120'000'000;
constexpr std::size_t max_sequence = 8;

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

// Decodes one escape sequence at the start of b (b[0] == ESC). Returns the
// bytes used, or 0 when b ends inside the sequence.
std::size_t term_decoder::sequence(std::span<const std::uint8_t> b, std::int64_t now_ns)
{
    if (b.size() < 2) return 0;
    if (b[1] != '[' && b[1] != 'O') {
        press(ev::key_esc, now_ns);  // ESC then an ordinary byte: Escape, the byte follows
        return 1;
    }
    // Parameters (digits and ';'), then a final byte in 0x40..0x7e.
    int n = 0;
    for (std::size_t i = 2; i < b.size(); ++i) {
        std::uint8_t c = b[i];
        if (c >= '0' && c <= '9') {
            n = n < 1000 ? n * 10 + (c - '0') : n;
        } else if (c == ';') {
            n = 0;  // modifiers: ignored, the key is the same
        } else if (c >= 0x40 && c <= 0x7e) {
            press(c == '~' ? tilde_key(n) : final_key(c), now_ns);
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
        if (s.last != INT64_MIN && now_ns - s.last < (s.repeating ? repeat_hold_ns : first_hold_ns)) h[k] = true;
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
