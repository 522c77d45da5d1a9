// Player slots, disconnect hold and the per-tick command.
#include "input/hub.h"

#include <algorithm>

namespace input {

hub::pad_entry* hub::find_pad(std::uint32_t id)
{
    for (pad_entry& p : pads_)
        if (p.id == id) return &p;
    return nullptr;
}

int hub::player_of(std::uint32_t pad_id) const
{
    for (int s = 0; s < max_players; ++s)
        if (slots_[s].state != slot_state::empty && slots_[s].state != slot_state::lost && slots_[s].pad == pad_id) return s;
    return -1;
}

void hub::pad_added(std::uint32_t id, const std::string& name)
{
    if (find_pad(id)) return;
    pads_.push_back(pad_entry{id, name, {}, 0});
    for (slot& s : slots_)
        if (s.state == slot_state::lost) {
            s = slot{slot_state::returned, id, name};
            return;
        }
    for (slot& s : slots_)
        if (s.state == slot_state::empty) {
            s = slot{slot_state::active, id, name};
            return;
        }
}

void hub::fill_slot_from_spare(int s)
{
    for (const pad_entry& p : pads_)
        if (player_of(p.id) < 0) {
            slots_[s] = slot{slot_state::returned, p.id, p.name};
            return;
        }
}

void hub::pad_removed(std::uint32_t id)
{
    pads_.erase(std::remove_if(pads_.begin(), pads_.end(), [&](const pad_entry& p) { return p.id == id; }), pads_.end());
    for (int s = 0; s < max_players; ++s)
        if (slots_[s].state != slot_state::empty && slots_[s].state != slot_state::lost && slots_[s].pad == id) {
            slots_[s].state = slot_state::lost;
            fill_slot_from_spare(s);
        }
}

void hub::pad_state(std::uint32_t id, const gamepad_state& state)
{
    pad_entry* p = find_pad(id);
    if (!p) return;
    p->pressed |= state.buttons & ~p->now.buttons;
    p->now = state;
}

void hub::digital_actions(int source, std::uint32_t held, std::uint32_t pressed, int player)
{
    if (source < 0 || source >= static_cast<int>(digital_.size())) return;
    digital& d = digital_[source];
    d.held = held;
    d.pressed |= pressed;
    d.player = std::clamp(player, 0, max_players - 1);
}

tick_input hub::take()
{
    tick_input in;
    std::uint32_t keyboard_pressed = 0;
    for (digital& d : digital_) {
        in.player[d.player].buttons |= d.held | d.pressed;
        keyboard_pressed |= d.pressed;
        d.pressed = 0;
    }
    for (int s = 0; s < max_players; ++s) {
        slot& sl = slots_[s];
        pad_entry* p = sl.state == slot_state::empty || sl.state == slot_state::lost ? nullptr : find_pad(sl.pad);
        if (sl.state == slot_state::returned && p && p->pressed != 0) sl.state = slot_state::active;
        if ((sl.state == slot_state::lost || sl.state == slot_state::returned) && (keyboard_pressed & bit(action::menu_ok)))
            sl = slot{};
        if (sl.state == slot_state::active && p) {
            gamepad_state latched = p->now;
            latched.buttons |= p->pressed;
            tick_command c = command_from_pad(latched, map_);
            in.player[s].buttons |= c.buttons;
            in.player[s].stick_x = c.stick_x;
            in.player[s].stick_y = c.stick_y;
        }
        std::string who = "player " + std::to_string(s + 1);
        if (sl.state == slot_state::lost) {
            in.hold = true;
            in.notice = who + ": pad disconnected - plug it back in (Enter goes on without it)";
        } else if (sl.state == slot_state::returned && !in.hold) {
            in.hold = true;
            in.notice = who + ": " + sl.name + " connected - press a button to go on";
        }
    }
    for (pad_entry& p : pads_) p.pressed = 0;
    if (in.hold)
        for (tick_command& c : in.player) {
            std::uint32_t quit = c.buttons & bit(action::quit);
            c = tick_command{};
            c.buttons = quit;
        }
    return in;
}

}  // namespace input
