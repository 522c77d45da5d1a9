// Where every input source meets: keyboards, GPIO and pads report their
// state here as it arrives; once per simulation tick the game takes one
// tick_input (a command per player, and whether play must hold because a
// pad went away).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "input/action_map.h"
#include "input/actions.h"
#include "input/pad.h"

namespace input {

inline constexpr int max_players = 2;

struct tick_input {
    std::array<tick_command, max_players> player{};
    // True while a player's pad is missing or has come back and waits for a
    // button: the game does not step and shows `notice`.
    bool hold = false;
    std::string notice;
};

// Pads take player slots in the order they appear; a third pad is kept
// spare and takes over a slot whose pad is removed. A pad that disconnects
// holds the game; the same slot resumes when a pad returns and a button is
// pressed on it (or Enter on a keyboard gives the slot up and goes on).
class hub {
public:
    explicit hub(const action_map& map) : map_(map) {}

    void pad_added(std::uint32_t id, const std::string& name);
    void pad_removed(std::uint32_t id);
    void pad_state(std::uint32_t id, const gamepad_state& state);

    // Keyboards and GPIO lines: action bits held now and pressed since the
    // last report (so a tap between two ticks is not lost). Player 1 unless
    // `player` says otherwise.
    void digital_actions(int source, std::uint32_t held, std::uint32_t pressed, int player = 0);

    tick_input take();

    int player_of(std::uint32_t pad_id) const;  // -1 when spare or unknown

private:
    enum class slot_state : std::uint8_t { empty, active, lost, returned };
    struct slot {
        slot_state state = slot_state::empty;
        std::uint32_t pad = 0;
        std::string name;
    };
    struct pad_entry {
        std::uint32_t id = 0;
        std::string name;
        gamepad_state now;
        std::uint32_t pressed = 0;  // pad buttons pressed since the last take
    };
    struct digital {
        std::uint32_t held = 0;
        std::uint32_t pressed = 0;
        int player = 0;
    };

    pad_entry* find_pad(std::uint32_t id);
    void fill_slot_from_spare(int s);

    action_map map_;
    std::array<slot, max_players> slots_{};
    std::vector<pad_entry> pads_;
    std::array<digital, 8> digital_{};
};

}  // namespace input
