// evdev record decoding, device classification, SDL numbering and the
// per-device frame state machine.
#include "input/evdev_stream.h"

#include <cstdio>

namespace input {

namespace {

std::int64_t read_le(const std::uint8_t* p, int bytes, bool sign)
{
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint64_t{p[i]} << (8 * i);
    if (sign && bytes < 8 && (v >> (8 * bytes - 1) & 1u)) v |= ~std::uint64_t{0} << (8 * bytes);
    return static_cast<std::int64_t>(v);
}

bool all_keys(const evdev_caps& c, int first, int last)
{
    for (int k = first; k <= last; ++k)
        if (!c.keys[k]) return false;
    return true;
}

bool any_key(const evdev_caps& c, int first, int last)
{
    for (int k = first; k <= last; ++k)
        if (c.keys[k]) return true;
    return false;
}

bool is_hat(int code) { return code >= ev::abs_hat0x && code <= ev::abs_hat3y; }

}  // namespace

std::size_t decode_events(std::span<const std::uint8_t> bytes, event_layout layout, std::vector<raw_event>& out)
{
    const std::size_t size = static_cast<std::size_t>(layout);
    const int word = layout == event_layout::time64 ? 8 : 4;
    std::size_t at = 0;
    for (; bytes.size() - at >= size; at += size) {
        const std::uint8_t* p = bytes.data() + at;
        raw_event e;
        e.sec = read_le(p, word, true);
        e.usec = read_le(p + word, word, true);
        e.type = static_cast<std::uint16_t>(read_le(p + 2 * word, 2, false));
        e.code = static_cast<std::uint16_t>(read_le(p + 2 * word + 2, 2, false));
        e.value = static_cast<std::int32_t>(read_le(p + 2 * word + 4, 4, true));
        out.push_back(e);
    }
    return at;
}

const char* device_class_name(device_class c)
{
    switch (c) {
    case device_class::keyboard: return "keyboard";
    case device_class::gamepad: return "gamepad";
    case device_class::ignored: return "ignored";
    }
    return "?";
}

device_class classify(const evdev_caps& c)
{
    if (c.abs[ev::abs_mt_slot] || c.keys[ev::btn_touch]) return device_class::ignored;
    bool pad_buttons = any_key(c, ev::btn_joystick, ev::btn_digi - 1) ||
                       any_key(c, ev::btn_dpad_up, ev::btn_dpad_right);
    bool stick = (c.abs[ev::abs_x] && c.abs[ev::abs_y]) || (c.abs[ev::abs_hat0x] && c.abs[ev::abs_hat0x + 1]);
    if (pad_buttons && stick) return device_class::gamepad;
    if (any_key(c, ev::btn_gamepad, ev::btn_gamepad + 14)) return device_class::gamepad;
    bool letters = all_keys(c, ev::key_q, ev::key_p) && all_keys(c, ev::key_a, ev::key_a + 8) && c.keys[ev::key_space];
    bool arrows = c.keys[ev::key_up] && c.keys[ev::key_down] && c.keys[ev::key_left] && c.keys[ev::key_right] &&
                  c.keys[ev::key_enter];
    if (letters || arrows) return device_class::keyboard;
    return device_class::ignored;
}

joystick_numbering::joystick_numbering(const evdev_caps& caps)
{
    for (auto& b : button_of_key) b = -1;
    for (auto& a : axis_of_abs) a = -1;
    for (int k = ev::btn_joystick; k < ev::key_count; ++k)
        if (caps.keys[k]) button_of_key[k] = static_cast<std::int16_t>(buttons++);
    for (int k = ev::btn_misc; k < ev::btn_joystick; ++k)
        if (caps.keys[k]) button_of_key[k] = static_cast<std::int16_t>(buttons++);
    for (int a = 0; a < ev::abs_count; ++a)
        if (caps.abs[a] && !is_hat(a)) axis_of_abs[a] = static_cast<std::int16_t>(axes++);
    for (int h = 0; h < 4; ++h)
        if (caps.abs[ev::abs_hat0x + 2 * h] || caps.abs[ev::abs_hat0x + 2 * h + 1]) hats = h + 1;
}

evdev_decoder::evdev_decoder(const evdev_caps& caps) : caps_(caps), numbering_(caps)
{
    pending_.nbuttons = static_cast<std::uint8_t>(numbering_.buttons < max_buttons ? numbering_.buttons : max_buttons);
    pending_.naxes = static_cast<std::uint8_t>(numbering_.axes < max_axes ? numbering_.axes : max_axes);
    pending_.nhats = static_cast<std::uint8_t>(numbering_.hats);
    // Until the device's state is read (resync), each axis is at rest: the
    // minimum for triggers (ABS_Z, ABS_RZ, ABS_GAS, ABS_BRAKE), the centre
    // for the rest.
    for (int a = 0; a < ev::abs_count; ++a) {
        const axis_range& r = caps_.ranges[a];
        bool trigger = a == 0x02 || a == 0x05 || a == 0x09 || a == 0x0a;
        abs_raw_[a] = trigger ? r.min : static_cast<std::int32_t>((std::int64_t{r.min} + r.max) / 2);
        if (caps_.abs[a]) set_abs(a, abs_raw_[a]);
    }
    committed_ = pending_;
}

void evdev_decoder::set_abs(int code, std::int32_t value)
{
    abs_raw_[code] = value;
    if (is_hat(code)) {
        rebuild_hats();
        return;
    }
    int axis = numbering_.axis_of_abs[code];
    if (axis >= 0 && axis < max_axes) pending_.axes[axis] = normalise_axis(value, caps_.ranges[code]);
}

void evdev_decoder::rebuild_hats()
{
    for (int h = 0; h < numbering_.hats; ++h) {
        std::int32_t x = abs_raw_[ev::abs_hat0x + 2 * h], y = abs_raw_[ev::abs_hat0x + 2 * h + 1];
        pending_.hats[h] = hat_from_axes(x < 0 ? -1 : x > 0, y < 0 ? -1 : y > 0);
    }
}

bool evdev_decoder::feed(const raw_event& e, std::string& error)
{
    if (e.type == ev::syn) {
        if (e.code == ev::syn_dropped) {
            dropping_ = true;
            return true;
        }
        if (e.code != ev::syn_report) return true;
        if (dropping_) {
            // The frame after a drop is incomplete; the device must be read.
            dropping_ = false;
            resync_needed_ = true;
            return true;
        }
        pressed_ |= keys_pending_ & ~keys_committed_;
        keys_committed_ = keys_pending_;
        committed_ = pending_;
        ++frames_;
        return true;
    }
    if (dropping_) return true;
    char line[96];
    if (e.type == ev::key) {
        if (e.code >= ev::key_count || !caps_.keys[e.code]) {
            std::snprintf(line, sizeof line, "evdev: key code %u not announced by the device", unsigned{e.code});
            error = line;
            return false;
        }
        if (e.value == 2) return true;  // autorepeat
        keys_pending_[e.code] = e.value != 0;
        pending_.set_button(numbering_.button_of_key[e.code], e.value != 0);
        return true;
    }
    if (e.type == ev::abs) {
        if (e.code >= ev::abs_count || !caps_.abs[e.code]) {
            std::snprintf(line, sizeof line, "evdev: axis code %u not announced by the device", unsigned{e.code});
            error = line;
            return false;
        }
        set_abs(e.code, e.value);
        return true;
    }
    return true;  // EV_MSC scan codes, EV_REL, LEDs: not used
}

void evdev_decoder::resync(const std::bitset<ev::key_count>& keys_down, std::span<const std::int32_t> abs_values)
{
    keys_pending_ = keys_down & caps_.keys;
    for (int k = 0; k < ev::key_count; ++k)
        if (numbering_.button_of_key[k] >= 0) pending_.set_button(numbering_.button_of_key[k], keys_pending_[k]);
    for (std::size_t a = 0; a < abs_values.size() && a < ev::abs_count; ++a)
        if (caps_.abs[a]) set_abs(static_cast<int>(a), abs_values[a]);
    pressed_ |= keys_pending_ & ~keys_committed_;
    keys_committed_ = keys_pending_;
    committed_ = pending_;
    dropping_ = false;
    resync_needed_ = false;
}

std::bitset<ev::key_count> evdev_decoder::take_pressed()
{
    std::bitset<ev::key_count> p = pressed_;
    pressed_.reset();
    return p;
}

}  // namespace input
