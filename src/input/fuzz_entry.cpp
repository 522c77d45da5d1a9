// Fuzz entry points: each feeds bytes to one parser and checks its
// invariants (bounded outputs, debounce ending on the raw level).
#include "input/fuzz_entry.h"

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "input/action_map.h"
#include "input/debounce.h"
#include "input/evdev_stream.h"
#include "input/gamecontrollerdb.h"
#include "input/hid_descriptor.h"
#include "input/hid_pads.h"
#include "input/ini.h"
#include "input/term_keys.h"

namespace input {

namespace {

constexpr const char* names[] = {"hid_descriptor", "hid_report", "hid_generic", "evdev_stream",
                                 "gamecontrollerdb", "config_ini", "debounce", "term_keys"};

void check(bool ok)
{
    if (!ok) __builtin_trap();
}

void check_joystick(const joystick_state& j)
{
    check(j.naxes <= max_axes && j.nbuttons <= max_buttons && j.nhats <= max_hats);
    for (std::int16_t a : j.axes) check(a >= -32767);
}

bool run_descriptor(std::span<const std::uint8_t> b)
{
    hid_layout layout;
    std::string error;
    bool ok = parse_hid_descriptor(b, layout, error);
    check(ok || !error.empty());
    for (const hid_field& f : layout.inputs) check(f.bit_size >= 1 && f.bit_size <= 32 && f.bit_offset < 8192);
    return ok;
}

bool run_report(std::span<const std::uint8_t> b)
{
    if (b.empty()) return false;
    joystick_state j;
    std::string error;
    std::span<const std::uint8_t> r = b.subspan(1);
    bool ok = false;
    switch (b[0] & 3) {
    case 0: ok = decode_dualshock4(r, j, error); break;
    case 1: ok = decode_dualsense(r, j, error); break;
    case 2: ok = decode_switch_pro(r, j, error); break;
    default: ok = decode_xbox360(r, j, error); break;
    }
    check(ok || !error.empty());
    check_joystick(j);
    return ok;
}

bool run_generic(std::span<const std::uint8_t> b)
{
    if (b.size() < 3) return false;
    std::size_t len = b[0] | std::size_t{b[1]} << 8;
    b = b.subspan(2);
    if (len > b.size()) return false;
    hid_layout layout;
    std::string error;
    if (!parse_hid_descriptor(b.first(len), layout, error)) return false;
    b = b.subspan(len);
    std::uint32_t max_bits = 0;
    for (std::uint32_t bits : layout.input_bits) max_bits = bits > max_bits ? bits : max_bits;
    std::size_t report = (max_bits + 7) / 8 + (layout.uses_report_ids ? 1 : 0);
    bool any = false;
    for (std::size_t at = 0; report > 0 && at < b.size(); at += report) {
        joystick_state j;
        std::span<const std::uint8_t> r = b.subspan(at, std::min(report, b.size() - at));
        bool ok = decode_generic(r, layout, j, error);
        check(ok || !error.empty());
        check_joystick(j);
        any |= ok;
    }
    return any;
}

evdev_caps gamepad_caps()
{
    evdev_caps c;
    for (int k = 0x130; k <= 0x13e; ++k) c.keys[k] = true;
    for (int a : {0, 1, 2, 3, 4, 5, 0x10, 0x11}) {
        c.abs[a] = true;
        c.ranges[a] = a >= 0x10 ? axis_range{-1, 1, 0, 0} : axis_range{0, 255, 15, 0};
    }
    c.events[ev::key] = c.events[ev::abs] = true;
    return c;
}

// Capabilities read from the input itself: 96 bytes of key bits, 8 of
// axis bits, then per axis a byte that scales its range.
constexpr std::size_t caps_bytes = 96 + 8 + 64;

evdev_caps caps_from(std::span<const std::uint8_t> b)
{
    evdev_caps c;
    for (int k = 0; k < ev::key_count; ++k) c.keys[k] = (b[k / 8] >> (k % 8)) & 1u;
    for (int a = 0; a < ev::abs_count; ++a) {
        c.abs[a] = (b[96 + a / 8] >> (a % 8)) & 1u;
        int scale = b[104 + a];
        c.ranges[a] = scale & 1 ? axis_range{-scale * 1000, scale * 1000, scale, scale} : axis_range{0, scale, 0, 0};
    }
    return c;
}

// [mode] then (mode bit 1) capabilities, then records; mode bit 0 picks
// the 16-byte layout.
bool run_evdev(std::span<const std::uint8_t> b)
{
    if (b.empty()) return false;
    event_layout layout = b[0] & 1 ? event_layout::time32 : event_layout::time64;
    bool own_caps = (b[0] & 2) && b.size() > caps_bytes;
    evdev_caps caps = own_caps ? caps_from(b.subspan(1, caps_bytes)) : gamepad_caps();
    b = b.subspan(own_caps ? 1 + caps_bytes : 1);
    std::vector<raw_event> events;
    std::size_t used = decode_events(b, layout, events);
    check(used <= b.size() && used % static_cast<std::size_t>(layout) == 0);
    (void)classify(caps);
    joystick_numbering n(caps);
    pad_mapping m = mapping_from_kernel_codes(n.button_of_key, ev::key_count, n.axis_of_abs, ev::abs_count, n.hats);
    evdev_decoder d(caps);
    std::string error;
    bool all_ok = true;
    for (const raw_event& e : events) all_ok &= d.feed(e, error);
    if (d.needs_resync()) {
        std::int32_t abs[ev::abs_count] = {};
        d.resync({}, abs);
    }
    check_joystick(d.joystick());
    gamepad_state g = apply_mapping(m, d.joystick());
    check(g.buttons < 1u << pad_button_count);
    return all_ok && d.frames() > 0;
}

bool run_db(std::span<const std::uint8_t> b)
{
    std::string_view text(reinterpret_cast<const char*>(b.data()), b.size());
    controller_db db;
    std::vector<std::string> errors;
    int added = db.add_text(text, "fuzz", errors);
    joystick_state j;
    j.buttons = 0x5555aaaa;
    j.hats[0] = hat_up | hat_left;
    for (int a = 0; a < max_axes; ++a) j.axes[a] = static_cast<std::int16_t>(a % 2 ? -32767 : 32767);
    for (const pad_mapping& m : db.mappings()) {
        gamepad_state g = apply_mapping(m, j);
        for (int a = 0; a < pad_axis_count; ++a) check(g.axes[a] >= -32767);
        check(g.buttons < 1u << pad_button_count);
    }
    return added > 0 && errors.empty();
}

bool run_config(std::span<const std::uint8_t> b)
{
    std::string_view text(reinterpret_cast<const char*>(b.data()), b.size());
    std::vector<std::string> errors;
    std::vector<ini_entry> entries = parse_ini(text, "fuzz", errors);
    input_config config = default_config();
    apply_config(entries, "fuzz", config, errors);
    check(config.gpio.pins.size() <= 64);
    for (const gpio_pin& p : config.gpio.pins) check(p.line >= -1 && p.line <= 1023 && p.label.size() <= 31);
    check(config.map.dead_zone_permille >= 0 && config.map.dead_zone_permille <= 900);
    return errors.empty() && !entries.empty();
}

// Replays edges at the given gaps and checks the debounced level ends equal
// to the last raw level, with presses and releases alternating.
bool run_debounce(std::span<const std::uint8_t> b)
{
    debouncer d(5'000'000);
    std::int64_t t = 0;
    bool raw = false;
    int presses = 0, releases = 0;
    for (std::size_t i = 0; i + 1 < b.size(); i += 2) {
        t += std::int64_t{b[i]} * 100'000;
        raw = b[i + 1] & 1;
        d.edge(t, raw);
        debouncer::counts c = d.take();
        presses += c.presses;
        releases += c.releases;
        check(presses - releases == (d.level() ? 1 : 0));
    }
    d.update(t + 5'000'000);
    debouncer::counts c = d.take();
    presses += c.presses;
    releases += c.releases;
    check(d.level() == raw);
    check(presses - releases == (raw ? 1 : 0));
    return b.size() >= 2;
}

// Feeds reads split at 0xff bytes 10 ms apart; a key seen must be held
// right after (unless a kitty release or a focus loss came in the same
// read), and released once the hold time has passed after a focus loss.
bool run_term(std::span<const std::uint8_t> b)
{
    term_decoder d;
    std::int64_t t = 0;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= b.size(); ++i) {
        if (i < b.size() && b[i] != 0xff) continue;
        std::uint64_t let_go = d.let_go();
        d.feed(b.subspan(start, i - start), t);
        std::bitset<ev::key_count> pressed = d.take_pressed();
        if (d.let_go() == let_go) check((pressed & ~d.held(t)).none());
        t += 10'000'000;
        start = i + 1;
    }
    bool clean = d.unknown() == 0 && d.held(t - 10'000'000).any();
    // Twice: the first may only end a sequence the stream left open.
    const std::uint8_t focus_out[] = {0x1b, '[', 'O'};
    d.feed(focus_out, t);
    d.feed(focus_out, t);
    check(d.held(t + 1'000'000'000).none());
    return clean;
}

}  // namespace

bool fuzz_one(fuzz_parser p, const std::uint8_t* data, std::size_t size)
{
    std::span<const std::uint8_t> b(data, size);
    switch (p) {
    case fuzz_parser::hid_descriptor: return run_descriptor(b);
    case fuzz_parser::hid_report: return run_report(b);
    case fuzz_parser::hid_generic: return run_generic(b);
    case fuzz_parser::evdev_stream: return run_evdev(b);
    case fuzz_parser::gamecontrollerdb: return run_db(b);
    case fuzz_parser::config_ini: return run_config(b);
    case fuzz_parser::debounce: return run_debounce(b);
    case fuzz_parser::term_keys: return run_term(b);
    case fuzz_parser::count: break;
    }
    return false;
}

const char* fuzz_parser_name(fuzz_parser p)
{
    return p < fuzz_parser::count ? names[static_cast<int>(p)] : "?";
}

int fuzz_parser_of_name(std::string_view name)
{
    for (int i = 0; i < static_cast<int>(fuzz_parser::count); ++i)
        if (name == names[i]) return i;
    return -1;
}

}  // namespace input
